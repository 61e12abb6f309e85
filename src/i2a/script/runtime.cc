#include "i2a/script/runtime.h"

#include <cstdio>
#include <unordered_map>

namespace i2a::script::internal {
namespace {

thread_local Runtime* current_runtime = nullptr;

std::string FormatSeconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

}  // namespace

void Heap::Track(const std::shared_ptr<GcObject>& object) {
  objects_.push_back(object);
  if (objects_.size() >= prune_at_) PruneExpired();
}

void Heap::PruneExpired() {
  std::erase_if(objects_, [](const std::weak_ptr<GcObject>& w) { return w.expired(); });
  // weak references keep the memory of dead objects, so prune again once the list doubles
  prune_at_ = std::max<size_t>(1024, 2 * objects_.size());
}

void Heap::TrackReachable(const Value& v) {
  std::shared_ptr<GcObject> root = v.gc_shared();
  if (!root) return;
  std::unordered_set<GcObject*> seen{root.get()};
  std::vector<GcObject*> stack{root.get()};
  std::vector<GcObject*> refs;
  while (!stack.empty()) {
    GcObject* object = stack.back();
    stack.pop_back();
    Track(object->shared_from_this());
    refs.clear();
    object->AppendReferences(refs);
    for (GcObject* r : refs) {
      if (seen.insert(r).second) stack.push_back(r);
    }
  }
}

void Heap::Collect() {
  // hold every live tracked object once
  std::vector<std::shared_ptr<GcObject>> live;
  std::unordered_map<GcObject*, size_t> index;
  for (const std::weak_ptr<GcObject>& w : objects_) {
    if (std::shared_ptr<GcObject> p = w.lock()) {
      if (index.emplace(p.get(), live.size()).second) live.push_back(std::move(p));
    }
  }
  // references from outside the tracked set: all owners minus ours minus tracked ones
  std::vector<long> outside(live.size());
  for (size_t i = 0; i < live.size(); ++i) outside[i] = live[i].use_count() - 1;
  std::vector<GcObject*> refs;
  for (const std::shared_ptr<GcObject>& object : live) {
    refs.clear();
    object->AppendReferences(refs);
    for (GcObject* r : refs) {
      auto it = index.find(r);
      if (it != index.end()) --outside[it->second];
    }
  }
  // everything an outside reference reaches stays
  std::vector<char> reachable(live.size(), 0);
  std::vector<size_t> stack;
  for (size_t i = 0; i < live.size(); ++i) {
    if (outside[i] > 0) {
      reachable[i] = 1;
      stack.push_back(i);
    }
  }
  while (!stack.empty()) {
    size_t i = stack.back();
    stack.pop_back();
    refs.clear();
    live[i]->AppendReferences(refs);
    for (GcObject* r : refs) {
      auto it = index.find(r);
      if (it != index.end() && !reachable[it->second]) {
        reachable[it->second] = 1;
        stack.push_back(it->second);
      }
    }
  }
  // the rest is garbage held only by its own cycles: break them
  objects_.clear();
  for (size_t i = 0; i < live.size(); ++i) {
    if (reachable[i]) {
      objects_.push_back(live[i]);
    } else {
      live[i]->ClearReferences();
    }
  }
  prune_at_ = std::max<size_t>(1024, 2 * objects_.size());
}

Runtime::Runtime(const Limits& limits, Heap& heap)
    : limits_(limits), heap_(heap), start_(std::chrono::steady_clock::now()) {}

Runtime* Runtime::Current() { return current_runtime; }

double Runtime::ElapsedSeconds() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
}

void Runtime::CheckStepsAndTime() {
  if (steps_ > limits_.max_steps) {
    throw ResourceError("step limit " + std::to_string(limits_.max_steps) + " exceeded");
  }
  if (timed_out_ || ElapsedSeconds() > limits_.max_seconds) {
    timed_out_ = true;  // stays failed, so no later step (an except or finally) runs
    throw ResourceError("time limit " + FormatSeconds(limits_.max_seconds) + " s exceeded");
  }
}

void Runtime::ChargeMemory(size_t bytes) {
  memory_ += static_cast<int64_t>(bytes);
  if (memory_ > limits_.max_memory_bytes) {
    throw ResourceError("memory limit " + std::to_string(limits_.max_memory_bytes) +
                        " bytes exceeded");
  }
}

void Runtime::CheckStringSize(size_t bytes) const {
  if (bytes > static_cast<uint64_t>(limits_.max_string_bytes)) {
    throw ResourceError("string size limit " + std::to_string(limits_.max_string_bytes) +
                        " exceeded");
  }
}

void Runtime::CheckContainerSize(const char* type, size_t size) const {
  if (size > static_cast<uint64_t>(limits_.max_container_size)) {
    throw ResourceError(std::string(type) + " size limit " +
                        std::to_string(limits_.max_container_size) + " exceeded");
  }
}

void Runtime::CheckLoopIterations(int64_t iterations) const {
  if (iterations > limits_.max_loop_iterations) {
    throw ResourceError("loop iteration limit " + std::to_string(limits_.max_loop_iterations) +
                        " exceeded");
  }
}

void Runtime::CheckStack() const {
  const char* here = static_cast<const char*>(__builtin_frame_address(0));
  if (stack_base_ != nullptr && stack_base_ - here > limits_.max_stack_bytes) {
    throw ResourceError("stack limit " + std::to_string(limits_.max_stack_bytes) +
                        " bytes exceeded (expressions or calls nested too deeply)");
  }
}

void Runtime::EnterCall() {
  if (depth_ >= limits_.max_recursion_depth) {
    throw ResourceError("recursion depth limit " + std::to_string(limits_.max_recursion_depth) +
                        " exceeded");
  }
  ++depth_;
}

void Runtime::Print(std::string_view text) {
  if (output_.size() + text.size() > static_cast<uint64_t>(limits_.max_output_bytes)) {
    throw ResourceError("output size limit " + std::to_string(limits_.max_output_bytes) +
                        " exceeded");
  }
  output_ += text;
}

void Runtime::AddTrace(TraceEntry entry) {
  if (trace_enabled()) {
    trace_.push_back(std::move(entry));
  } else {
    DropTrace();
  }
}

ActiveRuntime::ActiveRuntime(Runtime* runtime) : previous_(current_runtime) {
  current_runtime = runtime;
}

ActiveRuntime::~ActiveRuntime() { current_runtime = previous_; }

void Tick() {
  if (current_runtime) current_runtime->Tick();
}

void ChargeMemory(size_t bytes) {
  if (current_runtime) current_runtime->ChargeMemory(bytes);
}

void CheckStringSize(size_t bytes) {
  if (current_runtime) current_runtime->CheckStringSize(bytes);
}

void CheckContainerSize(const char* type, size_t size) {
  if (current_runtime) current_runtime->CheckContainerSize(type, size);
}

void Track(const std::shared_ptr<GcObject>& object) {
  if (current_runtime) current_runtime->heap().Track(object);
}

void ReleaseDeferred(std::vector<Value>& values) {
  thread_local std::vector<Value> pending;
  thread_local bool draining = false;
  for (Value& v : values) {
    if (v.gc_object() != nullptr) pending.push_back(std::move(v));
  }
  values.clear();
  if (draining) return;
  draining = true;
  while (!pending.empty()) {
    // the last owner of a container dies here; its destructor appends its own contents
    Value v = std::move(pending.back());
    pending.pop_back();
  }
  draining = false;
}

}  // namespace i2a::script::internal
