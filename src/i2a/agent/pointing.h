// Pointing-language mode: the instruction as a person pointing would say it ("Put this object
// into that one."), and a simulated user who clicks the objects it means. The user is the one
// place this mode reads ground truth: each click is a seeded random pixel of the object's
// visible mask in the first top view. The program only ever sees the clicks.
//
//   std::string text = agent::PointingInstruction(spec);   // "Rotate this object 60 degrees."
//   std::vector<perception::Point> clicks = agent::SimulatedClicks(spec, top_view, seed);
//   agent::CheckClicks(person_clicks, clicks.size(), top_view.rgb.size());   // a person's
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "i2a/perception/frame.h"
#include "i2a/tasks/episode_spec.h"
#include "i2a/world/world.h"

namespace i2a::agent {

// the task's prompt with each object placeholder, in order, replaced by "this object", "this
// one", ..., "that one"; throws InputError for a task whose prompt has a scene placeholder
std::string PointingInstruction(const tasks::EpisodeSpec& spec);

// the object placeholders of the prompt in the order it names them
std::vector<std::string> PointedPlaceholders(const tasks::EpisodeSpec& spec);

// throws InputError unless there is one click per pointed placeholder (`needed`), each inside
// a view of `size`; the message names the click that is not
void CheckClicks(const std::vector<perception::Point>& clicks, size_t needed, cv::Size size);

// one click per pointed placeholder on the object it shows: a random visible pixel (row, col)
std::vector<perception::Point> SimulatedClicks(const tasks::EpisodeSpec& spec,
                                               const world::View& top, uint64_t seed);

}  // namespace i2a::agent
