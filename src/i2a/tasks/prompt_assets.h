// Renders a prompt's placeholders: each object placeholder alone on black and each scene
// placeholder as its own scene, in the top and front views with segmentation, by the same
// cameras as the workspace (VIMA.md "Multimodal prompt assets"). The segmentation is ground
// truth, read only by oracle backends, and can be left out.
//
//   std::vector<tasks::PromptImage> images = tasks::RenderPlaceholders(spec, {.scale = 1});
//   // a program reads only the top views: the front ones need not be drawn
//   images = tasks::RenderPlaceholders(spec, {}, tasks::PromptViews::kTop);
//   // and a front view only when one is asked for
//   world::View front = tasks::RenderPlaceholder(spec.placeholders[0], {},
//   world::ViewName::kFront);
//   // pictures only, for a robot whose perception reads no ground truth
//   images = tasks::RenderPlaceholders(spec, {}, tasks::PromptViews::kTop,
//                                      tasks::PromptTruth::kPicturesOnly);
#pragma once

#include <string>
#include <vector>

#include "i2a/tasks/episode_spec.h"
#include "i2a/world/world.h"

namespace i2a::tasks {

struct PromptImage {
  std::string name;  // the placeholder
  Placeholder::Type type = Placeholder::Type::kObject;
  world::View top, front;  // front is empty when only the top view was asked for
};

enum class PromptViews { kTopAndFront, kTop };
// whether the views carry their segmentation (drawing it is a second pass per view): kSegmented
// where an oracle reads it; kPicturesOnly leaves View::segmentation empty
enum class PromptTruth { kSegmented, kPicturesOnly };

std::vector<PromptImage> RenderPlaceholders(const EpisodeSpec& spec,
                                            const world::WorldOptions& options,
                                            PromptViews views = PromptViews::kTopAndFront,
                                            PromptTruth truth = PromptTruth::kSegmented);
// one view of one placeholder, for a view asked for later (a program's look at an asset's
// front view)
world::View RenderPlaceholder(const Placeholder& placeholder, const world::WorldOptions& options,
                              world::ViewName view, PromptTruth truth = PromptTruth::kSegmented);

}  // namespace i2a::tasks
