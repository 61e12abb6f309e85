#include "i2a/bench/bench_runner.h"

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "i2a/agent/spoken_instruction.h"
#include "i2a/bench/summary.h"
#include "i2a/bench/summary_report.h"
#include "i2a/core/error.h"

namespace i2a::bench {
namespace {

struct Job {
  std::string task, level;
  uint64_t seed;
};

uint64_t ParseUnsigned(const std::string& text, const std::string& what) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos ||
      text.size() > 19) {
    throw InputError(what + ": expected a non-negative integer, got '" + text + "'");
  }
  return std::stoull(text);
}

// reads DIR/results.jsonl; a torn last line (a run killed mid-write) is cut off so that the
// episode runs again, and said on stderr
std::vector<Json> LoadResults(const std::string& path) {
  std::vector<Json> records;
  std::ifstream in(path, std::ios::binary);
  if (!in) return records;
  std::stringstream buffer;
  buffer << in.rdbuf();
  std::string text = buffer.str();
  size_t complete = text.rfind('\n');
  complete = complete == std::string::npos ? 0 : complete + 1;
  if (complete < text.size()) {
    std::cerr << "note: " << path << " ends in an unfinished line (an interrupted run); it is "
              << "dropped and that episode runs again\n";
    in.close();
    std::filesystem::resize_file(path, complete);
  }
  std::istringstream lines(text.substr(0, complete));
  std::string line;
  for (int n = 1; std::getline(lines, line); ++n) {
    if (line.empty()) continue;
    records.push_back(ParseJson(line, path + " line " + std::to_string(n)));
  }
  return records;
}

std::vector<Job> PlanJobs(const BenchOptions& o, const std::set<std::string>& done, int* skipped) {
  std::vector<Job> jobs;
  size_t index = 0;
  for (const std::string& task : o.tasks) {
    for (const std::string& level : o.levels) {
      for (uint64_t seed : o.seeds) {
        if (static_cast<int>(index++ % o.shard_count) != o.shard_index) continue;
        Json key = {{"task", task},
                    {"level", level},
                    {"seed", seed},
                    {"modality", o.episode.modality},
                    {"planner", o.episode.planner}};
        if (done.count(agent::EpisodeRecord::Key(key))) {
          ++*skipped;
          continue;
        }
        jobs.push_back({task, level, seed});
      }
    }
  }
  return jobs;
}

// one episode; an episode that cannot run is still recorded, with the reason as its failure
Json RunOne(const BenchOptions& o, const Job& job) {
  agent::EpisodeOptions e = o.episode;
  e.task = job.task;
  e.level = job.level;
  e.seed = job.seed;
  if (!o.audio_dir.empty()) {
    e.audio_file = agent::RecordingPath(o.audio_dir, e.task, e.level, e.seed);
  }
  try {
    return agent::RunEpisode(e).ToJson();
  } catch (const std::exception& ex) {
    agent::EpisodeRecord r;
    r.task = e.task;
    r.level = e.level;
    r.seed = e.seed;
    r.modality = e.modality;
    r.planner = e.planner;
    r.failure =
        std::string(dynamic_cast<const InputError*>(&ex) ? "input: " : "internal: ") + ex.what();
    return r.ToJson();
  }
}

// One writer serves every worker (its cache file and its bound on requests in flight are
// shared). A remote writer keeps most episodes waiting for answers, so more episodes run than
// --jobs, each holding one of --jobs CPU slots except while it waits. Returns the thread count.
int ShareWriter(BenchOptions& o) {
  agent::EpisodeOptions& e = o.episode;
  if (!agent::IsWriter(e.planner) || !e.program_file.empty()) return o.jobs;
  llm::WriterOptions w = e.writer;
  w.name = e.planner;
  e.shared_writer = llm::MakeWriter(w);
  if (e.planner != "openai") return o.jobs;
  e.cpu_gate = std::make_shared<agent::CpuGate>(o.jobs);
  return o.jobs + e.writer.concurrency;
}

// one recogniser hears every recording (the offline one builds its grammar and dictionary once)
void ShareRecogniser(BenchOptions& o) {
  if (!o.audio_dir.empty()) {
    o.episode.shared_recogniser = agent::MakeEpisodeRecogniser(o.episode.asr);
  }
}

