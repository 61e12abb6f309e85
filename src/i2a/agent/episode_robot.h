// The API's robot over a task episode: observations come from the episode's world (with the
// scene's descriptions as ground-truth labels), actions go through the episode so that the task
// judges each one, and the episode's observer (its trace), when there is one, sees each action
// and keeps the failure images.
#pragma once

#include <string>

#include "i2a/agent/episode_observer.h"
#include "i2a/api/api.h"
#include "i2a/api/robot.h"
#include "i2a/tasks/episode.h"
#include "i2a/tasks/prompt_assets.h"

namespace i2a::agent {

class EpisodeRobot : public api::Robot {
 public:
  // `observer` may be null (SaveFailureImage then says nothing was saved); the frames carry the
  // ground truth (the segmentation image, drawn for it) only with `truth`, for backends that
  // read it (perception::Segmenter::reads_truth)
  EpisodeRobot(tasks::Episode& episode, EpisodeObserver* observer, bool truth = true);

  perception::Frame Observe() override;
  perception::Frame ObserveFront() override;
  const world::CameraModel& top_camera() const override;
  world::EndEffector tool() const override;
  bool accepting() const override;
  api::ExecutionReport Execute(const world::Action& action) override;
  int steps() const override;
  std::string SaveFailureImage() override;

  double world_ms() const { return world_ms_; }
  double render_ms() const { return render_ms_; }
  // the actions executed through this robot, as the robot knows them ("pick at (0.512,
  // -0.103), place at (0.600, 0.200), turned 0 degrees: held an object")
  const std::vector<std::string>& executed() const { return executed_; }

 private:
  // the current `view`, its ground truth only with truth_
  perception::Frame Look(world::ViewName view);

  tasks::Episode& episode_;
  EpisodeObserver* observer_;
  std::vector<std::string> labels_;
  bool truth_;
  double world_ms_ = 0, render_ms_ = 0;
  std::vector<std::string> executed_;
};

// executes `action` in the episode and shows it to `observer` (null for none): the frames while
// it runs and the views after it
world::ActionResult ActShown(tasks::Episode& episode, const world::Action& action,
                             EpisodeObserver* observer);
// shows the episode as it starts to `observer` (null for none)
void ShowStart(tasks::Episode& episode, EpisodeObserver* observer,
               const std::vector<api::Template>& prompt,
               const std::vector<perception::Point>& clicks);

// an executed action as the robot knows it: "pick at (0.512, -0.103), place at (0.600, 0.200),
// turned 0 degrees clockwise: held an object", "push from (0.640, 0.100) towards (0.450, 0.000):
// moved an object"
std::string DescribeAction(const world::Action& action, const world::ActionResult& result);

// the scene's object descriptions by id ("red heart" at [1]), for ground-truth frames
std::vector<std::string> SceneLabels(const world::SceneSpec& scene);
// the prompt images as API templates (top views, with their ground truth where `truth` draws it);
// each renders its front view with `options` when a program asks for it, adding the time to
// `*render_ms`
std::vector<api::Template> MakeTemplates(const tasks::EpisodeSpec& spec,
                                         const std::vector<tasks::PromptImage>& images,
                                         const world::WorldOptions& options,
                                         tasks::PromptTruth truth,
                                         std::shared_ptr<double> render_ms);

}  // namespace i2a::agent
