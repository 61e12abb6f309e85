#include "i2a/tasks/task.h"

#include <algorithm>
#include <memory>

#include "i2a/core/error.h"
#include "i2a/tasks/goals.h"
#include "i2a/tasks/task_factories.h"

namespace i2a::tasks {
namespace {

// how far a distractor is moved from a target it stands on
constexpr double kDistractorClearance = 0.12;

std::vector<Vec3> StageTargets(const GoalStage& stage) {
  std::vector<Vec3> targets;
  for (const Goal& g : stage.goals) targets.push_back(g.target);
  return targets;
}

struct Registry {
  std::vector<std::unique_ptr<Task>> tasks;
  Registry() {
    tasks.push_back(internal::MakeVisualManipulation());
    tasks.push_back(internal::MakeSceneUnderstanding());
    tasks.push_back(internal::MakeRotate());
    tasks.push_back(internal::MakeRearrange());
    tasks.push_back(internal::MakeRearrangeThenRestore());
    tasks.push_back(internal::MakeNovelAdj());
    tasks.push_back(internal::MakeNovelNoun());
    tasks.push_back(internal::MakeNovelAdjAndNoun());
    tasks.push_back(internal::MakeTwist());
    tasks.push_back(internal::MakeFollowMotion());
    tasks.push_back(internal::MakeFollowOrder());
    tasks.push_back(internal::MakeSweepWithoutExceeding());
    tasks.push_back(internal::MakeSweepWithoutTouching());
    tasks.push_back(internal::MakeSameTexture());
    tasks.push_back(internal::MakeSameShape());
    tasks.push_back(internal::MakeManipulateOldNeighbor());
    tasks.push_back(internal::MakePickInOrderThenRestore());
  }
};

const Registry& GetRegistry() {
  static const Registry registry;
  return registry;
}

// the tasks Instruct2Act reports, in VIMA's order
std::vector<std::string> SixTaskNames() {
  return {"visual_manipulation", "scene_understanding", "rotate",
          "rearrange", "rearrange_then_restore", "pick_in_order_then_restore"};
}

std::string Joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ", ") + n;
  return s;
}

}  // namespace

std::optional<world::Action> Task::Oracle(const EpisodeSpec& spec, const world::World& world,
                                          const Progress& progress) const {
  if (progress.stage >= spec.stages.size()) return std::nullopt;
  const GoalStage& stage = spec.stages[progress.stage];
  std::vector<Vec3> targets = StageTargets(stage);
  // clear distractors off the targets first: the goals cannot count while they sit there
  for (int d : spec.distractors) {
    for (const Goal& g : stage.goals) {
      if (DistXY(world.Object(d).pose.position, g.target) >= g.pos_eps) continue;
      std::optional<Vec3> spot = FreeSpotFor(world, d, targets, kDistractorClearance);
      if (spot) return MoveObjectAction(world, d, *spot);
    }
  }
  for (const Goal& g : stage.goals) {
    if (GoalMet(g, world, spec.yaw_eps)) continue;
    return MoveObjectAction(world, g.object, g.target,
                            g.check_yaw ? std::optional<double>(g.yaw) : std::nullopt);
  }
  return std::nullopt;
}

const Task& FindTask(std::string_view name) {
  for (const auto& t : GetRegistry().tasks) {
    if (t->info().name == name) return *t;
  }
  throw InputError("unknown task '" + std::string(name) + "'; known tasks: " +
                   Joined(TaskNames()));
}

std::vector<std::string> TaskNames() {
  std::vector<std::string> names;
  for (const auto& t : GetRegistry().tasks) names.push_back(t->info().name);
  return names;
}

std::vector<std::string> ParseTaskList(std::string_view text) {
  if (text == "all") return TaskNames();
  if (text == "six") return SixTaskNames();
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find(',', start);
    if (end == std::string_view::npos) end = text.size();
    std::string name(text.substr(start, end - start));
    if (name.empty()) throw InputError("empty task name in list '" + std::string(text) + "'");
    FindTask(name);
    if (std::find(out.begin(), out.end(), name) == out.end()) out.push_back(name);
    start = end + 1;
  }
  return out;
}

bool HasLevel(const TaskInfo& info, assets::Level level) {
  return std::find(info.levels.begin(), info.levels.end(), level) != info.levels.end();
}

void CheckLevel(const TaskInfo& info, assets::Level level) {
  if (HasLevel(info, level)) return;
  std::string levels;
  for (assets::Level l : info.levels) levels += (levels.empty() ? "" : ", ") + assets::LevelName(l);
  throw InputError("task " + info.name + " has no level " + assets::LevelName(level) +
                   "; it runs at " + levels);
}

bool IsTaskKeyword(std::string_view text) { return text == "six" || text == "all"; }

bool DefinesPair(const std::string& task, const std::string& level) {
  return HasLevel(FindTask(task).info(), assets::ParseLevel(level));
}

std::string CheckGridPairs(const std::vector<std::string>& tasks,
                           const std::vector<std::string>& levels, bool named) {
  std::vector<std::string> missing;
  for (const std::string& task : tasks) {
    for (const std::string& level : levels) {
      if (!DefinesPair(task, level)) missing.push_back(task + " " + level);
    }
  }
  if (missing.empty()) return "";
  if (named || missing.size() == tasks.size() * levels.size()) {
    throw InputError("no such task and level: " + Joined(missing) +
                     " (see i2a tasks; --tasks all or six runs only the pairs that exist)");
  }
  return "note: skipping the pairs no level defines: " + Joined(missing);
}

namespace internal {

std::vector<assets::Level> StandardLevels() {
  return {assets::Level::kL1, assets::Level::kL2, assets::Level::kL3};
}

}  // namespace internal
}  // namespace i2a::tasks
