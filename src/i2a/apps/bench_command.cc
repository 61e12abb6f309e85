// `i2a bench`: many episodes in parallel, resumable, with a summary and a progress line; or, with
// --merge, the folders of a sharded run combined into one.
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include "i2a/apps/commands.h"
#include "i2a/apps/episode_options.h"
#include "i2a/apps/output_file.h"
#include "i2a/bench/bench_runner.h"
#include "i2a/bench/merge.h"
#include "i2a/bench/summary_report.h"
#include "i2a/core/error.h"
#include "i2a/tasks/task.h"
#include "i2a/trace/recorder.h"

namespace i2a::apps {
namespace {

struct Options {
  bench::BenchOptions bench;
  GridOptions grid;
  std::string shard = "0/1";
  std::vector<std::string> merge;
  bool trace_failures = false;
  std::string trace;
};

// --trace-failures: OUT/traces/NAME/ for each failed episode; --trace DIR: DIR/NAME/ for each
void AddTraces(Options& o) {
  if (!o.trace.empty()) MakeFolder(o.trace);
  if (!o.trace_failures && o.trace.empty()) return;
  std::string out = o.bench.out, all = o.trace;
  bool failures = o.trace_failures;
  o.bench.observer_for = [out, all, failures](const agent::EpisodeOptions& e) {
    std::string page = bench::TracePage(e.task, e.level, e.seed, e.modality);
    std::string folder = std::filesystem::path(page).parent_path().filename();
    std::vector<trace::Destination> to;
    if (failures) to.push_back({out + "/traces/" + folder, trace::Keep::kFailures});
    if (!all.empty()) to.push_back({all + "/" + folder, trace::Keep::kAlways});
    return std::make_shared<trace::Recorder>(std::move(to));
  };
}

// the rates by task and level, and the average
void PrintSummary(const Json& s, const std::string& out) {
  if (s["episodes"].get<int>() == 0) {
    std::printf("no episodes; wrote %s/summary.json\n", out.c_str());
    return;
  }
  for (const auto& [task, levels] : s["by_task"].items()) {
    std::printf("%-28s", task.c_str());
    for (const auto& [level, v] : levels.items()) {
      std::printf("  %s %5.1f%% (n=%d)", level.c_str(), v["success_rate"].get<double>(),
                  v["n"].get<int>());
    }
    std::printf("\n");
  }
  std::printf("average %.1f%%; wrote %s/summary.json\n", s["average"].get<double>(), out.c_str());
}

void RunGrid(Options& o) {
  bench::BenchOptions& b = o.bench;
  b.tasks = o.grid.TaskList();
  b.levels = o.grid.LevelList();
  b.tasks_named = o.grid.TasksNamed();
  b.seeds = o.grid.SeedList();
  std::tie(b.shard_index, b.shard_count) = bench::ParseShard(o.shard);
  ReadWriterEnvironment(b.episode.writer);
  ReadSpeechEnvironment(b.episode);
  bench::ProgressMeter meter(std::cerr, isatty(STDERR_FILENO) ? bench::ProgressStyle::kTerminal
                                                              : bench::ProgressStyle::kLines);
  b.on_progress = [&meter](const bench::ProgressCounts& counts) { meter.Update(counts); };
  AddTraces(o);
  bench::BenchReport report = bench::RunBench(b);
  meter.Finish();
  std::printf("ran %d episodes, skipped %d already in %s/results.jsonl\n", report.ran,
              report.skipped, b.out.c_str());
  PrintSummary(report.summary, b.out);
}

// a merge takes folders and --out only: an option of a run would be silently ignored
void RefuseRunOptions(const CLI::App& cmd) {
  for (const CLI::Option* option : cmd.get_options()) {
    std::string name = option->get_name();
    if (option->count() > 0 && name != "--merge" && name != "--out") {
      throw InputError("--merge excludes " + name + ": a merge takes only the folders and --out");
    }
  }
}

void RunMerge(const CLI::App& cmd, const Options& o) {
  RefuseRunOptions(cmd);
  bench::MergeReport m = bench::MergeShards(o.merge, o.bench.out);
  std::printf(
      "merged %d episodes from %d folders (%d found twice, kept once) into %s/results.jsonl\n",
      m.episodes, m.folders, m.duplicates, o.bench.out.c_str());
  PrintSummary(m.summary, o.bench.out);
}

}  // namespace

Run AddBenchCommand(CLI::App& app) {
  auto o = std::make_shared<Options>();
  CLI::App* cmd = app.add_subcommand("bench", "run many episodes and summarise them");
  CLI::Option* merge = cmd->add_option(
      "--merge", o->merge,
      "combine these folders of a sharded run (each with results.jsonl) into --out");
  AddGridOptions(cmd, o->grid, merge);
  cmd->add_option("--jobs", o->bench.jobs, "parallel workers")->capture_default_str();
  cmd->add_option("--shard", o->shard, "run shard I of N, e.g. 0/4")->capture_default_str();
  cmd->add_option("--out", o->bench.out, "output folder")->required();
  AddEpisodeOptions(cmd, o->bench.episode);
  cmd->add_flag("--trace-failures", o->trace_failures,
                "keep a trace page of each failed episode in OUT/traces/TASK_LEVEL_SEED_MODALITY/, "
                "linked from summary.md");
  cmd->add_option("--trace", o->trace,
                  "keep a trace page of every episode in DIR/TASK_LEVEL_SEED_MODALITY/");
  cmd->add_option("--audio-dir", o->bench.audio_dir,
                  "spoken instructions: DIR/TASK_LEVEL_SEED.wav for each episode");
  return [o, cmd] {
    if (!o->merge.empty()) {
      RunMerge(*cmd, *o);
      return;
    }
    if (!o->bench.audio_dir.empty()) UseSpokenModality(*cmd, o->bench.episode);
    RunGrid(*o);
  };
}

}  // namespace i2a::apps
