// Runs one episode end to end: sample the task, build the world, ask the planner for actions,
// execute them, judge, and return the record. Planners: `oracle` (the task's privileged oracle,
// reads the true state) and `program` (a program file run by the sandboxed interpreter against
// the Instruct2Act API; chosen by --program).
//
//   agent::EpisodeOptions o{.task = "rotate", .level = "L1", .seed = 3, .planner = "oracle"};
//   agent::EpisodeRecord r = agent::RunEpisode(o);
#pragma once

#include <cstdint>
#include <string>

#include "i2a/agent/episode_record.h"
#include "i2a/perception/segmenter.h"
#include "i2a/world/model_builder.h"

namespace i2a::agent {

struct EpisodeOptions {
  std::string task;
  std::string level = "L1";
  uint64_t seed = 0;
  std::string modality = "multi";  // multi | text | pointing
  std::string planner = "oracle";
  std::string instruction;   // replaces the task's instruction when not empty
  std::string program_file;  // a program to run instead of a planner
  std::string segmenter = "classic";
  std::string retriever = "features";
  perception::SegmentOptions processing;
  std::string trace_dir;  // where SaveFailureImage writes; empty for none
  world::WorldOptions world;
};

// checks option values that do not depend on the episode (names, modality, planner)
void ValidateOptions(const EpisodeOptions& options);

EpisodeRecord RunEpisode(const EpisodeOptions& options);

}  // namespace i2a::agent
