// Benchmarks of perception on one 128 x 256 top view rendered by the world: the classic
// segmenter alone, and segmentation plus retrieval as a program does it (crops, one image query
// with the prompt template, one text query). Scenes are the seed-0 episodes of a task with
// three objects (visual_manipulation) and of the busiest one, seven objects with one inside a
// base (pick_in_order_then_restore). The presence check a word query makes first
// (perception/presence.h) is timed alone, for the dragged object's words and for words nothing
// on the table looks like.
//
//   taskset -c 0 build/i2a_benchmarks --benchmark_filter=Perception --benchmark_repetitions=5
#include <benchmark/benchmark.h>

#include <opencv2/core.hpp>

#include "i2a/perception/presence.h"
#include "i2a/perception/retriever.h"
#include "i2a/perception/segmenter.h"
#include "i2a/tasks/prompt_assets.h"
#include "i2a/tasks/task.h"

namespace i2a::perception {
namespace {

const char* const kTasks[] = {"visual_manipulation", "pick_in_order_then_restore"};

// the task's top view and its dragged object's template, rendered once
struct Observation {
  Frame top, dragged;
  std::string description;
};

const Observation& Rendered(int task) {
  // one core: OpenCV's own thread pool only adds overhead on images this small
  cv::setNumThreads(1);
  static Observation cache[std::size(kTasks)];
  Observation& o = cache[task];
  if (o.top.rgb.empty()) {
    tasks::EpisodeSpec spec = tasks::FindTask(kTasks[task]).Sample(assets::Level::kL1, 0);
    world::World w(spec.scene);
    o.top.rgb = w.Observe().top.rgb.clone();
    const tasks::Placeholder* p = spec.FindPlaceholder("dragged_obj");
    for (const tasks::PromptImage& image : tasks::RenderPlaceholders(spec, {})) {
      if (image.name == "dragged_obj") o.dragged.rgb = image.top.rgb.clone();
    }
    o.description = p->description;
  }
  return o;
}

void BM_PerceptionSegment(benchmark::State& state) {
  const Observation& o = Rendered(static_cast<int>(state.range(0)));
  size_t masks = 0;
  // a segmenter of its own each time: one remembers the views it segmented
  for (auto _ : state) masks = MakeSegmenter("classic")->Segment(o.top, {}).size();
  state.SetLabel(kTasks[state.range(0)]);
  state.counters["masks"] = static_cast<double>(masks);
}
BENCHMARK(BM_PerceptionSegment)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_PerceptionSegmentAndRetrieve(benchmark::State& state) {
  const Observation& o = Rendered(static_cast<int>(state.range(0)));
  auto segmenter = MakeSegmenter("classic");
  auto retriever = MakeRetriever("features");
  // the template's crop is made once, as a program's first query makes it
  Crop query = MakeCrops(o.dragged, segmenter->Segment(o.dragged, {}))[0];
  Retrieve(*retriever, {query}, Query::Text(o.description));  // builds the vocabulary
  for (auto _ : state) {
    std::vector<Crop> crops = MakeCrops(o.top, MakeSegmenter("classic")->Segment(o.top, {}));
    benchmark::DoNotOptimize(Retrieve(*retriever, crops, Query::Image(query)));
    benchmark::DoNotOptimize(Retrieve(*retriever, crops, Query::Text(o.description)));
  }
  state.SetLabel(kTasks[state.range(0)]);
}
BENCHMARK(BM_PerceptionSegmentAndRetrieve)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_PerceptionPresence(benchmark::State& state) {
  const Observation& o = Rendered(static_cast<int>(state.range(0)));
  auto retriever = MakeRetriever("features");
  std::vector<Crop> crops = MakeCrops(o.top, MakeSegmenter("classic")->Segment(o.top, {}));
  std::string text = state.range(1) ? o.description : "the purple paisley star";
  bool absent = false;
  for (auto _ : state) absent = WhyAbsent(*retriever, crops, text).has_value();
  state.SetLabel(std::string(kTasks[state.range(0)]) + ": '" + text + "'");
  state.counters["refused"] = absent;
}
BENCHMARK(BM_PerceptionPresence)
    ->Args({0, 1})
    ->Args({0, 0})
    ->Args({1, 1})
    ->Args({1, 0})
    ->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace i2a::perception
