#include "i2a/tasks/episode.h"

#include <cmath>

#include "i2a/core/error.h"
#include "i2a/tasks/goals.h"

namespace i2a::tasks {

Episode::Episode(EpisodeSpec spec, world::WorldOptions options)
    : spec_(std::move(spec)),
      task_(FindTask(spec_.task)),
      world_(std::make_unique<world::World>(spec_.scene, options)) {
  BeginStage();
}

void Episode::BeginStage() {
  stage_start_.clear();
  for (int id = 1; id <= world_->num_objects(); ++id) {
    stage_start_.push_back(world_->Object(id).pose.position);
  }
}

bool Episode::GoalMet(const Goal& g) const { return tasks::GoalMet(g, *world_, spec_.yaw_eps); }

bool Episode::StageMet(size_t stage) const {
  for (const Goal& g : spec_.stages[stage].goals) {
    if (!GoalMet(g)) return false;
  }
  return true;
}

std::string Episode::DistractorConflict(size_t stage) const {
  for (int d : spec_.distractors) {
    Vec3 p = world_->Object(d).pose.position;
    for (const Goal& g : spec_.stages[stage].goals) {
      if (DistXY(p, g.target) < g.pos_eps) return "distractor left on a target";
      if (DistXY(p, world_->Object(g.object).pose.position) < g.pos_eps) {
        return "goal object beside a distractor";
      }
    }
  }
  return "";
}

std::string Episode::OutOfBounds() const {
  for (int id : spec_.dragged) {
    Vec3 p = world_->Object(id).pose.position;
    if (!world::kBounds.ContainsXY(p.x, p.y)) return spec_.scene.objects[id - 1].name;
  }
  return "";
}

bool Episode::ReachedLaterGoalOutOfOrder() const {
  // a later stage's target counts only when the object was not already there when the current
  // stage began (the object starts on the restore target of pick_in_order_then_restore)
  for (size_t later = stage_ + 1; later < spec_.stages.size(); ++later) {
    for (const Goal& g : spec_.stages[later].goals) {
      bool started_there = DistXY(stage_start_[g.object - 1], g.target) < g.pos_eps;
      if (!started_there && GoalMet(g)) return true;
    }
  }
  return false;
}

void Episode::Judge(size_t stage_before) {
  if (std::string who = OutOfBounds(); !who.empty()) {
    status_ = {true, false, "task: " + who + " left the workspace"};
    return;
  }
  if (spec_.sweep) {
    JudgeSweep();
    return;
  }
  while (stage_ < spec_.stages.size() && StageMet(stage_) && DistractorConflict(stage_).empty()) {
    ++stage_;
    BeginStage();
  }
  if (stage_ == spec_.stages.size()) {
    status_ = {true, true, ""};
    return;
  }
  if (spec_.fail_out_of_order && ReachedLaterGoalOutOfOrder()) {
    status_ = {true, false, "task: " + spec_.order_failure};
    return;
  }
  if (spec_.fail_without_progress && stage_ == stage_before) {
    status_ = {true, false, "task: an action met no next goal (" + UnmetReason() + ")"};
    return;
  }
  if (steps_ >= action_budget()) {
    status_ = {true, false,
               "task: step budget of " + std::to_string(action_budget()) + " actions used up (" +
                   UnmetReason() + ")"};
  }
}

void Episode::JudgeSweep() {
  const SweepRule& rule = *spec_.sweep;
  if (line_reached_) {
    status_ = {true, false, "task: " + rule.line_failure};
    return;
  }
  for (int d : spec_.distractors) {
    if (AnyCornerIn(*world_, d, rule.zone)) {
      status_ = {true, false, "task: a distractor was swept into the zone"};
      return;
    }
  }
  int swept = CountSwept(spec_, *world_);
  if (swept > rule.count) {
    status_ = {true, false,
               "task: too many swept (" + std::to_string(swept) + " where " +
                   std::to_string(rule.count) + " were asked)"};
  } else if (swept == rule.count) {
    status_ = {true, true, ""};
  } else if (steps_ >= action_budget()) {
    status_ = {true, false,
               "task: step budget of " + std::to_string(action_budget()) + " actions used up (" +
                   SweepShortfall() + ")"};
  }
}

std::string Episode::SweepShortfall() const {
  return "too few swept (" + std::to_string(CountSwept(spec_, *world_)) + " of " +
         std::to_string(spec_.sweep->count) + ")";
}

std::string Episode::UnmetReason() const {
  if (spec_.sweep) return SweepShortfall();
  const GoalStage& stage = spec_.stages[stage_];
  if (StageMet(stage_)) {
    if (std::string conflict = DistractorConflict(stage_); !conflict.empty()) return conflict;
  }
  if (stage_ > 0) return stage.name + " not done";
  for (const Goal& g : stage.goals) {
    if (GoalMet(g)) continue;
    world::ObjectState s = world_->Object(g.object);
    if (DistXY(s.pose.position, g.target) < g.pos_eps) return "not rotated";
    // resting in another base than the target one
    for (int b : spec_.bases) {
      Vec3 base = world_->Object(b).pose.position;
      if (DistXY(base, g.target) > 1e-6 && DistXY(s.pose.position, base) < g.pos_eps) {
        return "wrong container";
      }
    }
    return spec_.scene.objects[g.object - 1].name + " not at its target";
  }
  return stage.name + " not done";
}

world::ActionResult Episode::Act(const world::Action& action) {
  if (status_.done) {
    throw InputError("episode is over (" +
                     std::string(status_.success ? "success" : status_.failure) +
                     "): no more actions are accepted");
  }
  size_t stage_before = stage_;
  if (spec_.sweep) {
    // the line is checked on the way: a block pushed across it and beyond still reached it
    world_->set_step_watch([this](const world::World& w) {
      for (int id : spec_.dragged) {
        line_reached_ = line_reached_ || AnyCornerIn(w, id, spec_.sweep->line);
      }
    });
  }
  world::ActionResult result = world_->Execute(action);
  world_->set_step_watch({});
  ++steps_;
  Judge(stage_before);
  return result;
}

const Status& Episode::Finish() {
  if (!status_.done) status_ = {true, false, "task: " + UnmetReason()};
  return status_;
}

std::optional<world::Action> Episode::OracleAction() const {
  if (status_.done) return std::nullopt;
  return task_.Oracle(spec_, *world_, progress());
}

}  // namespace i2a::tasks
