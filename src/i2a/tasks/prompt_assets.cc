#include "i2a/tasks/prompt_assets.h"

namespace i2a::tasks {

std::vector<PromptImage> RenderPlaceholders(const EpisodeSpec& spec,
                                            const world::WorldOptions& options) {
  std::vector<PromptImage> images;
  for (const Placeholder& p : spec.placeholders) {
    world::World w(p.scene, options);
    const world::Observation& obs = w.Observe();
    images.push_back({p.name, p.type, obs.top, obs.front});
  }
  return images;
}

}  // namespace i2a::tasks
