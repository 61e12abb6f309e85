// Many episodes: the (task, level, seed) grid run by --jobs worker processes that draw at the
// same time (bench/workers.h), each record appended to DIR/results.jsonl by this process and
// flushed the moment it arrives, so a killed run (or worker) loses nothing and a rerun with the
// same DIR skips what is already there. DIR/config.json keeps the options the
// folder was made with (bench/run_config.h): a rerun with other options is refused before any
// episode runs. Then DIR/summary.json, summary.md and summary.png (bench/summary_report.h).
//
//   bench::BenchOptions b{.tasks = {"rotate"}, .levels = {"L1"}, .seeds = {0, 1, 2}, .jobs = 2,
//                         .out = "out/bench", .episode = episode_options};
//   bench::BenchReport report = bench::RunBench(b);
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "i2a/agent/episode_runner.h"
#include "i2a/bench/progress.h"
#include "i2a/core/json.h"

namespace i2a::bench {

struct BenchOptions {
  std::vector<std::string> tasks = {};
  std::vector<std::string> levels = {};
  // the tasks were named one by one, so every (task, level) pair must exist; false for the
  // keyword lists ("six", "all"), which run the pairs that exist and skip the others
  bool tasks_named = true;
  std::vector<uint64_t> seeds = {};
  int jobs = 1;                          // worker processes (bench/workers.h)
  int shard_index = 0, shard_count = 1;  // run every shard_count-th episode, from shard_index
  std::string out = {};
  agent::EpisodeOptions episode = {};  // task, level and seed are filled per episode
  // called once before the first episode and after each, one call at a time, in this process
  std::function<void(const ProgressCounts&)> on_progress = {};
  // spoken instructions: each episode's recording is AUDIO_DIR/TASK_LEVEL_SEED.wav
  // (agent::RecordingPath); empty for written ones
  std::string audio_dir = {};
  // makes the observer of each episode (its trace, which writes itself when the episode ends),
  // in the worker that runs it; null for none. Trace pages kept under traces/ (bench::TracePage)
  // are linked from summary.md.
  std::function<std::shared_ptr<agent::EpisodeObserver>(const agent::EpisodeOptions&)>
      observer_for = {};
};

struct BenchReport {
  int ran = 0, skipped = 0;
  Json summary;
};

// "I/N" -> (I, N) with 0 <= I < N
std::pair<int, int> ParseShard(const std::string& text);
// "0,1,5-9" -> {0, 1, 5, 6, 7, 8, 9}; a seed given twice counts once
std::vector<uint64_t> ParseSeeds(const std::string& text);

BenchReport RunBench(const BenchOptions& options);

}  // namespace i2a::bench
