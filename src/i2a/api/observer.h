// What the API shows an observer (an episode's trace) while a program runs, beyond what the
// program gets back: the masks each segmentation found on which image, and each retrieval's
// crops with their scores and the one it chose. Each event names the API call it happened in:
// 0 for the program's first API call, in call order, which is the order of the interpreter's
// trace of host calls (script::RunResult::trace). The checks a program makes after acting
// (IsInside, ...) show what they looked at and what they decided.
//
//   struct Log : api::ApiObserver {
//     void Segmented(int call, const api::Segmentation& s) override { ... }
//     void Retrieved(int call, const api::Retrieval& r) override { ... }
//   } log;
//   api::Api bindings(robot, *segmenter, *retriever, {.observer = &log});
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "i2a/core/image.h"
#include "i2a/perception/frame.h"

namespace i2a::api {

struct Segmentation {
  Image image = {};                            // what was segmented (the top view, a template)
  std::vector<Mask> masks = {};                // in the order the program got them
  std::vector<perception::Point> points = {};  // the point prompts, when there were any
};

struct Retrieval {
  std::vector<Image> crops = {};    // the candidates, in the program's order
  std::string text_query = {};      // the query's words, or empty for an image query
  Image image_query = {};           // the query's image (empty for words)
  std::vector<double> scores = {};  // one per crop
  std::vector<int> excluded = {};   // indices the program said were taken
  std::optional<int> chosen = {};   // none when nothing matched (the call raised)
};

// a check a program made on a view (IsInside, IsRotated, OutOfPlace, InZone, TouchesLine)
struct Check {
  std::string function = {};     // "IsInside"
  Image image = {};              // the view the masks it looked at are drawn on (the newest)
  std::vector<Mask> masks = {};  // the masks it compared, in the order `looked` names them
  std::string looked = {};       // what it looked at, in words
  std::string decided = {};      // its verdict, in words
};

class ApiObserver {
 public:
  virtual ~ApiObserver() = default;
  virtual void Segmented(int call, const Segmentation& segmentation) = 0;
  virtual void Retrieved(int call, const Retrieval& retrieval) = 0;
  // a check's verdict (an observer that shows no checks ignores them)
  virtual void Checked(int call, const Check& check) {}
};

}  // namespace i2a::api
