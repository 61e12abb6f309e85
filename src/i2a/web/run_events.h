// One run of an episode as the web page watches it: the events the page polls for, in order,
// as JSON ({"type": "start" | "program" | "segmentation" | "retrieval" | "frame" | "action" |
// "ran" | "finished", ...}, docs/api.md), and the observer that makes them while the episode
// runs and writes its trace page (trace::Recorder) beside.
//
//   auto log = std::make_shared<web::RunLog>();
//   o.observer = std::make_shared<web::RunObserver>(log, "out/serve/ab12/1", "/trace/ab12/1/");
//   agent::RunEpisode(o);            // on a worker thread
//   Json page = log->Since(0);        // on the server's: {"events": [...], "next", "done"}
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "i2a/core/json.h"
#include "i2a/trace/recorder.h"

namespace i2a::web {

// a PNG of `rgb` as a data URL (data:image/png;base64,...), for the page's <img> elements
std::string PngDataUrl(const Image& rgb);

// the events of one run; thread-safe (one writer, many readers)
class RunLog {
 public:
  void Add(Json event);
  // the run is over: the "finished" event was the last one
  void Finish(Json event);
  bool done() const;
  // {"events": the events from index `from` on, "next": the index after them, "done"}
  Json Since(size_t from) const;

 private:
  mutable std::mutex mutex_;
  std::vector<Json> events_;
  bool done_ = false;
};

// shows the episode to `log` as it runs and writes its trace page into `trace_dir`, which the
// page reaches at `trace_url` (a folder URL ending in '/')
class RunObserver : public agent::EpisodeObserver {
 public:
  RunObserver(std::shared_ptr<RunLog> log, std::string trace_dir, std::string trace_url);

  world::MotionHook Motion() override;
  void Started(const agent::EpisodeStart& start) override;
  void ProgramStarted(int attempt) override;
  void ProgramRan(const script::RunResult& result) override;
  void Segmented(int call, const api::Segmentation& segmentation) override;
  void Retrieved(int call, const api::Retrieval& retrieval) override;
  void Executed(const agent::ExecutedAction& action) override;
  std::string FailureImage(const Image& top, const Image& front) override;
  void Finished(const agent::EpisodeRecord& record) override;

 private:
  std::shared_ptr<RunLog> log_;
  trace::Recorder recorder_;
  std::string trace_url_;
  size_t frames_ = 0;
};

}  // namespace i2a::web
