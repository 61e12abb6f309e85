// Benchmarks of the world's three hot operations: building a model from a scene, one
// pick-and-place with settling, and one observation (RGB + segmentation of both views).
#include <benchmark/benchmark.h>

#include "i2a/world/world.h"

namespace i2a::world {
namespace {

SceneSpec FiveObjects() {
  SceneSpec s;
  const char* colours[] = {"red", "green", "yellow", "purple"};
  for (int i = 0; i < 4; ++i) {
    s.objects.push_back({.name = colours[i], .kind = "block",
                         .shape = assets::MakeBox({0.07, 0.07, 0.07}), .texture = colours[i],
                         .position = {0.33 + 0.1 * i, -0.35 + 0.1 * i, 0}, .yaw = 0.3 * i});
  }
  s.objects.push_back({.name = "container", .kind = "container",
                       .shape = assets::MakeContainer({0.16, 0.16, 0.05}, 0.004),
                       .texture = "blue", .position = {0.55, 0.3, 0}, .fixed = true});
  return s;
}

void BM_BuildWorld5Objects(benchmark::State& state) {
  SceneSpec scene = FiveObjects();
  World warm(scene);  // the texture catalogue is built once per process, not per world
  for (auto _ : state) {
    World w(scene);
    benchmark::DoNotOptimize(w.num_objects());
  }
}
BENCHMARK(BM_BuildWorld5Objects)->Unit(benchmark::kMillisecond);

// what an episode pays before its first image: the model plus the GL context and uploads
void BM_BuildWorldAndFirstObservation(benchmark::State& state) {
  SceneSpec scene = FiveObjects();
  World warm(scene);
  for (auto _ : state) {
    World w(scene);
    benchmark::DoNotOptimize(w.Observe().top.rgb.data);
  }
}
BENCHMARK(BM_BuildWorldAndFirstObservation)->Unit(benchmark::kMillisecond);

void BM_PickPlaceWithSettling(benchmark::State& state) {
  World w(FiveObjects());
  Snapshot start = w.Save();
  long steps = 0;
  for (auto _ : state) {
    state.PauseTiming();
    w.Restore(start);
    state.ResumeTiming();
    ActionResult r = w.Execute(Action::Simple({0.33, -0.35}, 0, {0.55, 0.3}, 0.5));
    steps += r.settle_steps;
  }
  state.counters["settle_steps"] = benchmark::Counter(steps, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_PickPlaceWithSettling)->Unit(benchmark::kMillisecond);

void BM_RenderBothViews(benchmark::State& state) {
  World w(FiveObjects(), {.scale = static_cast<int>(state.range(0))});
  w.Render(ViewName::kTop);  // the GL context is made on first use
  for (auto _ : state) {
    View top = w.Render(ViewName::kTop);
    View front = w.Render(ViewName::kFront);
    benchmark::DoNotOptimize(top.rgb.data);
    benchmark::DoNotOptimize(front.rgb.data);
  }
}
BENCHMARK(BM_RenderBothViews)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace i2a::world
