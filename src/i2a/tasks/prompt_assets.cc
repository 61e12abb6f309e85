#include "i2a/tasks/prompt_assets.h"

namespace i2a::tasks {

std::vector<PromptImage> RenderPlaceholders(const EpisodeSpec& spec,
                                            const world::WorldOptions& options, PromptViews views) {
  std::vector<PromptImage> images;
  for (const Placeholder& p : spec.placeholders) {
    world::World w(p.scene, options);
    PromptImage image{p.name, p.type, w.Observe(world::ViewName::kTop), {}};
    if (views == PromptViews::kTopAndFront) image.front = w.Observe(world::ViewName::kFront);
    images.push_back(std::move(image));
  }
  return images;
}

world::View RenderPlaceholder(const Placeholder& placeholder, const world::WorldOptions& options,
                              world::ViewName view) {
  world::World w(placeholder.scene, options);
  return w.Observe(view);
}

}  // namespace i2a::tasks
