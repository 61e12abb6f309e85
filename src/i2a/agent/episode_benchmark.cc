// Benchmark of one whole episode as `i2a bench` runs it: task sampling and world build, the
// prompt-asset renders, the program in the interpreter with default perception on its
// observations, and the pick-and-place physics. The stages an episode reports are kept as
// counters (mean milliseconds per episode), so a change shows where its time went.
#include <benchmark/benchmark.h>

#include <cstdint>
#include <string>

#include "i2a/agent/episode_runner.h"

namespace i2a::agent {
namespace {

// the seeds `i2a bench --seeds 2000-2049` runs, cycled through
constexpr uint64_t kFirstSeed = 2000;
constexpr uint64_t kSeeds = 50;

void AddStage(benchmark::State& state, const char* name, double total_ms) {
  state.counters[name] = benchmark::Counter(total_ms, benchmark::Counter::kAvgIterations);
}

void BM_VisualManipulationEpisode(benchmark::State& state) {
  EpisodeOptions options;
  options.task = "visual_manipulation";
  options.program_file = std::string(I2A_SOURCE_DIR) + "/tests/programs/t01_keywords.py";
  // the first episode of a process also generates the texture catalogue and loads MuJoCo
  RunEpisode(options);
  Timings sum;
  uint64_t i = 0, failures = 0;
  for (auto _ : state) {
    options.seed = kFirstSeed + i++ % kSeeds;
    EpisodeRecord r = RunEpisode(options);
    failures += !r.success;
    sum.world += r.timings.world;
    sum.render += r.timings.render;
    sum.perception += r.timings.perception;
    sum.interpreter += r.timings.interpreter;
  }
  if (failures > 0) state.SkipWithError("an episode failed its task");
  AddStage(state, "world_ms", sum.world);
  AddStage(state, "render_ms", sum.render);
  AddStage(state, "perception_ms", sum.perception);
  AddStage(state, "interpreter_ms", sum.interpreter);
}
BENCHMARK(BM_VisualManipulationEpisode)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace i2a::agent
