// The episode options shared by `i2a episode` and `i2a bench`, registered on a CLI11 command.
#pragma once

#include <CLI/CLI.hpp>

#include "i2a/agent/episode_runner.h"

namespace i2a::apps {

// --modality, --planner, --instruction and the world's --scale
void AddEpisodeOptions(CLI::App* cmd, agent::EpisodeOptions& o);
// --task, --level, --seed for one episode
void AddSingleEpisodeOptions(CLI::App* cmd, agent::EpisodeOptions& o);

}  // namespace i2a::apps
