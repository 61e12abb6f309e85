// What the Instruct2Act API drives: the current top view and a way to execute actions. The agent
// implements it over a task episode; tests implement it over a bare world.
#pragma once

#include <string>

#include "i2a/perception/frame.h"
#include "i2a/world/camera.h"
#include "i2a/world/world.h"

namespace i2a::api {

// what the robot itself knows after an action: whether the suction cup held an object (its
// vacuum sensor), or the spatula's blade met one (its force sensor), and how many actions it has executed. Never the task's verdict: a program (and
// the writer that reads its errors) must not learn whether the task succeeded.
struct ExecutionReport {
  bool held = false;  // the cup held an object while it moved (the blade pushed one)
  int steps = 0;      // actions executed in the episode so far
};

class Robot {
 public:
  virtual ~Robot() = default;
  // the top view now, with ground truth for oracle backends (labels per object id)
  virtual perception::Frame Observe() = 0;
  // the front view now, with ground truth for oracle backends like Observe's
  virtual perception::Frame ObserveFront() = 0;
  virtual const world::CameraModel& top_camera() const = 0;
  // the end effector the robot holds (the task hands it over, as VIMA's tasks do)
  virtual world::EndEffector tool() const = 0;
  // whether the robot still takes actions: false once the episode is over (the evaluation
  // stops the robot, as VIMA's loop stops at done); a program that acts then is halted
  virtual bool accepting() const = 0;
  // executes one action (only while accepting)
  virtual ExecutionReport Execute(const world::Action& action) = 0;
  virtual int steps() const = 0;
  // saves the current images for a failure; returns where, or why nothing was saved
  virtual std::string SaveFailureImage() = 0;
};

}  // namespace i2a::api
