// The observer list: every hook reaches every observer in the order they were added, frames go
// to each observer that takes them, and a program's failure image gets the first answer of an
// observer that keeps images.
#include "i2a/agent/observer_list.h"

#include <gtest/gtest.h>

namespace i2a::agent {
namespace {

// writes each hook it sees into a shared list, under its name
class Logging : public EpisodeObserver {
 public:
  Logging(std::string name, std::vector<std::string>& log, bool frames, std::string answer = "")
      : name_(std::move(name)), log_(log), frames_(frames), answer_(std::move(answer)) {}

  world::MotionHook Motion() override {
    if (!frames_) return {};
    return {.frame = [this](const Image& f) { Note("frame " + std::to_string(f.cols)); },
            .view = world::ViewName::kFront,
            .carry_frames = 3};
  }
  void Started(const EpisodeStart&) override { Note("started"); }
  void ProgramStarted(int attempt) override { Note("program " + std::to_string(attempt)); }
  void ProgramRan(const script::RunResult&) override { Note("ran"); }
  void Segmented(int call, const api::Segmentation&) override {
    Note("segmented " + std::to_string(call));
  }
  void Retrieved(int call, const api::Retrieval&) override {
    Note("retrieved " + std::to_string(call));
  }
  void Checked(int call, const api::Check& c) override {
    Note("checked " + std::to_string(call) + " " + c.function);
  }
  void Verified(const VerifyEvent& e) override {
    Note("verified " + std::to_string(e.verification.attempt));
  }
  void Replanned(int attempt, const std::string& follow_up) override {
    Note("replanned " + std::to_string(attempt) + " " + follow_up);
  }
  void Executed(const ExecutedAction&) override { Note("executed"); }
  std::string FailureImage(const Image&, const Image&) override {
    Note("failure image");
    return answer_;
  }
  void Finished(const EpisodeRecord&) override { Note("finished"); }

 private:
  void Note(const std::string& what) { log_.push_back(name_ + ": " + what); }

  std::string name_;
  std::vector<std::string>& log_;
  bool frames_;
  std::string answer_;
};

// overrides nothing: every hook's default
class Silent : public EpisodeObserver {};

TEST(ObserverList, EveryHookReachesEveryObserverInOrder) {
  std::vector<std::string> log;
  ObserverList list;
  list.Add(std::make_shared<Logging>("a", log, false));
  list.Add(std::make_shared<Silent>());
  list.Add(std::make_shared<Logging>("b", log, false));
  list.Started({});
  list.ProgramStarted(2);
  list.Segmented(1, {});
  list.Retrieved(2, {});
  list.ProgramRan({});
  list.Executed({});
  list.Checked(3, {.function = "IsInside"});
  list.Verified({.verification = {.attempt = 2}});
  list.Replanned(2, "again");
  list.Finished({});
  EXPECT_EQ(log, (std::vector<std::string>{"a: started",
                                           "b: started",
                                           "a: program 2",
                                           "b: program 2",
                                           "a: segmented 1",
                                           "b: segmented 1",
                                           "a: retrieved 2",
                                           "b: retrieved 2",
                                           "a: ran",
                                           "b: ran",
                                           "a: executed",
                                           "b: executed",
                                           "a: checked 3 IsInside",
                                           "b: checked 3 IsInside",
                                           "a: verified 2",
                                           "b: verified 2",
                                           "a: replanned 2 again",
                                           "b: replanned 2 again",
                                           "a: finished",
                                           "b: finished"}));
}

TEST(ObserverList, FramesGoToEachObserverThatTakesThem) {
  std::vector<std::string> log;
  ObserverList list;
  list.Add(std::make_shared<Silent>());
  list.Add(std::make_shared<Logging>("a", log, true));
  list.Add(std::make_shared<Logging>("b", log, false));
  list.Add(std::make_shared<Logging>("c", log, true));
  world::MotionHook hook = list.Motion();
  ASSERT_TRUE(hook.frame);
  // the settings of the first observer that takes frames
  EXPECT_EQ(hook.view, world::ViewName::kFront);
  EXPECT_EQ(hook.carry_frames, 3);
  hook.frame(Image(2, 5, CV_8UC3));
  EXPECT_EQ(log, (std::vector<std::string>{"a: frame 5", "c: frame 5"}));
}

TEST(ObserverList, TakesNoFramesWhenNoObserverDoes) {
  std::vector<std::string> log;
  ObserverList list;
  EXPECT_FALSE(list.Motion().frame);
  list.Add(std::make_shared<Logging>("a", log, false));
  EXPECT_FALSE(list.Motion().frame);
}

TEST(ObserverList, FailureImageAnswersWithTheFirstObserverThatKeepsIt) {
  std::vector<std::string> log;
  ObserverList list;
  EXPECT_NE(list.FailureImage({}, {}).find("nothing saved"), std::string::npos);
  list.Add(std::make_shared<Logging>("a", log, false));
  list.Add(std::make_shared<Logging>("b", log, false, "saved as image 1"));
  list.Add(std::make_shared<Logging>("c", log, false, "kept too"));
  EXPECT_EQ(list.FailureImage({}, {}), "saved as image 1");
  // every observer still got the images
  EXPECT_EQ(log,
            (std::vector<std::string>{"a: failure image", "b: failure image", "c: failure image"}));
}

}  // namespace
}  // namespace i2a::agent
