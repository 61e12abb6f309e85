// `i2a tasks [--json]`: the task list with levels, templates and step budgets.
#include <cstdio>

#include "i2a/apps/commands.h"
#include "i2a/core/json.h"
#include "i2a/tasks/task.h"

namespace i2a::apps {
namespace {

Json TaskJson(const tasks::TaskInfo& t) {
  Json levels = Json::array();
  for (assets::Level l : t.levels) levels.push_back(assets::LevelName(l));
  return {{"name", t.name},      {"number", t.number},       {"levels", levels},
          {"template", t.templ}, {"max_steps", t.max_steps}, {"action_budget", t.max_steps + 2}};
}

void RunTasks(bool json) {
  Json all = Json::array();
  for (const std::string& name : tasks::TaskNames()) {
    all.push_back(TaskJson(tasks::FindTask(name).info()));
  }
  if (json) {
    std::printf("%s\n", all.dump(2).c_str());
    return;
  }
  for (const Json& t : all) {
    std::string levels;
    for (const Json& l : t["levels"]) levels += (levels.empty() ? "" : ",") + l.get<std::string>();
    std::printf("%02d %-28s %-9s max steps %-2d  %s\n", t["number"].get<int>(),
                t["name"].get<std::string>().c_str(), levels.c_str(), t["max_steps"].get<int>(),
                t["template"].get<std::string>().c_str());
  }
}

}  // namespace

Run AddTasksCommand(CLI::App& app) {
  auto json = std::make_shared<bool>(false);
  CLI::App* cmd = app.add_subcommand("tasks", "list tasks with levels, templates, step budgets");
  cmd->add_flag("--json", *json, "print JSON");
  return [json] { RunTasks(*json); };
}

}  // namespace i2a::apps
