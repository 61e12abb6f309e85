// A bench against a remote program writer that takes its time: a chat-completions server (in
// this process, 127.0.0.1) answers each request after a fixed delay, and the bench runs with
// --jobs 2 and a growing --llm-concurrency. Without concurrent requests the wall time is about
// episodes x delay / jobs; with them it falls towards episodes x delay / concurrency.
//
//   build/i2a_benchmarks --benchmark_filter=BenchAgainstSlowWriter
#include <benchmark/benchmark.h>

#include <filesystem>

#include "i2a/bench/bench_runner.h"
#include "i2a/llm/fake_chat_server.h"

namespace i2a::bench {
namespace {

constexpr double kDelaySeconds = 0.5;
constexpr int kEpisodes = 16;

const char* const kProgram = R"(```python
def main() -> dict:
    image = GetObsImage(obs)
    objs, masks = ImageCrop(image, SAM(image))
    base = CLIPRetrieval(objs, templates['base_obj'])
    dragged = CLIPRetrieval(objs, templates['dragged_obj'], pre_obj1=base)
    return RobotExecution(PickPlace(Pixel2Loc(dragged, masks), Pixel2Loc(base, masks), BOUNDS))
```)";

void BenchAgainstSlowWriter(benchmark::State& state) {
  llm::FakeChatServer server;
  server.SetHandler([](const llm::ReceivedRequest&, int) {
    return llm::ScriptedReply{.body = llm::ChatReply(kProgram), .delay_seconds = kDelaySeconds};
  });
  std::string out = std::filesystem::temp_directory_path() / "i2a_slow_writer_bench";
  BenchOptions o{.tasks = {"visual_manipulation"}, .levels = {"L1"}, .jobs = 2, .out = out};
  for (int s = 0; s < kEpisodes; ++s) o.seeds.push_back(s);
  o.episode.planner = "openai";
  o.episode.writer.url = server.url();
  o.episode.writer.model = "slow";
  o.episode.writer.concurrency = static_cast<int>(state.range(0));
  int succeeded = 0;
  for (auto _ : state) {
    std::filesystem::remove_all(out);
    BenchReport report = RunBench(o);
    succeeded = static_cast<int>(report.summary["by_level"]["L1"].get<double>() * kEpisodes / 100);
  }
  state.counters["episodes"] = kEpisodes;
  state.counters["succeeded"] = succeeded;
  state.counters["max_in_flight"] = server.max_in_flight();
  std::filesystem::remove_all(out);
}
BENCHMARK(BenchAgainstSlowWriter)
    ->Arg(1)
    ->Arg(2)
    ->Arg(4)
    ->Arg(8)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace
}  // namespace i2a::bench
