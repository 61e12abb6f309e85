#include "i2a/web/sessions.h"

#include <malloc.h>

#include <random>

// gperftools' tcmalloc's own call to hand its free pages back, where tcmalloc is the process's
// allocator (the i2a command links it): malloc_trim reaches only glibc's heaps. Weak, so that a
// process with glibc's allocator alone (the tests, the Python module) finds it null.
extern "C" void MallocExtension_ReleaseFreeMemory() __attribute__((weak));

namespace i2a::web {

void ReturnFreedMemory() {
  if (MallocExtension_ReleaseFreeMemory) {
    MallocExtension_ReleaseFreeMemory();
  } else {
    malloc_trim(0);
  }
}

void BoundHeaps(int heaps) { mallopt(M_ARENA_MAX, heaps); }

Session::~Session() {
  if (worker_.joinable()) worker_.join();
}

bool Session::running() const {
  std::lock_guard lock(mutex_);
  return log_ && !log_->done();
}

int Session::Start(std::function<void(std::shared_ptr<RunLog>, int)> work) {
  std::lock_guard lock(mutex_);
  if (log_ && !log_->done()) {
    throw HttpError(409, "run " + std::to_string(runs_) +
                             " of this session is still going; wait for its outcome");
  }
  // the previous run has finished its log: its thread is ending
  if (worker_.joinable()) worker_.join();
  log_ = std::make_shared<RunLog>();
  int run = ++runs_;
  worker_ = std::thread(std::move(work), log_, run);
  return run;
}

std::string Session::Events(size_t from) const {
  std::lock_guard lock(mutex_);
  if (!log_) throw HttpError(404, "this session has not run anything yet");
  return log_->Since(from, runs_);
}

std::string Sessions::Create() {
  std::lock_guard lock(mutex_);
  EndIdle(Clock::now());
  if (entries_.size() >= static_cast<size_t>(limits_.max_sessions)) {
    throw HttpError(429, "too many sessions: " + std::to_string(limits_.max_sessions) +
                             " are open; try again when one has been idle for " +
                             std::to_string(static_cast<int>(limits_.idle_seconds)) + " s");
  }
  std::random_device random;
  std::string id;
  while (id.empty() || entries_.count(id)) {
    uint64_t bits = (static_cast<uint64_t>(random()) << 32) | random();
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(bits));
    id = hex;
  }
  entries_[id] = {std::make_shared<Session>(id), Clock::now()};
  return id;
}

std::shared_ptr<Session> Sessions::Find(const std::string& id) {
  std::lock_guard lock(mutex_);
  EndIdle(Clock::now());
  auto it = entries_.find(id);
  if (it == entries_.end()) {
    throw HttpError(404, "no session '" + id + "' (it never was, or it ended after " +
                             std::to_string(static_cast<int>(limits_.idle_seconds)) +
                             " s idle); reload the page");
  }
  it->second.seen = Clock::now();
  return it->second.session;
}

size_t Sessions::size() const {
  std::lock_guard lock(mutex_);
  return entries_.size();
}

void Sessions::EndIdle(Clock::time_point now) {
  std::chrono::duration<double> idle(limits_.idle_seconds);
  size_t before = entries_.size();
  for (auto it = entries_.begin(); it != entries_.end();) {
    bool idle_now = now - it->second.seen >= idle && !it->second.session->running();
    it = idle_now ? entries_.erase(it) : std::next(it);
  }
  // their last runs' events are gone (unless a request still holds the session)
  if (entries_.size() < before) ReturnFreedMemory();
}

}  // namespace i2a::web
