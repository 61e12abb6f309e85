// What an episode shows an observer (its trace, trace/) beyond its record: the scene before
// anything moved with the prompt's images, each program run with its host calls, the API's
// segmentations and retrievals (api::ApiObserver), each action with the views after it, frames
// while it runs (through the world's motion hook), the images a program saves, and the record
// at the end. Without an observer
// (EpisodeOptions::observer null) nothing is rendered beyond what the episode needs; with one,
// the episode runs the same, only slower.
//
//   auto recorder = std::make_shared<trace::Recorder>(...);   // an EpisodeObserver
//   agent::EpisodeOptions o{.task = "rotate", .observer = recorder};
//   agent::RunEpisode(o);   // recorder->Finished(record) is its last call
#pragma once

#include <string>
#include <vector>

#include "i2a/agent/episode_record.h"
#include "i2a/api/api.h"
#include "i2a/script/interpreter.h"
#include "i2a/world/world.h"

namespace i2a::agent {

// the episode as the robot first sees it
struct EpisodeStart {
  Image top = {}, front = {};
  const world::CameraModel* top_camera = nullptr;  // the episode's; lives as long as it does
  std::vector<api::Template> prompt = {};          // the instruction's images (multimodal)
  std::vector<perception::Point> clicks = {};      // a pointing user's clicks on `top`
};

// one executed action and the views after it
struct ExecutedAction {
  world::Action action;
  world::ActionResult result;
  Image top, front;
};

class EpisodeObserver : public api::ApiObserver {
 public:
  // what is taken while an action runs: the hook's frames go to the observer
  virtual world::MotionHook Motion() = 0;
  virtual void Started(const EpisodeStart& start) = 0;
  // a program of writer answer `attempt` (1-based) is about to be checked and run; the API's
  // events that follow belong to it
  virtual void ProgramStarted(int attempt) = 0;
  // it ran (not called when the check refused it)
  virtual void ProgramRan(const script::RunResult& result) = 0;
  virtual void Executed(const ExecutedAction& action) = 0;
  // the program's SaveFailureImage(): keeps the views; returns what the program is told
  virtual std::string FailureImage(const Image& top, const Image& front) = 0;
  // the episode's record, its last event
  virtual void Finished(const EpisodeRecord& record) = 0;
};

}  // namespace i2a::agent
