// The options shared by the commands, registered on a CLI11 command: an episode's (`i2a
// episode`, `i2a bench`), the perception backends and stages (those two and `i2a perceive`), and
// the grid of tasks, levels and seeds (`i2a bench`, `i2a perceive`).
#pragma once

#include <CLI/CLI.hpp>

#include "i2a/agent/episode_runner.h"

namespace i2a::apps {

// --tasks, --levels and --episodes N (N >= 1) or --seeds LIST, one of which is required
struct GridOptions {
  std::string tasks = "six", levels = "L1", seeds;
  int episodes = 0;
  std::vector<std::string> TaskList() const;
  // the tasks were given by name, not as "six" or "all" (every pair they make must then exist)
  bool TasksNamed() const;
  std::vector<std::string> LevelList() const;
  std::vector<uint64_t> SeedList() const;
};
// registers them, and a callback on `cmd` that requires --episodes or --seeds unless `instead`
// (an option that replaces the grid, such as --merge) is given
void AddGridOptions(CLI::App* cmd, GridOptions& o, const CLI::Option* instead = nullptr);

// --segmenter, --retriever, --no-preprocess, --no-postprocess, and the files and device of the
// sam and clip backends
void AddPerceptionOptions(CLI::App* cmd, std::string& segmenter, std::string& retriever,
                          perception::SegmentOptions& processing, perception::ModelFiles& models);

// --modality, --planner, --program, --no-verify, the writer's and the perception options and the
// world's --scale
void AddEpisodeOptions(CLI::App* cmd, agent::EpisodeOptions& o);
// --prompt-style, --attempts and the options of the openai and replay writers
void AddWriterOptions(CLI::App* cmd, agent::EpisodeOptions& o);
// OPENAI_BASE_URL (when --llm-url is not given) and OPENAI_API_KEY from the environment
void ReadWriterEnvironment(llm::WriterOptions& w);
// --seed: an episode seed, a whole number from 0 to 2^64 - 1 written in decimal; anything else
// (a negative number, which CLI11 would wrap around, a fraction, hex, a number past 2^64 - 1) is
// refused as a usage error
CLI::Option* AddSeedOption(CLI::App* cmd, uint64_t& seed);
// --task, --level, --seed and --audio for one episode
void AddSingleEpisodeOptions(CLI::App* cmd, agent::EpisodeOptions& o);
// --asr, --asr-dictation, --asr-url, --asr-model, --asr-timeout: how a spoken instruction is
// heard
void AddSpeechOptions(CLI::App* cmd, speech::RecogniserOptions& asr);
// a spoken episode is pure language: --modality becomes text when the command line leaves it
// out (any other given value is refused when the episode is checked)
void UseSpokenModality(const CLI::App& cmd, agent::EpisodeOptions& o);
// the transcription server's key (OPENAI_API_KEY) and URL: --asr-url, else the chat server's
// (--llm-url or OPENAI_BASE_URL); after ReadWriterEnvironment
void ReadSpeechEnvironment(agent::EpisodeOptions& o);

}  // namespace i2a::apps