// every episode to run has its recording, so that none is recorded as failed for a file that
// is only missing (a rerun would skip it)
void CheckRecordings(const BenchOptions& o, const std::vector<Job>& jobs) {
  if (o.audio_dir.empty()) return;
  std::vector<std::string> missing;
  for (const Job& job : jobs) {
    std::string path = agent::RecordingPath(o.audio_dir, job.task, job.level, job.seed);
    if (!std::filesystem::is_regular_file(path)) missing.push_back(path);
  }
  if (missing.empty()) return;
  std::string list;
  for (size_t i = 0; i < missing.size() && i < 3; ++i) list += (i ? ", " : "") + missing[i];
  if (missing.size() > 3) list += ", ...";
  throw InputError("--audio-dir " + o.audio_dir + " has no recording for " +
                   std::to_string(missing.size()) + " of the " + std::to_string(jobs.size()) +
                   " episodes (each is DIR/TASK_LEVEL_SEED.wav): " + list);
}

}  // namespace

std::pair<int, int> ParseShard(const std::string& text) {
  size_t slash = text.find('/');
  if (slash == std::string::npos) {
    throw InputError("--shard: expected I/N such as 0/4, got '" + text + "'");
  }
  uint64_t i = ParseUnsigned(text.substr(0, slash), "--shard");
  uint64_t n = ParseUnsigned(text.substr(slash + 1), "--shard");
  if (n == 0 || i >= n || n > 100000) {
    throw InputError("--shard: expected 0 <= I < N, got '" + text + "'");
  }
  return {static_cast<int>(i), static_cast<int>(n)};
}

std::vector<uint64_t> ParseSeeds(const std::string& text) {
  std::vector<uint64_t> seeds;
  std::stringstream in(text);
  std::string item;
  while (std::getline(in, item, ',')) {
    size_t dash = item.find('-');
    if (dash == std::string::npos) {
      seeds.push_back(ParseUnsigned(item, "--seeds"));
      continue;
    }
    uint64_t a = ParseUnsigned(item.substr(0, dash), "--seeds");
    uint64_t b = ParseUnsigned(item.substr(dash + 1), "--seeds");
    if (b < a || b - a > 1000000) throw InputError("--seeds: bad range '" + item + "'");
    for (uint64_t s = a; s <= b; ++s) seeds.push_back(s);
  }
  if (seeds.empty()) throw InputError("--seeds: no seed in '" + text + "'");
  return seeds;
}

BenchReport RunBench(const BenchOptions& options) {
  BenchOptions o = options;
  // records of a program file say planner 'program'; the resume keys must too
  if (!o.episode.program_file.empty()) o.episode.planner = "program";
  if (o.jobs < 1 || o.jobs > 256) {
    throw InputError("--jobs must be from 1 to 256, got " + std::to_string(o.jobs));
  }
  for (const std::string& task : o.tasks) {
    agent::EpisodeOptions e = o.episode;
    e.task = task;
    for (const std::string& level : o.levels) {
      e.level = level;
      if (!o.audio_dir.empty()) e.audio_file = agent::RecordingPath(o.audio_dir, task, level, 0);
      agent::ValidateOptions(e);
    }
  }
  int threads = ShareWriter(o);
  ShareRecogniser(o);
  std::filesystem::create_directories(o.out);
  std::string results_path = o.out + "/results.jsonl";
  std::vector<Json> records = LoadResults(results_path);
  std::set<std::string> done;
  for (const Json& r : records) done.insert(agent::EpisodeRecord::Key(r));

  BenchReport report;
  std::vector<Job> jobs = PlanJobs(o, done, &report.skipped);
  CheckRecordings(o, jobs);
  FILE* out = std::fopen(results_path.c_str(), "ab");
  if (!out) throw Error("cannot open '" + results_path + "' for appending");
  std::mutex mu;
  std::atomic<size_t> next{0};
  auto worker = [&] {
    for (size_t i = next++; i < jobs.size(); i = next++) {
      Json record = RunOne(o, jobs[i]);
      std::string line = record.dump() + "\n";
      std::lock_guard<std::mutex> lock(mu);
      std::fwrite(line.data(), 1, line.size(), out);
      std::fflush(out);
      records.push_back(std::move(record));
      ++report.ran;
    }
  };
  std::vector<std::thread> workers;
  for (int j = 0; j < threads; ++j) workers.emplace_back(worker);
  for (std::thread& t : workers) t.join();
  std::fclose(out);

  report.summary = Summarize(records);
  std::ofstream summary(o.out + "/summary.json");
  summary << report.summary.dump(2) << "\n";
  if (!summary) throw Error("cannot write '" + o.out + "/summary.json'");
  std::ofstream markdown(o.out + "/summary.md");
  markdown << SummaryMarkdown(report.summary);
  if (!markdown) throw Error("cannot write '" + o.out + "/summary.md'");
  WritePng(o.out + "/summary.png", SummaryPlot(report.summary));
  return report;
}

}  // namespace i2a::bench
