// `i2a prompt`: prints exactly what a program writer is sent for an episode's instruction.
#include <iostream>

#include "i2a/agent/episode_runner.h"
#include "i2a/agent/pointing.h"
#include "i2a/apps/commands.h"
#include "i2a/apps/episode_options.h"
#include "i2a/llm/prompt.h"
#include "i2a/tasks/task.h"

namespace i2a::apps {
namespace {

struct Options {
  std::string task, level = "L1", modality = "multi", style = "full", examples = "retrieved";
  std::string instruction;
  uint64_t seed = 0;
};

void RunPromptCommand(const Options& o) {
  agent::EpisodeOptions e{.task = o.task,
                          .level = o.level,
                          .seed = o.seed,
                          .modality = o.modality,
                          .instruction = o.instruction};
  e.prompt_style = o.style;
  e.prompt_examples = o.examples;
  std::cout << agent::EpisodePrompt(e);
}

}  // namespace

Run AddPromptCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("prompt", "print the prompt a program writer is sent");
  cmd->add_option("--task", o->task, "task name (see i2a tasks)")->required();
  cmd->add_option("--level", o->level, "L1, L2 or L3")->capture_default_str();
  AddSeedOption(cmd, o->seed);
  cmd->add_option("--modality", o->modality, "multi, text or pointing")->capture_default_str();
  cmd->add_option("--prompt-style", o->style, "full, api or examples")->capture_default_str();
  cmd->add_option("--prompt-examples", o->examples, "retrieved or all")->capture_default_str();
  cmd->add_option("--instruction", o->instruction, "replaces the task's instruction");
  return [o] { RunPromptCommand(*o); };
}

}  // namespace i2a::apps
