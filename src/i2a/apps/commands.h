// The `i2a` subcommands. Each Add*Command registers its options on the app and returns the
// function that runs it; main() runs the one that was chosen and turns exceptions into exit
// statuses (InputError 2, anything else 1).
#pragma once

#include <CLI/CLI.hpp>
#include <functional>

namespace i2a::apps {

using Run = std::function<void()>;

Run AddDemoCommand(CLI::App& app);
Run AddTasksCommand(CLI::App& app);
Run AddRenderCommand(CLI::App& app);
Run AddEpisodeCommand(CLI::App& app);
Run AddBenchCommand(CLI::App& app);
Run AddPerceiveCommand(CLI::App& app);
Run AddPromptCommand(CLI::App& app);
Run AddReadCommand(CLI::App& app);
Run AddServeCommand(CLI::App& app);

}  // namespace i2a::apps
