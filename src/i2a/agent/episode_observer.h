// What an episode shows an observer (its trace, trace/) beyond its record: the scene before
// anything moved with the prompt's images, each program run with its host calls, the API's
// segmentations, retrievals and checks (api::ApiObserver), each program's verify() with its
// verdict, the follow-up the writer gets, each action with the views after it, frames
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

// a program's verify() ran on the scene its main() left
struct VerifyEvent {
  Verification verification;  // its verdict, checks and what the robot saw
  script::RunResult run;      // the call (its host calls, what it printed)
};

// Every hook does nothing unless overridden, so that an observer implements only the ones it
// needs; several observers watch one episode through an ObserverList (agent/observer_list.h).
class EpisodeObserver : public api::ApiObserver {
 public:
  // what is taken while an action runs: the hook's frames go to the observer (none by default)
  virtual world::MotionHook Motion() { return {}; }
  virtual void Started(const EpisodeStart& start) {}
  // a program of writer answer `attempt` (1-based) is about to be checked and run; the API's
  // events that follow belong to it
  virtual void ProgramStarted(int attempt) {}
  // it ran (not called when the check refused it)
  virtual void ProgramRan(const script::RunResult& result) {}
  void Segmented(int call, const api::Segmentation& segmentation) override {}
  void Retrieved(int call, const api::Retrieval& retrieval) override {}
  void Checked(int call, const api::Check& check) override {}
  // the program's verify() ran after its main() returned (not called with --no-verify, nor
  // for a program without verify())
  virtual void Verified(const VerifyEvent& event) {}
  // the writer is asked again after answer `attempt`, with this message (the error, or the
  // unmet verdict with what the robot sees)
  virtual void Replanned(int attempt, const std::string& follow_up) {}
  virtual void Executed(const ExecutedAction& action) {}
  // the program's SaveFailureImage(): keeps the views; returns what the program is told, or
  // nothing when this observer keeps no images
  virtual std::string FailureImage(const Image& top, const Image& front) { return ""; }
  // the episode's record, its last event
  virtual void Finished(const EpisodeRecord& record) {}
};

}  // namespace i2a::agent
