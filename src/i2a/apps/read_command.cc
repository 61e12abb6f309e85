// `i2a read TEXT [--clicks N] [--json]`: prints how the offline writer reads an instruction, its
// frame and slots, without running anything; an instruction it cannot read is an error that
// says why, which words it could not place and what it would need.
#include <iostream>

#include "i2a/apps/commands.h"
#include "i2a/core/error.h"
#include "i2a/llm/instruction.h"
#include "i2a/llm/writer.h"

namespace i2a::apps {
namespace {

struct Options {
  std::string text;
  int clicks = 0;
  bool json = false;
};

void RunReadCommand(const Options& o) {
  if (o.clicks < 0) throw InputError("--clicks must be 0 or more, not " + std::to_string(o.clicks));
  llm::Reading reading;
  try {
    reading = llm::ReadInstruction(o.text, o.clicks);
  } catch (const llm::WriteFailure& e) {
    throw InputError(e.what());
  }
  if (o.json) {
    std::cout << llm::ReadingJson(reading).dump(2) << "\n";
    return;
  }
  for (const auto& [slot, value] : llm::ReadingSlots(reading)) {
    std::cout << slot << ": " << value << "\n";
  }
}

}  // namespace

Run AddReadCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand(
      "read", "print how the offline writer reads an instruction (its frame and slots)");
  cmd->add_option("text", o->text, "the instruction, with {placeholders} for its images")
      ->required();
  cmd->add_option("--clicks", o->clicks, "points the user clicked (pointing mode)")
      ->capture_default_str();
  cmd->add_flag("--json", o->json, "print the reading as a JSON object");
  return [o] { RunReadCommand(*o); };
}

}  // namespace i2a::apps
