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
  std::string tasks = "six", levels = "L1", seeds, shard = "0/1";
  int episodes = 0;
};

void RunBenchCommand(Options& o) {
  bench::BenchOptions& b = o.bench;
  b.tasks = tasks::ParseTaskList(o.tasks);
  b.levels = ParseLevelList(o.levels);
  b.seeds = SeedList(o.seeds, o.episodes);
  std::tie(b.shard_index, b.shard_count) = bench::ParseShard(o.shard);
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
  std::printf("average %.1f%%; wrote %s/summary.json\n", s["average"].get<double>(),
              b.out.c_str());
}

}  // namespace

Run AddBenchCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("bench", "run many episodes and summarise them");
  cmd->add_option("--tasks", o->tasks, "comma-separated task names, 'six' or 'all'")
      ->capture_default_str();
  cmd->add_option("--levels", o->levels, "comma-separated levels, e.g. L1,L2,L3")
      ->capture_default_str();
  auto* episodes = cmd->add_option("--episodes", o->episodes, "seeds 0..N-1 per task and level");
  cmd->add_option("--seeds", o->seeds, "explicit seeds, e.g. 0,4,10-19")->excludes(episodes);
  cmd->add_option("--jobs", o->bench.jobs, "parallel workers")->capture_default_str();
  cmd->add_option("--shard", o->shard, "run shard I of N, e.g. 0/4")->capture_default_str();
  cmd->add_option("--out", o->bench.out, "output folder")->required();
  AddEpisodeOptions(cmd, o->bench.episode);
  cmd->callback([cmd, episodes] {
    if (episodes->count() == 0 && cmd->get_option("--seeds")->count() == 0) {
      throw CLI::RequiredError("--episodes or --seeds");
    }
  });
  return [o] { RunBenchCommand(*o); };
}

}  // namespace i2a::apps
