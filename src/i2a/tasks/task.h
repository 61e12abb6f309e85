// A VIMA task: how it samples an episode for (level, seed), and its privileged oracle. Tasks are
// found by VIMA's names in a registry.
//
//   const tasks::Task& t = tasks::FindTask("visual_manipulation");
//   tasks::EpisodeSpec spec = t.Sample(assets::Level::kL2, 42);
//   for (const std::string& name : tasks::TaskNames()) ...
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "i2a/tasks/episode_spec.h"
#include "i2a/world/world.h"

namespace i2a::tasks {

struct TaskInfo {
  std::string name;        // VIMA's name, e.g. "rotate"
  int number = 0;          // VIMA's task number, e.g. 3
  std::string templ;       // the prompt template as VIMA writes it
  int max_steps = 1;       // VIMA's step budget (episodes may take max_steps + 2 actions)
  std::vector<assets::Level> levels;
};

// where the episode stands, for the oracle
struct Progress {
  size_t stage = 0;  // index of the first stage not yet met
};

class Task {
 public:
  virtual ~Task() = default;
  virtual const TaskInfo& info() const = 0;
  // the episode for (level, seed); the same arguments give the same spec on any machine
  virtual EpisodeSpec Sample(assets::Level level, uint64_t seed) const = 0;
  // the next action that makes progress, reading the true state; nothing when none is needed
  virtual std::optional<world::Action> Oracle(const EpisodeSpec& spec, const world::World& world,
                                              const Progress& progress) const;
};

// Turns a sweeping task's episode (sweep_without_exceeding, sweep_without_touching) half a turn
// about the workspace centre: every object, the zone and the line, so that the zone opens towards
// -x and the piles lie at small x. No default episode is turned; it is for tests that prove a
// program reads the layout from what it sees. Throws InputError for an episode of another task
// and for one already turned.
void TurnSweepLayout(EpisodeSpec& spec);

// whether the task runs at that level
bool HasLevel(const TaskInfo& info, assets::Level level);
// throws InputError naming the task's levels unless it runs at `level`
void CheckLevel(const TaskInfo& info, assets::Level level);

// the task of that name; throws InputError listing the known names
const Task& FindTask(std::string_view name);
// every task name, in VIMA's task order
std::vector<std::string> TaskNames();
// "six" -> the six tasks Instruct2Act reports, "all" -> every task, else a comma-separated list
// of task names (each checked)
std::vector<std::string> ParseTaskList(std::string_view text);
// whether the list is one of the keywords "six" and "all" rather than task names
bool IsTaskKeyword(std::string_view text);
// The grid tasks x levels asks for pairs no task defines (rotate has no L4, L4 holds four tasks
// only). With `named` tasks each pair was asked for, and such a pair is an InputError naming
// them, as is a grid with no pair that exists; with a keyword list the grid means the pairs that exist, and the answer is the note
// saying which were skipped ("" when none were).
std::string CheckGridPairs(const std::vector<std::string>& tasks,
                           const std::vector<std::string>& levels, bool named);
// whether task `task` runs at the level called `level`
bool DefinesPair(const std::string& task, const std::string& level);

}  // namespace i2a::tasks
