// `i2a bench`: many episodes in parallel, resumable, with a summary.
#include <cstdio>
#include <sstream>

#include "i2a/apps/commands.h"
#include "i2a/apps/episode_options.h"
#include "i2a/bench/bench_runner.h"
#include "i2a/tasks/task.h"

namespace i2a::apps {
namespace {

struct Options {
  bench::BenchOptions bench;
  GridOptions grid;
  std::string shard = "0/1";
};

void RunBenchCommand(Options& o) {
  bench::BenchOptions& b = o.bench;
  b.tasks = o.grid.TaskList();
  b.levels = o.grid.LevelList();
  b.seeds = o.grid.SeedList();
  std::tie(b.shard_index, b.shard_count) = bench::ParseShard(o.shard);
  ReadWriterEnvironment(b.episode.writer);
  ReadSpeechEnvironment(b.episode);
  bench::BenchReport report = bench::RunBench(b);
  std::printf("ran %d episodes, skipped %d already in %s/results.jsonl\n", report.ran,
              report.skipped, b.out.c_str());
  const Json& s = report.summary;
  for (const auto& [task, levels] : s["by_task"].items()) {
    std::printf("%-28s", task.c_str());
    for (const auto& [level, v] : levels.items()) {
      std::printf("  %s %5.1f%% (n=%d)", level.c_str(), v["success_rate"].get<double>(),
                  v["n"].get<int>());
    }
    std::printf("\n");
  }
  std::printf("average %.1f%%; wrote %s/summary.json\n", s["average"].get<double>(), b.out.c_str());
}

}  // namespace

Run AddBenchCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("bench", "run many episodes and summarise them");
  AddGridOptions(cmd, o->grid);
  cmd->add_option("--jobs", o->bench.jobs, "parallel workers")->capture_default_str();
  cmd->add_option("--shard", o->shard, "run shard I of N, e.g. 0/4")->capture_default_str();
  cmd->add_option("--out", o->bench.out, "output folder")->required();
  AddEpisodeOptions(cmd, o->bench.episode);
  cmd->add_option("--audio-dir", o->bench.audio_dir,
                  "spoken instructions: DIR/TASK_LEVEL_SEED.wav for each episode");
  return [o, cmd] {
    if (!o->bench.audio_dir.empty()) UseSpokenModality(*cmd, o->bench.episode);
    RunBenchCommand(*o);
  };
}

}  // namespace i2a::apps
