// What the API shows an observer (an episode's trace) while a program runs, beyond what the
// program gets back: the masks each segmentation found on which image, and each retrieval's
// crops with their scores and the one it chose. Each event names the API call it happened in:
// 0 for the program's first API call, in call order, which is the order of the interpreter's
// trace of host calls (script::RunResult::trace).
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

class ApiObserver {
 public:
  virtual ~ApiObserver() = default;
  virtual void Segmented(int call, const Segmentation& segmentation) = 0;
  virtual void Retrieved(int call, const Retrieval& retrieval) = 0;
};

}  // namespace i2a::api
