// The record of one episode, in the JSON layout of the command-line contract:
// {"task","level","seed","modality","planner","instruction","program","attempts","success",
//  "failure","steps","timings_ms":{"world","render","perception","planning","interpreter","total"},
//  "tries":[{"program","error","usage":{"prompt_tokens","completion_tokens"},"ms"}],"actions",
//  "printed"}
// with one try per answer of the program writer (`attempts` is their count) and the actions
// the robot executed, as it knows them, then "printed": the lines its programs printed, in
// order, then "verifications": one per run of a program's verify() after its main() returned,
// [{"attempt","done","why","error","checks":[{"function","looked","decided"}],"seen"}]: the
// answer whose program it checked, its verdict (done null when it raised or returned something
// else, and error then says what), the checks it made, and what the robot saw when it said not
// done (the follow-up's list). A spoken episode's record also has, after
// "instruction" (the transcript's text, which the writer got), "audio" (the recording),
// "transcript": {"text","confidence","asr","ms"} (null when the recogniser failed) and
// "task_instruction" (the task's own pure-language instruction).
//
//   agent::EpisodeRecord r = agent::RunEpisode(options);
//   std::string line = r.ToJson().dump();
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "i2a/api/api.h"
#include "i2a/core/json.h"
#include "i2a/speech/recogniser.h"

namespace i2a::agent {

struct Timings {
  double world = 0, render = 0, perception = 0, planning = 0, interpreter = 0, total = 0;
};

// one answer of the program writer and what became of it
struct Try {
  std::optional<std::string> program;  // null when the writer gave none
  std::optional<std::string> error;    // why it was sent back or ended the episode; null if ran
  int prompt_tokens = 0, completion_tokens = 0;
  double ms = 0;  // the writer's time
};

// one run of a program's verify() on the scene its main() left
struct Verification {
  int attempt = 0;                     // the writer's answer whose program it belongs to
  std::optional<bool> done;            // null when it raised or returned something else
  std::string why = {};                // the program's reason
  std::optional<std::string> error = {};  // why there is no verdict
  std::vector<api::CheckNote> checks = {};  // the checks it made, in order
  std::vector<std::string> seen = {};  // what the robot saw when it said not done
};

struct EpisodeRecord {
  std::string task;
  std::string level;
  uint64_t seed = 0;
  std::string modality;
  std::string planner;
  std::string instruction;
  // a spoken instruction's recording, what the recogniser heard, and the task's own words
  std::string audio;
  std::optional<speech::Transcript> transcript;
  std::string task_instruction;
  std::optional<std::string> program;  // null for the oracle, which writes no program
  int attempts = 0;
  bool success = false;
  std::optional<std::string> failure;  // null on success
  int steps = 0;
  Timings timings;
  std::vector<Try> tries;
  std::vector<std::string> actions;
  std::vector<std::string> printed;
  std::vector<Verification> verifications;

  Json ToJson() const;
  // the fields that identify an episode in a results file: task, level, seed, modality, planner
  static std::string Key(const Json& record);
};

// the names of the stages in `timings_ms`, in contract order
const char* const kTimingStages[] = {"world",    "render",      "perception",
                                     "planning", "interpreter", "total"};

}  // namespace i2a::agent
