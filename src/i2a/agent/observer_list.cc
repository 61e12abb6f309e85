#include "i2a/agent/observer_list.h"

namespace i2a::agent {

void ObserverList::Add(std::shared_ptr<EpisodeObserver> observer) {
  observers_.push_back(std::move(observer));
}

world::MotionHook ObserverList::Motion() {
  std::vector<std::function<void(const Image&)>> takers;
  world::MotionHook combined;
  for (const auto& o : observers_) {
    world::MotionHook hook = o->Motion();
    if (!hook.frame) continue;
    if (takers.empty()) combined = hook;
    takers.push_back(std::move(hook.frame));
  }
  if (takers.empty()) return {};
  combined.frame = [takers = std::move(takers)](const Image& frame) {
    for (const auto& take : takers) take(frame);
  };
  return combined;
}

void ObserverList::Started(const EpisodeStart& start) {
  for (const auto& o : observers_) o->Started(start);
}

void ObserverList::ProgramStarted(int attempt) {
  for (const auto& o : observers_) o->ProgramStarted(attempt);
}

void ObserverList::ProgramRan(const script::RunResult& result) {
  for (const auto& o : observers_) o->ProgramRan(result);
}

void ObserverList::Segmented(int call, const api::Segmentation& segmentation) {
  for (const auto& o : observers_) o->Segmented(call, segmentation);
}

void ObserverList::Retrieved(int call, const api::Retrieval& retrieval) {
  for (const auto& o : observers_) o->Retrieved(call, retrieval);
}

void ObserverList::Checked(int call, const api::Check& check) {
  for (const auto& o : observers_) o->Checked(call, check);
}

void ObserverList::Verified(const VerifyEvent& event) {
  for (const auto& o : observers_) o->Verified(event);
}

void ObserverList::Replanned(int attempt, const std::string& follow_up) {
  for (const auto& o : observers_) o->Replanned(attempt, follow_up);
}

void ObserverList::Executed(const ExecutedAction& action) {
  for (const auto& o : observers_) o->Executed(action);
}

std::string ObserverList::FailureImage(const Image& top, const Image& front) {
  std::string answer;
  for (const auto& o : observers_) {
    std::string said = o->FailureImage(top, front);
    if (answer.empty()) answer = std::move(said);
  }
  return answer.empty() ? "no observer of this episode keeps images: nothing saved" : answer;
}

void ObserverList::Finished(const EpisodeRecord& record) {
  for (const auto& o : observers_) o->Finished(record);
}

}  // namespace i2a::agent
