// The browser sessions of `i2a serve`: each has its own episode runs, one at a time, on a
// thread of its own, and their events (web/run_events.h). At most `max_sessions` live at once;
// one not heard from for `idle_seconds` ends when the next request for any session comes,
// unless it is running. Sessions never share anything, so that several at once do not mix.
//
//   web::Sessions sessions(limits);
//   std::string id = sessions.Create();              // HttpError 429 when there are too many
//   std::shared_ptr<web::Session> s = sessions.Find(id);   // 404 unknown or ended
//   int run = s->Start([](web::RunLog& log) { ... });       // 409 while one runs
//   std::string page = s->Events(0);           // JSON text
#pragma once

#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "i2a/web/requests.h"
#include "i2a/web/run_events.h"

namespace i2a::web {

// hands the heaps' free pages back to the kernel (tcmalloc's ReleaseFreeMemory where it is the
// allocator, else glibc's malloc_trim): worlds keep what they free for the next one (world.cc).
// Called when a run ends and when sessions end; costs the next world its page faults again, a
// few milliseconds.
void ReturnFreedMemory();
// at most `heaps` glibc heaps (arenas) for the process, instead of one per thread that
// allocates at once (up to 8 per core): a heap keeps up to 256 MB free at its top (world.cc's
// trim threshold), which malloc_trim does not return, so a server whose every session ran an
// episode on a thread of its own kept one such heap per session. Call before any thread starts.
// (tcmalloc, the i2a command's allocator, has one heap with small caches per thread instead.)
void BoundHeaps(int heaps);

class Session {
 public:
  explicit Session(std::string id) : id_(std::move(id)) {}
  // waits for its run to end
  ~Session();
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;

  const std::string& id() const { return id_; }
  // runs `work(log, run)` on the session's thread, `run` numbered from 1; HttpError 409 while
  // the previous run is still going. `work` must end its log (RunLog::Finish).
  int Start(std::function<void(std::shared_ptr<RunLog>, int)> work);
  bool running() const;
  // the JSON text of the current run's events from index `from` on, with "run": its number
  // (RunLog::Since); HttpError 404 before the first run
  std::string Events(size_t from) const;

 private:
  std::string id_;
  mutable std::mutex mutex_;
  std::shared_ptr<RunLog> log_;
  int runs_ = 0;
  std::thread worker_;
};

class Sessions {
 public:
  explicit Sessions(const Limits& limits) : limits_(limits) {}

  // a new session's id (16 random hex digits); HttpError 429 when `max_sessions` are live
  std::string Create();
  // the live session of that id, now heard from; HttpError 404 when there is none
  std::shared_ptr<Session> Find(const std::string& id);
  size_t size() const;

 private:
  using Clock = std::chrono::steady_clock;
  struct Entry {
    std::shared_ptr<Session> session;
    Clock::time_point seen;
  };
  void EndIdle(Clock::time_point now);

  Limits limits_;
  mutable std::mutex mutex_;
  std::map<std::string, Entry> entries_;
};

}  // namespace i2a::web
