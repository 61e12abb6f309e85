#include "i2a/tasks/prompt_assets.h"

#include <optional>

#include "i2a/tasks/picture_cache.h"

namespace i2a::tasks {
namespace {

// The process's prompt pictures: the same catalogue object with the same texture recurs from
// episode to episode, and each picture drawn anew builds a world. Scene placeholders' pictures
// are kept apart, in a smaller cache of their own: a scene is a sampled layout, which recurs only
// when another task samples the same one from the same seed (rearrange_then_restore's goal scene
// is rearrange's), and in one cache their larger pictures pushed the objects' out (over the
// protocol, six tasks x L1-L3 x 450 with --jobs 2, none of 4050 scene pictures was a hit, and
// object pictures hit 4813 of 8100 times in one cache, 5621 with the scenes apart).
PictureCache& Pictures(Placeholder::Type type) {
  // never destroyed: threads may still draw
  static PictureCache* objects = new PictureCache;
  static PictureCache* scenes = new PictureCache(PictureCache::kBytes / 4);
  return *(type == Placeholder::Type::kObject ? objects : scenes);
}

// `views` of `placeholder`, from the cache where it has them; a world is built only for the
// others, and draws each of them once
std::vector<world::View> PlaceholderViews(const Placeholder& placeholder,
                                          const world::WorldOptions& options,
                                          const std::vector<world::ViewName>& views,
                                          PromptTruth truth) {
  PictureCache& pictures = Pictures(placeholder.type);
  bool segmented = truth == PromptTruth::kSegmented;
  std::vector<world::View> out;
  std::optional<world::World> w;
  for (world::ViewName view : views) {
    std::string key = PictureKey(placeholder.scene, options, view, segmented);
    std::optional<world::View> cached = pictures.Find(key);
    if (!cached) {
      if (!w) w.emplace(placeholder.scene, options);
      // drawn without the depth image Observe reads for a robot's look: pictures have none
      cached = w->Render(view, segmented);
      pictures.Insert(key, *cached);
    }
    out.push_back(std::move(*cached));
  }
  return out;
}

}  // namespace

std::vector<PromptImage> RenderPlaceholders(const EpisodeSpec& spec,
                                            const world::WorldOptions& options, PromptViews views,
                                            PromptTruth truth) {
  std::vector<world::ViewName> names = {world::ViewName::kTop};
  if (views == PromptViews::kTopAndFront) names.push_back(world::ViewName::kFront);
  std::vector<PromptImage> images;
  for (const Placeholder& p : spec.placeholders) {
    std::vector<world::View> drawn = PlaceholderViews(p, options, names, truth);
    PromptImage image{p.name, p.type, std::move(drawn[0]), {}};
    if (views == PromptViews::kTopAndFront) image.front = std::move(drawn[1]);
    images.push_back(std::move(image));
  }
  return images;
}

world::View RenderPlaceholder(const Placeholder& placeholder, const world::WorldOptions& options,
                              world::ViewName view, PromptTruth truth) {
  return std::move(PlaceholderViews(placeholder, options, {view}, truth)[0]);
}

}  // namespace i2a::tasks
