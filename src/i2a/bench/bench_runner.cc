#include "i2a/bench/bench_runner.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>

#include "i2a/agent/spoken_instruction.h"
#include "i2a/bench/results_file.h"
#include "i2a/bench/run_config.h"
#include "i2a/bench/summary.h"
#include "i2a/bench/summary_report.h"
#include "i2a/bench/workers.h"
#include "i2a/core/error.h"
#include "i2a/tasks/task.h"

namespace i2a::bench {
namespace {

struct Job {
  std::string task, level;
  uint64_t seed;
};

std::string EpisodeName(const Job& job) {
  return job.task + " " + job.level + " seed " + std::to_string(job.seed);
}

uint64_t ParseUnsigned(const std::string& text, const std::string& what) {
  if (text.empty() || text.find_first_not_of("0123456789") != std::string::npos ||
      text.size() > 19) {
    throw InputError(what + ": expected a non-negative integer, got '" + text + "'");
  }
  return std::stoull(text);
}

// the folder's results were made with the options of this run, or there are none yet
void CheckSameConfig(const std::string& dir, const std::vector<Json>& records, const Json& config) {
  if (auto d = FindConfigDifference(StoredConfig(dir, records), config)) {
    throw InputError("'" + dir + "' holds results of a run with other options (" +
                     d->Describe("its config.json", "this run") +
                     "); rerun with the same options or give another --out");
  }
}

// the records already in the folder, made with this run's configuration; a torn last line (a
// run killed mid-write) is cut off so that its episode runs again, and said on stderr
std::vector<Json> OpenFolder(const std::string& dir, const Json& config) {
  MakeResultsFolder(dir);
  std::string path = ResultsPath(dir);
  ResultsFile file = ReadResults(path);
  CheckSameConfig(dir, file.records, config);
  if (file.torn) {
    std::cerr << "note: " << path << " ends in an unfinished line (an interrupted run); it is "
              << "dropped and that episode runs again\n";
    std::filesystem::resize_file(path, file.complete_bytes);
  }
  return std::move(file.records);
}

// what can be checked before the folder is touched: --jobs, the grid, the episode options
void ValidateRun(const BenchOptions& o) {
  if (o.jobs < 1 || o.jobs > 256) {
    throw InputError("--jobs must be from 1 to 256, got " + std::to_string(o.jobs));
  }
  if (o.tasks.empty() || o.levels.empty() || o.seeds.empty()) {
    throw InputError("the grid is empty: give tasks, levels and --episodes N (N >= 1) or --seeds");
  }
  if (std::string note = tasks::CheckGridPairs(o.tasks, o.levels, o.tasks_named); !note.empty()) {
    std::cerr << note << "\n";
  }
  for (const std::string& task : o.tasks) {
    agent::EpisodeOptions e = o.episode;
    e.task = task;
    for (const std::string& level : o.levels) {
      if (!tasks::DefinesPair(task, level)) continue;
      e.level = level;
      if (!o.audio_dir.empty()) e.audio_file = agent::RecordingPath(o.audio_dir, task, level, 0);
      agent::ValidateOptions(e);
    }
  }
}

// the shard's episodes of the grid not yet done; an episode the grid names twice (a seed
// listed twice) is planned once
std::vector<Job> PlanJobs(const BenchOptions& o, const std::set<std::string>& done, int* skipped) {
  std::vector<Job> jobs;
  std::set<std::string> planned;
  size_t index = 0;
  for (const std::string& task : o.tasks) {
    for (const std::string& level : o.levels) {
      if (!tasks::DefinesPair(task, level)) continue;
      for (uint64_t seed : o.seeds) {
        Json key = {{"task", task},
                    {"level", level},
                    {"seed", seed},
                    {"modality", o.episode.modality},
                    {"planner", o.episode.planner}};
        std::string k = agent::EpisodeRecord::Key(key);
        if (!planned.insert(k).second) continue;
        if (static_cast<int>(index++ % o.shard_count) != o.shard_index) continue;
        if (done.count(k)) {
          ++*skipped;
          continue;
        }
        jobs.push_back({task, level, seed});
      }
    }
  }
  return jobs;
}

agent::EpisodeOptions EpisodeOf(const BenchOptions& o, const Job& job) {
  agent::EpisodeOptions e = o.episode;
  e.task = job.task;
  e.level = job.level;
  e.seed = job.seed;
  if (!o.audio_dir.empty()) {
    e.audio_file = agent::RecordingPath(o.audio_dir, e.task, e.level, e.seed);
  }
  return e;
}

// the record of an episode that did not run to its end, `failure` saying why
Json FailedRecord(const agent::EpisodeOptions& e, const std::string& failure) {
  agent::EpisodeRecord r;
  r.task = e.task;
  r.level = e.level;
  r.seed = e.seed;
  r.modality = e.modality;
  r.planner = e.planner;
  r.failure = failure;
  return r.ToJson();
}

// one episode; an episode that cannot run is still recorded, with the reason as its failure
Json RunOne(const BenchOptions& o, const Job& job) {
  agent::EpisodeOptions e = EpisodeOf(o, job);
  try {
    if (o.observer_for) e.observer = o.observer_for(e);
    return agent::RunEpisode(e).ToJson();
  } catch (const std::exception& ex) {
    return FailedRecord(
        e,
        std::string(dynamic_cast<const InputError*>(&ex) ? "input: " : "internal: ") + ex.what());
  }
}

// How the episodes share the CPU and the program writer. One writer serves every episode of a
// worker (its cache file and its bound on requests in flight). A remote writer keeps most
// episodes waiting for answers, so a worker runs more episodes than its CPU slots, each holding
// a slot except while it waits: worker w gets its share of --llm-concurrency as extra threads
// and as its writer's bound. Worker processes have one CPU slot each; a bench of threads in
// this process has one worker with --jobs slots.
class Sharing {
 public:
  explicit Sharing(const BenchOptions& o)
      : workers_(WorkersAreProcesses() ? o.jobs : 1),
        cpu_(WorkersAreProcesses() ? 1 : o.jobs),
        writes_(agent::IsWriter(o.episode.planner) && o.episode.program_file.empty()),
        remote_(writes_ && o.episode.planner == "openai"),
        concurrency_(o.episode.writer.concurrency) {}

