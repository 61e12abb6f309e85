// The bench's workers: jobs 0 .. N-1 run in worker processes, each forked from the bench
// before any GL context exists so that it makes its own and draws at the same time as the
// others. The parent hands each worker job indices over a socket and gets each result back as
// one line, which it passes on, one at a time, to `done` (the one writer of results.jsonl). A
// worker that dies loses nothing: what it was running is handed out again (said on stderr), a
// new worker takes its place, and a job whose workers died kTries times gets `abandoned`'s
// result instead. When the process has drawn already (its GL context would be copied into the
// workers, where it cannot be used), the workers are threads of this process instead.
//
//   bench::WorkerPlan plan{.workers = 2, .threads = [](int) { return 1; },
//                          .run = [&](size_t i) { return RunOne(jobs[i]); }, ...};
//   bench::RunInWorkers(jobs.size(), plan);
#pragma once

#include <cstddef>
#include <functional>
#include <string>

namespace i2a::bench {

// how many times a job is started before its workers' deaths count as its result
constexpr int kTries = 3;

struct WorkerPlan {
  int workers = 1;  // processes (or, in one process, the worker whose threads run every job)
  // jobs a worker runs at once, each on a thread of its own; `worker` is 0 .. workers-1
  std::function<int(int worker)> threads;
  // in a new worker, before its first job (it makes what the worker's threads share)
  std::function<void(int worker)> start;
  // job `index`, run in a worker: its result, one line without its newline
  std::function<std::string(size_t index)> run;
  // what job `index` is, for the note on stderr when its worker dies
  std::function<std::string(size_t index)> name;
  // the result of a job whose workers died kTries times while running it (`why` says how)
  std::function<std::string(size_t index, const std::string& why)> abandoned;
  // in the bench's own thread, each result as it arrives, one call at a time
  std::function<void(size_t index, const std::string& result)> done;
};

// runs every job once (in processes when this process has not drawn yet); returns when every
// result was passed to `done`. Throws Error when a worker cannot be started.
void RunInWorkers(size_t jobs, const WorkerPlan& plan);

// true when RunInWorkers would run its workers as processes
bool WorkersAreProcesses();

}  // namespace i2a::bench
