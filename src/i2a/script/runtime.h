// Internal to script/: the state of one run (limits and what has been used of them, print
// output, trace) and the registry the cycle collector works from.
//
// Value operations deep inside the interpreter reach the active run through Runtime::Current()
// (one per thread, set for the length of a run by ActiveRuntime). Outside a run, as when a host
// builds values, there is none: the free functions below then check nothing.
//
//   internal::CheckStringSize(a.size() + b.size());   // before concatenating
//   internal::Tick();                                  // one step of work
#pragma once

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <unordered_set>
#include <vector>

#include "i2a/script/limits.h"
#include "i2a/script/trace.h"
#include "i2a/script/value.h"

namespace i2a::script::internal {

// Every container created during runs, so that reference cycles among them can be broken.
class Heap {
 public:
  void Track(const std::shared_ptr<GcObject>& object);
  // registers every container reachable from `v` (values a host hands to the interpreter)
  void TrackReachable(const Value& v);
  // clears the containers that only other tracked containers reach (cycle garbage); anything a
  // reference from outside (host, interpreter globals, a C++ local) reaches is kept
  void Collect();
  size_t tracked() const { return objects_.size(); }

 private:
  void PruneExpired();
  std::vector<std::weak_ptr<GcObject>> objects_;
  size_t prune_at_ = 1024;
};

class Runtime {
 public:
  Runtime(const Limits& limits, Heap& heap);
  // the run on this thread, or null
  static Runtime* Current();

  const Limits& limits() const { return limits_; }
  Heap& heap() { return heap_; }

  // one step of work: checks the step limit, and the clock every 1024 steps
  void Tick() {
    if (++steps_ > limits_.max_steps || (steps_ & 1023) == 0) CheckStepsAndTime();
  }
  int64_t steps() const { return steps_; }
  double ElapsedSeconds() const;
  void ChargeMemory(size_t bytes);
  void CheckStringSize(size_t bytes) const;
  void CheckContainerSize(const char* type, size_t size) const;
  void CheckLoopIterations(int64_t iterations) const;
  // throws when the native stack below the start of the run is deeper than allowed
  void CheckStack() const;
  // marks the native stack position the run started at
  void SetStackBase(const void* base) { stack_base_ = static_cast<const char*>(base); }

  // a program function is being entered / left
  void EnterCall();
  void LeaveCall() { --depth_; }

  void Print(std::string_view text);
  const std::string& output() const { return output_; }
  void AddTrace(TraceEntry entry);
  // a traced call the trace had no room for
  void DropTrace() { ++trace_dropped_; }
  std::vector<TraceEntry>& trace() { return trace_; }
  int64_t trace_dropped() const { return trace_dropped_; }
  bool trace_enabled() const {
    return static_cast<int64_t>(trace_.size()) < limits_.max_trace_entries;
  }

  // names of the program's functions called so far
  void NoteCall(const std::string& function) { called_.insert(function); }
  const std::unordered_set<std::string>& called() const { return called_; }

 private:
  void CheckStepsAndTime();
  const Limits& limits_;
  Heap& heap_;
  std::chrono::steady_clock::time_point start_;
  int64_t steps_ = 0;
  int64_t memory_ = 0;
  int depth_ = 0;
  bool timed_out_ = false;
  const char* stack_base_ = nullptr;
  std::string output_;
  std::vector<TraceEntry> trace_;
  int64_t trace_dropped_ = 0;
  std::unordered_set<std::string> called_;
};

// Makes `runtime` the current one for its lifetime (restoring the previous one after).
class ActiveRuntime {
 public:
  explicit ActiveRuntime(Runtime* runtime);
  ~ActiveRuntime();
  ActiveRuntime(const ActiveRuntime&) = delete;
  ActiveRuntime& operator=(const ActiveRuntime&) = delete;

 private:
  Runtime* previous_;
};

// The same checks on the current run; no-ops outside a run.
void Tick();
void ChargeMemory(size_t bytes);
void CheckStringSize(size_t bytes);
void CheckContainerSize(const char* type, size_t size);
void Track(const std::shared_ptr<GcObject>& object);

// Destroys values whose containers may nest deeply without recursing on the native stack: the
// destructors of lists, tuples, dicts, scopes and functions hand their contents here.
void ReleaseDeferred(std::vector<Value>& values);

}  // namespace i2a::script::internal