  int workers() const { return workers_; }

  int Threads(int worker) const { return cpu_ + (remote_ ? ConcurrencyOf(worker) : 0); }

  // the writer every worker starts from, made here so that a bad option (a cache file that
  // cannot be opened, say) is refused before any worker starts, and the workers share its memory
  void Prepare(agent::EpisodeOptions& e) const {
    if (writes_) e.shared_writer = MakeWriter(e, concurrency_);
  }

  // in worker `worker`: its own bound on requests in flight and its CPU gate
  void Start(int worker, agent::EpisodeOptions& e) const {
    if (!remote_) return;
    if (workers_ > 1) e.shared_writer = MakeWriter(e, ConcurrencyOf(worker));
    e.cpu_gate = std::make_shared<agent::CpuGate>(cpu_);
  }

 private:
  static std::shared_ptr<llm::ProgramWriter> MakeWriter(const agent::EpisodeOptions& e,
                                                        int concurrency) {
    llm::WriterOptions w = e.writer;
    w.name = e.planner;
    w.concurrency = concurrency;
    return llm::MakeWriter(w);
  }

  // worker w's share of the requests in flight (at least one)
  int ConcurrencyOf(int worker) const {
    return std::max(1, concurrency_ / workers_ + (worker < concurrency_ % workers_));
  }

  int workers_, cpu_;
  bool writes_, remote_;
  int concurrency_;
};

// one recogniser hears every recording (the offline one builds its grammar and dictionary once)
void ShareRecogniser(BenchOptions& o) {
  if (!o.audio_dir.empty()) {
    o.episode.shared_recogniser = agent::MakeEpisodeRecogniser(o.episode.asr);
  }
}

// a spoken run differs from a typed one by its recordings and by how they are heard; a typed
// run says it has no recordings, so that the two never share a folder
void AddSpeechConfig(const BenchOptions& o, Json& config) {
  config["audio-dir"] = o.audio_dir;
  if (o.audio_dir.empty()) return;
  config["asr"] = o.episode.asr.name;
  config["asr-dictation"] = o.episode.asr.dictation;
  if (o.episode.asr.name == "openai") config["asr-model"] = o.episode.asr.model;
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
  ValidateRun(o);
  Json config = RunConfig(o.episode);
  AddSpeechConfig(o, config);
  std::vector<Json> records = OpenFolder(o.out, config);
  std::string results_path = ResultsPath(o.out);
  ShareRecogniser(o);
  std::unique_ptr<FILE, int (*)(FILE*)> out(std::fopen(results_path.c_str(), "ab"), std::fclose);
  if (!out) throw InputError("cannot write '" + results_path + "'");
  WriteConfig(o.out, config);
  std::set<std::string> done;
  for (const Json& r : records) done.insert(agent::EpisodeRecord::Key(r));

  BenchReport report;
  std::vector<Job> jobs = PlanJobs(o, done, &report.skipped);
  CheckRecordings(o, jobs);
  // the writer is made before the first progress line, so a refused option is the only output
  Sharing sharing(o);
  sharing.Prepare(o.episode);
  ProgressCounts progress{.total = static_cast<int>(jobs.size())};
  if (o.on_progress) o.on_progress(progress);
  WorkerPlan plan{
      .workers = sharing.workers(),
      .threads = [&](int worker) { return sharing.Threads(worker); },
      .start = [&](int worker) { sharing.Start(worker, o.episode); },
      .run = [&](size_t i) { return RunOne(o, jobs[i]).dump(); },
      .name = [&](size_t i) { return EpisodeName(jobs[i]); },
      .abandoned =
          [&](size_t i, const std::string& why) {
            return FailedRecord(EpisodeOf(o, jobs[i]), "internal: " + why).dump();
          },
      .done =
          [&](size_t i, const std::string& line) {
            Json record = ParseJson(line, "the record of " + EpisodeName(jobs[i]));
            std::string text = line + "\n";
            std::fwrite(text.data(), 1, text.size(), out.get());
            std::fflush(out.get());
            ++progress.done;
            progress.succeeded += record.at("success").get<bool>();
            if (o.on_progress) o.on_progress(progress);
            records.push_back(std::move(record));
            ++report.ran;
          },
  };
  RunInWorkers(jobs.size(), plan);
  out.reset();

  report.summary = Summarize(records);
  WriteSummaries(o.out, report.summary, FindTraces(o.out, records));
  return report;
}

}  // namespace i2a::bench
