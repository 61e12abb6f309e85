#include "i2a/agent/episode_preview.h"

#include "i2a/tasks/episode.h"
#include "i2a/tasks/prompt_assets.h"
#include "i2a/tasks/task.h"

namespace i2a::agent {

EpisodePreview PreviewEpisode(const EpisodeOptions& o) {
  ValidateOptions(o);
  tasks::EpisodeSpec spec = tasks::FindTask(o.task).Sample(assets::ParseLevel(o.level), o.seed);
  llm::PromptInput prompt = PromptFor(spec, o);
  EpisodePreview p{.instruction = prompt.instruction, .clicks = prompt.clicks};
  // only a multimodal instruction shows images; the others need none drawn
  std::vector<tasks::PromptImage> rendered;
  if (!prompt.images.empty()) {
    rendered = tasks::RenderPlaceholders(spec, o.world, tasks::PromptViews::kTop,
                                         tasks::PromptTruth::kPicturesOnly);
  }
  for (const tasks::PromptImage& image : rendered) {
    for (const std::string& name : prompt.images) {
      if (name == image.name) p.images.push_back({name, image.top.rgb});
    }
  }
  tasks::Episode episode(std::move(spec), o.world);
  p.top = episode.world().ObserveRgb(world::ViewName::kTop);
  p.front = episode.world().ObserveRgb(world::ViewName::kFront);
  return p;
}

}  // namespace i2a::agent
