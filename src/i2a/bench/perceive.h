// Perception measured against the renderer's ground truth (`i2a perceive`): for each (task,
// level, seed) the episode's workspace is built and observed, its prompt assets rendered, and
// the chosen segmenter and retriever run on them as a program would run them.
//
// Segmentation: predicted masks of the top view are matched one-to-one to the ground-truth
// objects (Hungarian assignment on IoU); a pair counts when its IoU is at least 0.5.
// recall = matched objects / objects, precision = matched masks / masks, mean IoU = the sum of
// matched IoUs / objects (an object nothing matched adds 0).
// Retrieval: each object placeholder's asset is segmented and its largest crop is the query
// against the workspace crops; image_top1 / text_top1 = how often the best crop is that object,
// for the image query and for the placeholder's description as a text query. scene_match =
// how often a scene placeholder's object, matched to the workspace crops by the Hungarian
// assignment on crop similarity, lands on the same object (objects of the scene that are not in
// the workspace do not count). Rates are percent; mean IoU is a fraction. With after_actions the
// views after each action of the task's oracle are segmented and scored too, so objects placed
// inside bases count.
//
//   bench::PerceiveOptions o{.tasks = {"rotate"}, .levels = {"L1"}, .seeds = {0, 1, 2}};
//   Json report = bench::RunPerceive(o);   // {"segmentation": {...}, "retrieval": {...}, ...}
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "i2a/core/json.h"
#include "i2a/perception/retriever.h"
#include "i2a/perception/segmenter.h"

namespace i2a::bench {

struct PerceiveOptions {
  std::vector<std::string> tasks;
  std::vector<std::string> levels;
  bool tasks_named = true;  // as BenchOptions::tasks_named
  std::vector<uint64_t> seeds;
  int jobs = 1;
  int scale = 1;  // image scale (128*scale x 256*scale)
  std::string segmenter = "classic", retriever = "features";
  perception::SegmentOptions processing;
  perception::ModelFiles models;  // the sam and clip backends' files and device
  int max_failures = 200;  // how many failure notes the report keeps
  // when set, each episode with a failure leaves TASK_LEVEL_SEED.png here: the top view, its
  // ground truth and the predicted masks, numbered as the crops are
  std::string pictures_dir;
  // also score segmentation on the top view after each action of the task's oracle (objects
  // placed inside containers, on pallets, in bowls); retrieval is scored on the first view only
  bool after_actions = false;
};

// counts over one or more episodes
struct PerceiveCounts {
  int objects = 0, masks = 0, matched = 0;
  double iou_sum = 0;
  int text_queries = 0, text_hits = 0;
  int image_queries = 0, image_hits = 0;
  int scene_objects = 0, scene_hits = 0;

  void Add(const PerceiveCounts& other);
  // {"segmentation": {...}, "retrieval": {...}}; a rate with nothing to count is null
  Json ToJson() const;
};

// one episode's counts, what went wrong in it and how long the stages took
struct PerceiveEpisode {
  std::string task, level;
  uint64_t seed = 0;
  PerceiveCounts counts{};
  std::vector<std::string> failures{};  // "missed object 'red heart' (best IoU 0.31)", ...
  double segmentation_ms = 0;           // the top view
  std::vector<double> retrieval_ms{};   // one per query (scene matching counts as one)
};

// one episode with the given backends (they are used from many threads at once)
PerceiveEpisode EvaluateEpisode(const PerceiveOptions& options,
                                const perception::Segmenter& segmenter,
                                const perception::Retriever& retriever, const std::string& task,
                                const std::string& level, uint64_t seed);

// every episode of the grid, in parallel; the report is the same for any number of jobs
Json RunPerceive(const PerceiveOptions& options);

}  // namespace i2a::bench
