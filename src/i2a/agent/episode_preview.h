// What a person sees of an episode before it runs: its first top and front views, the
// instruction in the chosen modality and the images its placeholders show (multimodal), and
// how many objects pointing mode asks them to click. Nothing else of the task's spec (object
// roles, goals) is in it: it is what the web UI may show.
//
//   agent::EpisodePreview p = agent::PreviewEpisode({.task = "visual_manipulation", .seed = 3});
//   p.instruction   // "Put the {dragged_obj} into the {base_obj}."
//   p.images[0]     // {"dragged_obj", its top view}
#pragma once

#include <string>
#include <vector>

#include "i2a/agent/episode_runner.h"
#include "i2a/core/image.h"

namespace i2a::agent {

struct PromptPicture {
  std::string name = {};  // the placeholder
  Image top = {};         // the top view of its asset (RGB)
};

struct EpisodePreview {
  std::string instruction = {};
  Image top = {}, front = {};              // RGB, as the robot first sees the workspace
  std::vector<PromptPicture> images = {};  // the instruction's placeholders that have images
  int clicks = 0;                          // pointing: the clicks the instruction asks for
};

// throws InputError for options that do not make an episode (as RunEpisode does)
EpisodePreview PreviewEpisode(const EpisodeOptions& options);

}  // namespace i2a::agent
