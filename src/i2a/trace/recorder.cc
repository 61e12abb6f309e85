#include "i2a/trace/recorder.h"

#include "i2a/trace/page.h"

namespace i2a::trace {

Recorder::Recorder(std::vector<Destination> destinations)
    : destinations_(std::move(destinations)) {}

world::MotionHook Recorder::Motion() {
  return {.frame = [this](const Image& frame) {
    if (trace_.frames.size() < kMaxFrames) trace_.frames.push_back(frame);
  }};
}

void Recorder::Started(const agent::EpisodeStart& start) {
  trace_.start = start;
  trace_.top_camera = *start.top_camera;
  trace_.start->top_camera = &trace_.top_camera;
}

void Recorder::ProgramStarted(int attempt) { trace_.attempts.push_back({.attempt = attempt}); }

AttemptTrace& Recorder::current() {
  // API events come only while a program runs, after ProgramStarted
  if (trace_.attempts.empty()) trace_.attempts.emplace_back();
  return trace_.attempts.back();
}

void Recorder::ProgramRan(const script::RunResult& result) { current().run = result; }

void Recorder::Segmented(int call, const api::Segmentation& segmentation) {
  current().segmentations.emplace_back(call, segmentation);
}

void Recorder::Retrieved(int call, const api::Retrieval& retrieval) {
  current().retrievals.emplace_back(call, retrieval);
}

void Recorder::Checked(int call, const api::Check& check) {
  current().checks.emplace_back(call, check);
}

void Recorder::Verified(const agent::VerifyEvent& event) { current().verify = event; }

void Recorder::Replanned(int attempt, const std::string& follow_up) {
  for (AttemptTrace& a : trace_.attempts) {
    if (a.attempt == attempt) a.follow_up = follow_up;
  }
}

void Recorder::Executed(const agent::ExecutedAction& action) {
  int attempt = trace_.attempts.empty() ? 0 : trace_.attempts.back().attempt;
  trace_.actions.push_back({attempt, action, action_first_frame_, trace_.frames.size()});
  action_first_frame_ = trace_.frames.size();
}

std::string Recorder::FailureImage(const Image& top, const Image& front) {
  trace_.failure_images.emplace_back(top, front);
  return "saved in the trace as failure image " + std::to_string(trace_.failure_images.size());
}

void Recorder::Finished(const agent::EpisodeRecord& record) {
  trace_.record = record;
  for (const Destination& d : destinations_) {
    if (d.keep == Keep::kFailures && record.success) continue;
    WriteTrace(d.dir, trace_);
    written_.push_back(d.dir);
  }
}

}  // namespace i2a::trace
