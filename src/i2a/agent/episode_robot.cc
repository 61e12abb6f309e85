#include "i2a/agent/episode_robot.h"

#include <cstdio>

#include "i2a/core/timer.h"
#include "i2a/tasks/sampling.h"

namespace i2a::agent {
std::string DescribeAction(const world::Action& a, const world::ActionResult& result) {
  char text[160];
  if (result.tool == world::EndEffector::kSpatula) {
    std::snprintf(text, sizeof text, "push from (%.3f, %.3f) towards (%.3f, %.3f): %s",
                  a.pose0_position[0], a.pose0_position[1], a.pose1_position[0],
                  a.pose1_position[1], result.pushed ? "moved an object" : "met nothing");
    return text;
  }
  // programs count turns clockwise; the world's yaw is counter-clockwise
  double clockwise = -RadToDeg(
      AngleDiff(Quat::FromXyzw(a.pose1_rotation).Yaw(), Quat::FromXyzw(a.pose0_rotation).Yaw()));
  std::snprintf(text, sizeof text,
                "pick at (%.3f, %.3f), place at (%.3f, %.3f), turned %.0f degrees clockwise: %s",
                a.pose0_position[0], a.pose0_position[1], a.pose1_position[0], a.pose1_position[1],
                clockwise + 0.0, result.picked != 0 ? "held an object" : "held nothing");
  return text;
}

std::vector<std::string> SceneLabels(const world::SceneSpec& scene) {
  std::vector<std::string> labels = {""};
  for (const world::ObjectSpec& o : scene.objects) labels.push_back(tasks::Describe(o));
  return labels;
}

std::vector<api::Template> MakeTemplates(const tasks::EpisodeSpec& spec,
                                         const std::vector<tasks::PromptImage>& images,
                                         const world::WorldOptions& options,
                                         tasks::PromptTruth truth,
                                         std::shared_ptr<double> render_ms) {
  std::vector<api::Template> out;
  for (const tasks::PromptImage& p : images) {
    const tasks::Placeholder* ph = spec.FindPlaceholder(p.name);
    std::vector<std::string> labels = SceneLabels(ph->scene);
    perception::Frame f{p.top.rgb, p.top.segmentation, labels};
    auto front = [placeholder = *ph, options, truth, labels, render_ms] {
      Stopwatch t;
      world::View v =
          tasks::RenderPlaceholder(placeholder, options, world::ViewName::kFront, truth);
      *render_ms += t.ElapsedMs();
      return perception::Frame{v.rgb, v.segmentation, labels};
    };
    out.push_back({p.name, std::move(f), p.type == tasks::Placeholder::Type::kScene, front});
  }
  return out;
}

world::ActionResult ActShown(tasks::Episode& episode, const world::Action& action,
                             EpisodeObserver* observer) {
  if (!observer) return episode.Act(action);
  world::World& w = episode.world();
  w.set_motion_hook(observer->Motion());
  world::ActionResult result;
  try {
    result = episode.Act(action);
  } catch (...) {
    w.set_motion_hook({});
    throw;
  }
  w.set_motion_hook({});
  observer->Executed(
      {action, result, w.ObserveRgb(world::ViewName::kTop), w.ObserveRgb(world::ViewName::kFront)});
  return result;
}

void ShowStart(tasks::Episode& episode, EpisodeObserver* observer,
               const std::vector<api::Template>& prompt,
               const std::vector<perception::Point>& clicks) {
  if (!observer) return;
  world::World& w = episode.world();
  observer->Started({w.ObserveRgb(world::ViewName::kTop), w.ObserveRgb(world::ViewName::kFront),
                     &w.camera(world::ViewName::kTop), prompt, clicks});
}

EpisodeRobot::EpisodeRobot(tasks::Episode& episode, EpisodeObserver* observer, bool truth)
    : episode_(episode),
      observer_(observer),
      labels_(SceneLabels(episode.spec().scene)),
      truth_(truth) {}

perception::Frame EpisodeRobot::Look(world::ViewName view) {
  Stopwatch t;
  world::World& w = episode_.world();
  perception::Frame f{w.ObserveRgb(view), {}, labels_};
  if (view == world::ViewName::kTop) f.depth = w.ObserveTopDepth();
  if (truth_) f.truth = w.Observe(view).segmentation;
  render_ms_ += t.ElapsedMs();
  return f;
}

perception::Frame EpisodeRobot::Observe() { return Look(world::ViewName::kTop); }

perception::Frame EpisodeRobot::ObserveFront() { return Look(world::ViewName::kFront); }

const world::CameraModel& EpisodeRobot::top_camera() const {
  return episode_.world().camera(world::ViewName::kTop);
}

world::EndEffector EpisodeRobot::tool() const { return episode_.spec().scene.end_effector; }

bool EpisodeRobot::accepting() const { return !episode_.status().done; }

int EpisodeRobot::steps() const { return episode_.steps(); }

api::ExecutionReport EpisodeRobot::Execute(const world::Action& action) {
  Stopwatch t;
  world::ActionResult result = ActShown(episode_, action, observer_);
  world_ms_ += t.ElapsedMs();
  executed_.push_back(DescribeAction(action, result));
  return {result.picked != 0 || result.pushed, episode_.steps()};
}

std::string EpisodeRobot::SaveFailureImage() {
  if (!observer_) return "no trace was asked for (--trace DIR): nothing saved";
  world::World& w = episode_.world();
  return observer_->FailureImage(w.ObserveRgb(world::ViewName::kTop),
                                 w.ObserveRgb(world::ViewName::kFront));
}

}  // namespace i2a::agent
