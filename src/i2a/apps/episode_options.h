// The episode options shared by `i2a episode` and `i2a bench`, registered on a CLI11 command.
#pragma once

#include <CLI/CLI.hpp>

#include "i2a/agent/episode_runner.h"

namespace i2a::apps {

// --modality, --planner, --instruction and the world's --scale
void AddEpisodeOptions(CLI::App* cmd, agent::EpisodeOptions& o);
// --task, --level, --seed for one episode
void AddSingleEpisodeOptions(CLI::App* cmd, agent::EpisodeOptions& o);

// "L1,L3" -> {"L1", "L3"}, each checked
std::vector<std::string> ParseLevelList(const std::string& text);
// the seeds of --seeds LIST when given, else 0..episodes-1
std::vector<uint64_t> SeedList(const std::string& seeds, int episodes);

}  // namespace i2a::apps
