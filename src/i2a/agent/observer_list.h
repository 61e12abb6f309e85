// Several observers of one episode (agent/episode_observer.h) as one: each hook goes to every
// observer in the order they were added, so that one that reads what another wrote (a page
// that links the trace page the recorder writes at Finished) is added after it.
//
//   auto list = std::make_shared<agent::ObserverList>();
//   list->Add(std::make_shared<trace::Recorder>("out/trace", trace::Keep::kAlways));
//   list->Add(my_live_view);                  // overrides only the hooks it needs
//   agent::EpisodeOptions o{.task = "rotate", .observer = list};
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "i2a/agent/episode_observer.h"

namespace i2a::agent {

class ObserverList : public EpisodeObserver {
 public:
  void Add(std::shared_ptr<EpisodeObserver> observer);

  // one hook whose frames go to every observer that takes frames; the view and frame counts
  // are those of the first of them (the world renders one view per action)
  world::MotionHook Motion() override;
  void Started(const EpisodeStart& start) override;
  void ProgramStarted(int attempt) override;
  void ProgramRan(const script::RunResult& result) override;
  void Segmented(int call, const api::Segmentation& segmentation) override;
  void Retrieved(int call, const api::Retrieval& retrieval) override;
  void Checked(int call, const api::Check& check) override;
  void Verified(const VerifyEvent& event) override;
  void Replanned(int attempt, const std::string& follow_up) override;
  void Executed(const ExecutedAction& action) override;
  // the first answer of an observer that kept the images
  std::string FailureImage(const Image& top, const Image& front) override;
  void Finished(const EpisodeRecord& record) override;

 private:
  std::vector<std::shared_ptr<EpisodeObserver>> observers_;
};

}  // namespace i2a::agent
