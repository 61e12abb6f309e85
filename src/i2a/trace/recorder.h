// An episode's trace as it runs: a Recorder is the episode's observer (agent::EpisodeObserver)
// and keeps what the trace page shows: the first views and the prompt's images, each program
// run with its host calls, segmentations, retrievals and checks, its verify()'s verdict and
// the follow-up the writer got (the replan), each action with the views after it,
// the frames of the animation, the program's failure images and the record. When the episode
// is over it writes the page (trace/page.h) into its folder, for every episode or only for
// failed ones.
//
//   auto recorder = std::make_shared<trace::Recorder>("out/trace", trace::Keep::kAlways);
//   agent::EpisodeOptions o{.task = "rotate", .observer = recorder};
//   agent::RunEpisode(o);   // writes out/trace/index.html and its images
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "i2a/agent/episode_observer.h"

namespace i2a::trace {

// a program run of one writer answer, and what the API saw in it, by call index
struct AttemptTrace {
  int attempt = 0;
  std::optional<script::RunResult> run = {};  // none when the program check refused it
  std::vector<std::pair<int, api::Segmentation>> segmentations = {};
  std::vector<std::pair<int, api::Retrieval>> retrievals = {};
  std::vector<std::pair<int, api::Check>> checks = {};
  std::optional<agent::VerifyEvent> verify = {};  // its verify() after main() returned
  std::string follow_up = {};  // what the writer was sent after it, when it was asked again
};

struct ActionTrace {
  int attempt = 0;  // the answer whose program executed it (0 for the oracle)
  agent::ExecutedAction executed;
  size_t first_frame = 0, end_frame = 0;  // its frames in Trace::frames
};

struct Trace {
  std::optional<agent::EpisodeStart> start;
  world::CameraModel top_camera;
  std::vector<AttemptTrace> attempts;
  std::vector<ActionTrace> actions;
  std::vector<Image> frames;                            // the animation, across all actions
  std::vector<std::pair<Image, Image>> failure_images;  // top and front
  agent::EpisodeRecord record;
};

enum class Keep { kAlways, kFailures };

// where a page goes when the episode ends, and for which episodes
struct Destination {
  std::string dir;  // made when needed
  Keep keep = Keep::kAlways;
};

class Recorder : public agent::EpisodeObserver {
 public:
  explicit Recorder(std::vector<Destination> destinations);
  Recorder(std::string dir, Keep keep) : Recorder({{std::move(dir), keep}}) {}

  const Trace& trace() const { return trace_; }
  // the folders the page was written to
  const std::vector<std::string>& written() const { return written_; }

  world::MotionHook Motion() override;
  void Started(const agent::EpisodeStart& start) override;
  void ProgramStarted(int attempt) override;
  void ProgramRan(const script::RunResult& result) override;
  void Segmented(int call, const api::Segmentation& segmentation) override;
  void Retrieved(int call, const api::Retrieval& retrieval) override;
  void Checked(int call, const api::Check& check) override;
  void Verified(const agent::VerifyEvent& event) override;
  void Replanned(int attempt, const std::string& follow_up) override;
  void Executed(const agent::ExecutedAction& action) override;
  std::string FailureImage(const Image& top, const Image& front) override;
  void Finished(const agent::EpisodeRecord& record) override;

 private:
  AttemptTrace& current();

  std::vector<Destination> destinations_;
  Trace trace_;
  size_t action_first_frame_ = 0;
  std::vector<std::string> written_;
};

// the most frames an animation keeps; later ones are left out
constexpr size_t kMaxFrames = 600;

}  // namespace i2a::trace
