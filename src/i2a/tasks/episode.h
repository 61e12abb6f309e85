// A running task instance: the world built from an EpisodeSpec, the actions taken so far, and
// the judgement after each one (VIMA's rules: goals met stage by stage, distractors off the
// targets and away from the goal objects, goal objects inside the workspace, at most max_steps + 2 actions;
// the sweeping tasks' count in a zone and the line no swept object may reach).
//
//   tasks::Episode ep(tasks::FindTask("rotate").Sample(assets::Level::kL1, 3));
//   while (!ep.status().done) {
//     auto a = ep.OracleAction();
//     if (!a) break;
//     ep.Act(*a);
//   }
//   ep.Finish();               // no more actions: judge the end state
//   ep.status().success, ep.status().failure   // "task: wrong container", ...
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "i2a/tasks/episode_spec.h"
#include "i2a/tasks/task.h"
#include "i2a/world/world.h"

namespace i2a::tasks {

struct Status {
  bool done = false;
  bool success = false;
  std::string failure;  // empty on success or while running
};

class Episode {
 public:
  explicit Episode(EpisodeSpec spec, world::WorldOptions options = {});

  const EpisodeSpec& spec() const { return spec_; }
  const Task& task() const { return task_; }
  world::World& world() { return *world_; }
  const world::World& world() const { return *world_; }
  const Status& status() const { return status_; }
  int steps() const { return steps_; }
  Progress progress() const { return {stage_}; }
  // the most actions this episode accepts
  int action_budget() const { return spec_.max_steps + 2; }

  // executes one action and judges the new state (status() then says where the episode
  // stands); refused with InputError once done
  world::ActionResult Act(const world::Action& action);
  // the planner has no more actions: a running episode ends as a failure naming what is missing
  const Status& Finish();
  // the task's oracle for the current state (nothing when it sees nothing left to do)
  std::optional<world::Action> OracleAction() const;

 private:
  // the state after an action taken at stage `stage_before`
  void Judge(size_t stage_before);
  bool StageMet(size_t stage) const;
  bool GoalMet(const Goal& goal) const;
  // VIMA's distractor check on a stage, both branches: a distractor within pos_eps of a goal's
  // target, or a goal object within pos_eps of a distractor; the reason, "" when it passes
  std::string DistractorConflict(size_t stage) const;
  std::string OutOfBounds() const;
  bool ReachedLaterGoalOutOfOrder() const;
  std::string UnmetReason() const;
  void BeginStage();
  // the sweeping tasks' rule in place of the stages
  void JudgeSweep();
  std::string SweepShortfall() const;

  EpisodeSpec spec_;
  const Task& task_;
  std::unique_ptr<world::World> world_;
  Status status_;
  int steps_ = 0;
  size_t stage_ = 0;
  // a sweeping task: a dragged object's corner entered the line during an action
  bool line_reached_ = false;
  std::vector<Vec3> stage_start_;  // object positions (by id - 1) when the current stage began
};

}  // namespace i2a::tasks
