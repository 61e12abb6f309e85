// What the Instruct2Act API drives: the current top view and a way to execute actions. The agent
// implements it over a task episode; tests implement it over a bare world.
#pragma once

#include <optional>
#include <string>

#include "i2a/perception/frame.h"
#include "i2a/world/camera.h"
#include "i2a/world/world.h"

namespace i2a::api {

struct ExecutionReport {
  bool success = false;  // the task's goals hold
  bool done = false;     // the episode is over (success, failure, or the step budget used up)
  int steps = 0;         // actions executed in the episode so far
  std::optional<std::string> failure;
};

class Robot {
 public:
  virtual ~Robot() = default;
  // the top view now, with ground truth for oracle backends (labels per object id)
  virtual perception::Frame Observe() = 0;
  // the front view now (RGB only is enough)
  virtual Image ObserveFront() = 0;
  virtual const world::CameraModel& top_camera() const = 0;
  // executes one action; once the episode is over it executes nothing and says so
  virtual ExecutionReport Execute(const world::Action& action) = 0;
  virtual ExecutionReport Report() const = 0;
  // saves the current images for a failure; returns where, or why nothing was saved
  virtual std::string SaveFailureImage() = 0;
};

}  // namespace i2a::api
