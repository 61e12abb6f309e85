// Runs one episode end to end: sample the task, build the world, get actions, execute them,
// judge, and return the record. Planners:
// - `offline`, `openai`, `replay`: the Instruct2Act loop. The prompt (llm/prompt.h) goes to a
//   program writer (llm/writer.h); its program is checked (agent/program_check.h) and run by
//   the sandboxed interpreter against the Instruct2Act API; a check failure or an interpreter
//   error (exact message and line) goes back to the writer, which tries again from the world as
//   it now is, up to `attempts` answers in all. When a program's main() returns, its verify()
//   (agent/verify.h), if it defines one, looks at the scene as it now is; when it says not
//   done, the writer gets its reason and what the robot sees, and writes again from the current
//   world within the same step and attempt budgets (`verify` false turns this off). The task's
//   verdict is never shown to it.
// - `program`: a program run once: a file (--program FILE) or its text (`program`, what a
//   person edited in the web UI).
// - `oracle`: the task's privileged oracle, which reads the true state.
// A spoken instruction (`audio_file`) is heard first (speech/), and its transcript is the
// instruction a writer gets.
//
//   agent::EpisodeOptions o{.task = "rotate", .level = "L1", .seed = 3};   // offline writer
//   agent::EpisodeRecord r = agent::RunEpisode(o);
//   o.audio_file = "rotate.wav";  o.modality = "text";           // spoken
//   agent::Draft d = agent::DraftProgram(o);   // the writer's first program, not run
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "i2a/agent/cpu_gate.h"
#include "i2a/agent/episode_observer.h"
#include "i2a/agent/episode_record.h"
#include "i2a/llm/prompt.h"
#include "i2a/llm/writer.h"
#include "i2a/perception/segmenter.h"
#include "i2a/speech/recogniser.h"
#include "i2a/tasks/episode_spec.h"
#include "i2a/world/model_builder.h"

namespace i2a::agent {

struct EpisodeOptions {
  std::string task = {};
  std::string level = "L1";
  uint64_t seed = 0;
  std::string modality = "multi";   // multi | text | pointing
  std::string planner = "offline";  // offline | openai | replay | oracle | program
  std::string instruction = {};     // replaces the task's instruction when not empty
  std::string program_file = {};    // a program to run instead of a planner
  std::string program = {};         // a program's text to run instead of a planner
  // pointing mode: a person's clicks on the first top view (row, col), one per object
  // placeholder in the prompt's order (CheckClicks); empty: the simulated user clicks
  std::vector<perception::Point> clicks = {};
  std::string segmenter = "classic";
  std::string retriever = "features";
  perception::SegmentOptions processing = {};
  perception::ModelFiles models = {};         // the sam and clip backends' files and device
  std::string prompt_style = "full";          // full | api | examples
  std::string prompt_examples = "retrieved";  // retrieved | all (llm::PromptInput::examples)
  int attempts = 3;                           // answers the writer may give in one episode
  bool verify = true;              // run a program's verify() after its main() (false: --no-verify)
  llm::WriterOptions writer = {};  // its name is the planner's
  // a writer shared by many episodes (a bench); made from `writer` when null
  std::shared_ptr<llm::ProgramWriter> shared_writer = {};
  // bounds the episodes doing CPU work at once; null for no bound
  std::shared_ptr<CpuGate> cpu_gate = {};
  // shown the episode as it runs (a trace, trace/); null for none
  std::shared_ptr<EpisodeObserver> observer = {};
  world::WorldOptions world = {};
  // a sweeping task's layout turned half a turn (tasks::TurnSweepLayout), for tests
  bool turn_sweep_layout = false;
  // a spoken instruction: its recording (WAV) replaces the instruction, heard by the recogniser
  // of `asr` (offline by default); the episode is then pure language (modality text)
  std::string audio_file = {};
  speech::RecogniserOptions asr = {};
  // a recogniser shared by many episodes (a bench); made from `asr` when null
  std::shared_ptr<speech::Recogniser> shared_recogniser = {};
};

// whether a planner is a program writer (offline, openai, replay)
bool IsWriter(const std::string& planner);

// the text of a program file (--program FILE); throws InputError when it cannot be read or is
// larger than 1 MiB
std::string ReadProgram(const std::string& path);

// checks option values that do not depend on the episode (names, modality, planner, style)
void ValidateOptions(const EpisodeOptions& options);

EpisodeRecord RunEpisode(const EpisodeOptions& options);

// the program writer's first answer for an episode, not run
struct Draft {
  std::string program;               // empty when the writer gave none
  std::optional<std::string> error;  // why not: the writer failed or declined
};
// asks the options' writer (a planner of IsWriter) for its first program, as RunEpisode's loop
// asks it; throws InputError for options it cannot ask with
Draft DraftProgram(const EpisodeOptions& options);

// the prompt a program writer is first sent for the options' episode (what `i2a prompt` prints
// and the Python package's prompt() returns); throws InputError for options it cannot build
// it with
std::string EpisodePrompt(const EpisodeOptions& options);

// the prompt input of an episode's instruction in the options' modality and style (the clicks
// a pointing user makes are one per object placeholder)
llm::PromptInput PromptFor(const tasks::EpisodeSpec& spec, const EpisodeOptions& options);

}  // namespace i2a::agent
