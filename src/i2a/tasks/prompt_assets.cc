#include "i2a/tasks/prompt_assets.h"

#include <optional>

#include "i2a/tasks/picture_cache.h"

namespace i2a::tasks {
namespace {

// the process's prompt pictures: the same catalogue object with the same texture recurs from
// episode to episode, and each picture drawn anew builds and settles a world
PictureCache& Pictures() {
  static PictureCache* cache = new PictureCache;  // never destroyed: threads may still draw
  return *cache;
}

// `views` of `placeholder`, from the cache where it has them; a world is built only for the
// others, and draws each of them once. Only an object's pictures are kept: an object placeholder
// is a catalogue object at the asset pose, which recurs, but a scene placeholder is a sampled
// layout, which recurs only by chance (none of the protocol's 4050 scene pictures was a hit),
// and keeping its larger pictures pushed the objects' out of the cache.
std::vector<world::View> PlaceholderViews(const Placeholder& placeholder,
                                          const world::WorldOptions& options,
                                          const std::vector<world::ViewName>& views) {
  bool keep = placeholder.type == Placeholder::Type::kObject;
  std::vector<world::View> out;
  std::optional<world::World> w;
  for (world::ViewName view : views) {
    std::string key = keep ? PictureKey(placeholder.scene, options, view) : "";
    std::optional<world::View> cached = keep ? Pictures().Find(key) : std::nullopt;
    if (!cached) {
      if (!w) w.emplace(placeholder.scene, options);
      // drawn without the depth image Observe reads for a robot's look: pictures have none
      cached = w->Render(view);
      if (keep) Pictures().Insert(key, *cached);
    }
    out.push_back(std::move(*cached));
  }
  return out;
}

}  // namespace

std::vector<PromptImage> RenderPlaceholders(const EpisodeSpec& spec,
                                            const world::WorldOptions& options, PromptViews views) {
  std::vector<world::ViewName> names = {world::ViewName::kTop};
  if (views == PromptViews::kTopAndFront) names.push_back(world::ViewName::kFront);
  std::vector<PromptImage> images;
  for (const Placeholder& p : spec.placeholders) {
    std::vector<world::View> drawn = PlaceholderViews(p, options, names);
    PromptImage image{p.name, p.type, std::move(drawn[0]), {}};
    if (views == PromptViews::kTopAndFront) image.front = std::move(drawn[1]);
    images.push_back(std::move(image));
  }
  return images;
}

world::View RenderPlaceholder(const Placeholder& placeholder, const world::WorldOptions& options,
                              world::ViewName view) {
  return std::move(PlaceholderViews(placeholder, options, {view})[0]);
}

}  // namespace i2a::tasks
