#include "i2a/bench/workers.h"

#include <poll.h>
#include <sys/prctl.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstdio>
#include <cstring>
#include <deque>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <thread>
#include <vector>

#include "i2a/core/error.h"
#include "i2a/world/renderer.h"

namespace i2a::bench {
namespace {

// `threads` threads, each taking the next job from `next` (until it has none) and handing its
// result to `finished`; the two are called under locks of their own, one thread at a time
void RunThreads(int threads, const std::function<std::optional<size_t>()>& next,
                const std::function<std::string(size_t)>& run,
                const std::function<void(size_t, const std::string&)>& finished) {
  std::mutex next_mutex, finished_mutex;
  auto loop = [&] {
    while (true) {
      std::optional<size_t> index;
      {
        std::lock_guard lock(next_mutex);
        index = next();
      }
      if (!index) return;
      std::string result = run(*index);
      std::lock_guard lock(finished_mutex);
      finished(*index, result);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(loop);
  loop();
  for (std::thread& t : pool) t.join();
}

// all of `text` sent on socket `fd`; false when the other end is gone
bool SendAll(int fd, const std::string& text) {
  for (size_t sent = 0; sent < text.size();) {
    ssize_t n = ::send(fd, text.data() + sent, text.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    sent += static_cast<size_t>(n);
  }
  return true;
}

// Lines read from a socket. Receive() appends what has arrived; Next() gives each complete line.
class LineReader {
 public:
  explicit LineReader(int fd) : fd_(fd) {}

  // false at the end of the stream (or an error, which ends it too)
  bool Receive() {
    char chunk[1 << 16];
    while (true) {
      ssize_t n = ::recv(fd_, chunk, sizeof(chunk), 0);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) return false;
      buffer_.append(chunk, static_cast<size_t>(n));
      return true;
    }
  }

  std::optional<std::string> Next() {
    size_t end = buffer_.find('\n', start_);
    if (end == std::string::npos) {
      buffer_.erase(0, start_);
      start_ = 0;
      return std::nullopt;
    }
    std::string line = buffer_.substr(start_, end - start_);
    start_ = end + 1;
    return line;
  }

 private:
  int fd_;
  std::string buffer_;
  size_t start_ = 0;
};

// "INDEX\tRESULT" -> (INDEX, RESULT)
std::pair<size_t, std::string> SplitResult(const std::string& line) {
  size_t tab = line.find('\t');
  if (tab == std::string::npos || tab == 0) {
    throw Error("a bench worker sent a line without its job: '" + line.substr(0, 80) + "'");
  }
  return {std::stoull(line.substr(0, tab)), line.substr(tab + 1)};
}

// The worker process: job indices arrive one a line on `fd`; each result goes back as
// "INDEX\tRESULT". It ends when the bench closes its side (or is gone: it dies with the bench).
[[noreturn]] void WorkerMain(const WorkerPlan& plan, int worker, int fd) {
  try {
    prctl(PR_SET_PDEATHSIG, SIGKILL);
    plan.start(worker);
    LineReader jobs(fd);
    auto next = [&]() -> std::optional<size_t> {
      while (true) {
        if (std::optional<std::string> line = jobs.Next()) return std::stoull(*line);
        if (!jobs.Receive()) return std::nullopt;
      }
    };
    bool bench_gone = false;
    auto finished = [&](size_t index, const std::string& result) {
      bench_gone = bench_gone || !SendAll(fd, std::to_string(index) + "\t" + result + "\n");
    };
    RunThreads(plan.threads(worker), next, plan.run, finished);
    std::fflush(nullptr);
    _exit(bench_gone ? 1 : 0);
  } catch (const std::exception& e) {
    std::cerr << "error: bench worker " << worker << ": " << e.what() << "\n";
    _exit(1);
  } catch (...) {
    _exit(1);
  }
}

// jobs a worker holds per thread: the one it runs and the next
constexpr int kAhead = 2;

// how a child process ended, in words
std::string Describe(int status) {
  if (WIFSIGNALED(status)) {
    int signal = WTERMSIG(status);
    return "killed by signal " + std::to_string(signal) + " (" + strsignal(signal) + ")";
  }
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  return "ended";
}

// The bench's side: the worker processes, the jobs not handed out yet, the jobs each worker
// holds. Only this thread forks, so the children copy a process that no other thread changes.
class Pool {
 public:
  Pool(size_t jobs, const WorkerPlan& plan) : plan_(plan) {
    for (size_t i = 0; i < jobs; ++i) pending_.push_back(i);
  }

  void Run() {
    for (int w = 0; w < plan_.workers && !pending_.empty(); ++w) Start(w);
    while (!workers_.empty()) {
      for (auto& [fd, worker] : workers_) HandOut(worker);
      std::vector<pollfd> fds;
      for (auto& [fd, worker] : workers_) fds.push_back({fd, POLLIN, 0});
      if (::poll(fds.data(), fds.size(), -1) < 0) {
        if (errno == EINTR) continue;
        throw Error(std::string("bench: poll: ") + std::strerror(errno));
      }
      for (const pollfd& p : fds) {
        if (p.revents != 0) Read(workers_.at(p.fd));
      }
      std::erase_if(workers_, [](const auto& entry) { return entry.second.ended; });
      // a worker that died is replaced (after the erase: its socket's number may come again)
      for (int index : replace_) {
        if (!pending_.empty()) Start(index);
      }
      replace_.clear();
    }
  }

 private:
  struct Worker {
    int index;
    pid_t pid;
    int fd;
    int threads;
    LineReader reader;
    std::set<size_t> holding = {};
    bool closed = false;  // told that no job is left
    bool ended = false;
  };

  void Start(int index) {
    int sockets[2];
    if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, sockets) != 0) {
      throw Error(std::string("bench: cannot make a worker's socket: ") + std::strerror(errno));
    }
    std::fflush(nullptr);  // nothing buffered is written twice, by the bench and by the child
    pid_t pid = ::fork();
    if (pid < 0) {
      throw Error(std::string("bench: cannot start a worker process: ") + std::strerror(errno));
    }
    if (pid == 0) {
      ::close(sockets[0]);
      for (auto& [fd, worker] : workers_) ::close(fd);  // other workers' ends are theirs
      WorkerMain(plan_, index, sockets[1]);
    }
    ::close(sockets[1]);
    workers_.emplace(sockets[0],
                     Worker{index, pid, sockets[0], plan_.threads(index), LineReader(sockets[0])});
  }

  // jobs handed out until the worker holds two per thread, so that a thread that finishes one
  // finds the next waiting rather than idling until the bench is scheduled to hand it out (on a
  // busy machine that wait was a real part of an episode); when none is left, the worker is told
  // so and ends after the ones it holds
  void HandOut(Worker& w) {
    while (!w.closed && !pending_.empty() &&
           static_cast<int>(w.holding.size()) < kAhead * w.threads) {
      size_t job = pending_.front();
      if (!SendAll(w.fd, std::to_string(job) + "\n")) return;  // it died: Read() will see
      pending_.pop_front();
      w.holding.insert(job);
    }
    if (!w.closed && pending_.empty()) {
      ::shutdown(w.fd, SHUT_WR);
      w.closed = true;
    }
  }

  void Read(Worker& w) {
    bool open = w.reader.Receive();
    while (std::optional<std::string> line = w.reader.Next()) {
      auto [job, result] = SplitResult(*line);
      if (!w.holding.erase(job)) throw Error("a bench worker sent a job it was not given");
      plan_.done(job, result);
    }
    if (!open) Ended(w);
  }

  // the worker is gone: what it held is handed out again, and a new worker takes its place
  void Ended(Worker& w) {
    ::close(w.fd);
    int status = 0;
    ::waitpid(w.pid, &status, 0);
    w.ended = true;
    bool clean = WIFEXITED(status) && WEXITSTATUS(status) == 0 && w.holding.empty();
    if (clean) return;
    std::string how = Describe(status);
    if (w.holding.empty()) std::cerr << "note: a bench worker " << how << "; another starts\n";
    for (auto it = w.holding.rbegin(); it != w.holding.rend(); ++it) Retry(*it, how);
    replace_.push_back(w.index);
  }

  void Retry(size_t job, const std::string& how) {
    int tries = ++deaths_[job];
    std::string what = plan_.name(job);
    if (tries < kTries) {
      std::cerr << "note: a bench worker " << how << " while running " << what
                << "; it runs again\n";
      pending_.push_front(job);
      return;
    }
    std::string why = "its worker process " + how + ", " + std::to_string(tries) + " times";
    std::cerr << "note: " << what << " is recorded as failed: " << why << "\n";
    plan_.done(job, plan_.abandoned(job, why));
  }

  const WorkerPlan& plan_;
  std::deque<size_t> pending_;
  std::map<int, Worker> workers_;  // by the bench's end of its socket
  std::map<size_t, int> deaths_;   // how often a job's worker died running it
  std::vector<int> replace_;       // workers that died in this turn
};

}  // namespace

bool WorkersAreProcesses() { return !world::ProcessHasDrawn(); }

void RunInWorkers(size_t jobs, const WorkerPlan& plan) {
  if (jobs == 0) return;
  if (WorkersAreProcesses()) {
    Pool(jobs, plan).Run();
    return;
  }
  plan.start(0);
  size_t next = 0;
  RunThreads(
      plan.threads(0),
      [&]() -> std::optional<size_t> {
        if (next == jobs) return std::nullopt;
        return next++;
      },
      plan.run, plan.done);
}

}  // namespace i2a::bench
