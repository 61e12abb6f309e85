// One run of an episode as the web page watches it: the events the page polls for, in order,
// as JSON ({"type": "start" | "program" | "segmentation" | "retrieval" | "check" | "frame" |
// "action" | "ran" | "verified" | "replan" | "finished", ...}, docs/api.md), and the observer
// that makes them while the episode runs, after the trace's recorder (trace::Recorder) in an
// agent::ObserverList, which has written the trace page that the "finished" event links when it
// comes. A program's looking again shows as its checks ("check": what it looked at and decided),
// its verify()'s verdict ("verified") and, when that says not done, the writer's follow-up
// ("replan") before the next answer's "program".
//
//   auto log = std::make_shared<web::RunLog>();
//   o.observer = web::WatchRun(log, "out/serve/ab12/1", "/trace/ab12/1/");
//   agent::RunEpisode(o);            // on a worker thread
//   std::string page = log->Since(0, 1);   // on the server's: {"events": [...], "next", ...}
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "i2a/agent/episode_observer.h"
#include "i2a/core/json.h"

namespace i2a::web {

// a PNG of `rgb` as a data URL (data:image/png;base64,...), for the page's <img> elements
std::string PngDataUrl(const Image& rgb);

// the events of one run; thread-safe (one writer, many readers). Each event is kept as its
// JSON text, made once: a poll copies text, not the images' values.
class RunLog {
 public:
  void Add(const Json& event);
  // the run is over: the "finished" event was the last one
  void Finish(const Json& event);
  bool done() const;
  // the JSON text of {"events": the events from index `from` on, "next": the index after them,
  // "done", "run": `run`}
  std::string Since(size_t from, int run) const;

 private:
  mutable std::mutex mutex_;
  std::vector<std::string> events_;
  bool done_ = false;
};

// shows the episode to `log` as it runs; its "finished" event links the trace page at
// `trace_url` (a folder URL ending in '/')
class RunObserver : public agent::EpisodeObserver {
 public:
  RunObserver(std::shared_ptr<RunLog> log, std::string trace_url);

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
  void Finished(const agent::EpisodeRecord& record) override;

 private:
  std::shared_ptr<RunLog> log_;
  std::string trace_url_;
  size_t frames_ = 0;
};

// the observer of a run: its trace page written into `trace_dir`, which the page reaches at
// `trace_url`, and its events shown to `log`
std::shared_ptr<agent::EpisodeObserver> WatchRun(std::shared_ptr<RunLog> log,
                                                 const std::string& trace_dir,
                                                 const std::string& trace_url);

}  // namespace i2a::web
