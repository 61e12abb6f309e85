// The Instruct2Act API bound into the sandboxed interpreter: `obs`, `templates`, `BOUNDS` and
// the functions GetObsImage, SaveFailureImage, SAM, ImageCrop, CLIPRetrieval, get_objs_match,
// Pixel2Loc, PickPlace, Push, DistractorActions, RearrangeActions, RobotExecution, with the
// argument names of the paper, and CLIPClassify and MaskRotation, which VIMA's same-attribute
// and twist tasks need (an attribute shared across shapes, an angle shown only by pictures),
// and the checks a program makes on a fresh view after acting (IsInside, IsRotated, OutOfPlace,
// InZone, TouchesLine), which a program's verify() calls.
// The same registrations generate the documentation the prompt lists, so
// the two cannot disagree.
//
//   api::Api bindings(robot, *segmenter, *retriever, {});
//   script::Interpreter interp;
//   bindings.Bind(interp, templates);
//   script::RunResult r = interp.RunMain(program);
//   bindings.set_looking_only(true);     // verify(): the checks run, RobotExecution is refused
//   std::vector<api::SeenObject> seen = bindings.DescribeScene();   // what the robot sees now
//   std::string docs = api::ApiDocs();   // grouped by level, with signatures and docstrings
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "i2a/api/observer.h"
#include "i2a/api/robot.h"
#include "i2a/perception/retriever.h"
#include "i2a/perception/segmenter.h"
#include "i2a/script/interpreter.h"

namespace i2a::api {

// a prompt image a program reaches as templates['name']
struct Template {
  std::string name;
  perception::Frame frame;  // top view of the asset, with its ground truth
  bool scene = false;       // a whole scene rather than one object
  // renders the asset's front view, with its ground truth, when a program first asks for it
  // (few do); empty when the asset has none
  std::function<perception::Frame()> front = {};
};

struct ApiOptions {
  perception::SegmentOptions segment;
  // pointing mode: the user's clicks on the observation, SAM's default point prompts
  std::vector<perception::Point> clicks;
  // shown what segmentations and retrievals found (a trace); null for none
  ApiObserver* observer = nullptr;
  // where the episode's picks held nothing (table points, as the cup's sensor told): the Api adds
  // each pick that holds nothing, and every pick comes down kMissClearance from them, so that a
  // later program of the same episode (a replan) tries elsewhere on the object; null: the Api
  // remembers its own picks only
  std::vector<std::array<double, 2>>* missed_picks = nullptr;
};

// a check's verdict, as the record keeps it
struct CheckNote {
  std::string function;  // "IsInside"
  std::string looked;    // what it looked at, in words
  std::string decided;   // its verdict, in words
};

// an object the robot sees now: where its mask's centre is on the table and what the retriever
// calls it (its best texture and shape words)
struct SeenObject {
  double x = 0, y = 0;
  std::string texture, shape;
};

class Api {
 public:
  Api(Robot& robot, const perception::Segmenter& segmenter, const perception::Retriever& retriever,
      ApiOptions options);
  ~Api();

  // registers every function and sets obs, templates and BOUNDS
  void Bind(script::Interpreter& interp, const std::vector<Template>& templates);
  // time spent in segmentation and retrieval so far
  double perception_ms() const;
  // while set, the program only looks: RobotExecution raises (a program's verify())
  void set_looking_only(bool looking_only);
  // the checks made so far, in order
  const std::vector<CheckNote>& checks() const;
  // the objects the segmenter finds in the current top view, largest first, each with its place
  // and the retriever's words for it: perception only, never the scene's ground truth
  std::vector<SeenObject> DescribeScene();

  struct Impl;

 private:
  std::unique_ptr<Impl> impl_;
};

// the documentation of every API function, grouped by the paper's levels
std::string ApiDocs();
// the same, with docstrings only for the functions named in `detailed` and the others' signatures
// alone, for a prompt whose examples use a few of them (`llm::PromptInput::examples`)
std::string ApiDocs(const std::set<std::string>& detailed);

}  // namespace i2a::api
