// The record of one episode, in the JSON layout of the command-line contract:
// {"task","level","seed","modality","planner","instruction","program","attempts","success",
//  "failure","steps","timings_ms":{"world","render","perception","planning","interpreter","total"}}
//
//   agent::EpisodeRecord r = agent::RunEpisode(options);
//   std::string line = r.ToJson().dump();
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "i2a/core/json.h"

namespace i2a::agent {

struct Timings {
  double world = 0, render = 0, perception = 0, planning = 0, interpreter = 0, total = 0;
};

struct EpisodeRecord {
  std::string task;
  std::string level;
  uint64_t seed = 0;
  std::string modality;
  std::string planner;
  std::string instruction;
  std::optional<std::string> program;  // null for the oracle, which writes no program
  int attempts = 0;
  bool success = false;
  std::optional<std::string> failure;  // null on success
  int steps = 0;
  Timings timings;

  Json ToJson() const;
  // the fields that identify an episode in a results file: task, level, seed, modality, planner
  static std::string Key(const Json& record);
};

// the names of the stages in `timings_ms`, in contract order
const char* const kTimingStages[] = {"world", "render", "perception", "planning", "interpreter",
                                     "total"};

}  // namespace i2a::agent
