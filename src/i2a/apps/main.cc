// i2a: the instruct2act command line. See `i2a --help` and README.md.
#include <iostream>
#include <map>

#include "i2a/apps/commands.h"
#include "i2a/core/error.h"

namespace {

// one line on stderr, as the command-line contract says
int Fail(const std::string& message, int status) {
  std::string line = message;
  for (char& c : line) {
    if (c == '\n') c = ' ';
  }
  std::cerr << "error: " << line << "\n";
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"instruct2act: instructions to robot actions through LLM-written programs"};
  app.require_subcommand(1, 1);
  std::map<CLI::App*, i2a::apps::Run> runs;
  auto add = [&](i2a::apps::Run run) { runs[app.get_subcommands({}).back()] = std::move(run); };
  add(i2a::apps::AddTasksCommand(app));
  add(i2a::apps::AddEpisodeCommand(app));
  add(i2a::apps::AddBenchCommand(app));
  add(i2a::apps::AddPromptCommand(app));
  add(i2a::apps::AddReadCommand(app));
  add(i2a::apps::AddPerceiveCommand(app));
  add(i2a::apps::AddRenderCommand(app));
  add(i2a::apps::AddDemoCommand(app));
  add(i2a::apps::AddServeCommand(app));
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    return Fail(e.what(), 2);
  }
  try {
    for (auto& [sub, run] : runs) {
      if (sub->parsed()) run();
    }
  } catch (const i2a::InputError& e) {
    return Fail(e.what(), 2);
  } catch (const std::exception& e) {
    return Fail(e.what(), 1);
  }
  return 0;
}
