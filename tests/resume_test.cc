// Kill and resume: `i2a bench` killed with SIGKILL twice while it runs, and resumed each time
// with the same command, ends with every episode exactly once and the summary an uninterrupted
// run gives. And a worker process of a bench killed while it runs: the bench runs its episode
// again, says so, and ends as an uninterrupted run.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "i2a/core/json.h"

extern char** environ;

namespace {

constexpr int kEpisodes = 48;  // six tasks, L1, seeds 0-7

std::string Slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> BenchArgs(const std::string& out, int jobs) {
  return {I2A_BINARY, "bench",     "--tasks", "six",    "--levels",           "L1",    "--episodes",
          "8",        "--planner", "oracle",  "--jobs", std::to_string(jobs), "--out", out};
}

// the processes whose parent is `parent`
std::vector<pid_t> Children(pid_t parent) {
  std::vector<pid_t> children;
  for (const auto& entry : std::filesystem::directory_iterator("/proc")) {
    std::string name = entry.path().filename();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::string stat = Slurp(entry.path() / "stat");
    // pid (comm) state ppid ...: the command's name may hold spaces, so read after its ')'
    size_t close = stat.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(stat.substr(close + 1));
    std::string state;
    pid_t ppid = 0;
    rest >> state >> ppid;
    if (ppid == parent) children.push_back(std::stoi(name));
  }
  return children;
}

// `args` started as a child process, its stdout and stderr going to files beside `out`
class Bench {
 public:
  explicit Bench(const std::string& out, int run, int jobs = 1)
      : err_(out + ".err" + std::to_string(run)) {
    std::vector<std::string> args = BenchArgs(out, jobs);
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    posix_spawn_file_actions_t files;
    posix_spawn_file_actions_init(&files);
    posix_spawn_file_actions_addopen(&files, 1, (out + ".out").c_str(),
                                     O_WRONLY | O_CREAT | O_TRUNC, 0644);
    posix_spawn_file_actions_addopen(&files, 2, err_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    EXPECT_EQ(posix_spawn(&pid_, argv[0], &files, nullptr, argv.data(), environ), 0);
    posix_spawn_file_actions_destroy(&files);
  }

  // waits for the child; true when it ended by itself with status 0
  bool Succeeded() {
    int status = 0;
    waitpid(pid_, &status, 0);
    return WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }

  // SIGKILL once `path` holds at least `lines` complete lines; true when the child was still
  // running then (it was killed in the middle of the run)
  bool KillAfter(const std::string& path, int lines) {
    while (true) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) return false;  // it ended first
      if (CompleteLines(path) >= lines) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    kill(pid_, SIGKILL);
    int status = 0;
    waitpid(pid_, &status, 0);
    return WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL;
  }

  // SIGKILL to one of the bench's worker processes once `path` holds at least `lines` complete
  // lines; true when the bench was still running then
  bool KillAWorkerAfter(const std::string& path, int lines) {
    while (true) {
      int status = 0;
      if (waitpid(pid_, &status, WNOHANG) == pid_) return false;  // it ended first
      if (CompleteLines(path) >= lines) {
        std::vector<pid_t> workers = Children(pid_);
        if (!workers.empty()) return kill(workers.front(), SIGKILL) == 0;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
  }

  std::string err() const { return Slurp(err_); }

  static int CompleteLines(const std::string& path) {
    std::string text = Slurp(path);
    return static_cast<int>(std::count(text.begin(), text.end(), '\n'));
  }

 private:
  std::string err_;
  pid_t pid_ = -1;
};

// the records by episode, without timings; a repeated episode fails the test
std::map<std::string, std::string> Records(const std::string& dir) {
  std::map<std::string, std::string> out;
  std::ifstream in(dir + "/results.jsonl");
  for (std::string line; std::getline(in, line);) {
    i2a::Json r = i2a::ParseJson(line, dir);
    r.erase("timings_ms");
    for (i2a::Json& t : r["tries"]) t.erase("ms");
    std::string key =
        r["task"].get<std::string>() + "|" + r["level"].get<std::string>() + "|" + r["seed"].dump();
    EXPECT_TRUE(out.emplace(key, r.dump()).second) << "twice: " << key;
  }
  return out;
}

i2a::Json RatesAndCounts(const std::string& dir) {
  i2a::Json s = i2a::ParseJson(Slurp(dir + "/summary.json"), dir + "/summary.json");
  s.erase("timings_ms");
  return s;
}

TEST(Resume, ABenchKilledTwiceEndsAsAnUninterruptedRun) {
  std::string root = testing::TempDir() + "/resume_test";
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root);
  std::string dir = root + "/killed", results = dir + "/results.jsonl";

  ASSERT_TRUE(Bench(dir, 1).KillAfter(results, 5)) << "the bench ended before it was killed";
  int after_first = Bench::CompleteLines(results);
  EXPECT_LT(after_first, kEpisodes);
  ASSERT_TRUE(Bench(dir, 2).KillAfter(results, after_first + 15))
      << "the resumed bench ended before it was killed";
  int after_second = Bench::CompleteLines(results);
  EXPECT_LT(after_second, kEpisodes);
  // a kill in the middle of a write leaves half a line: the resume drops it and says so
  std::string last = Slurp(results).substr(0, Slurp(results).find('\n'));
  std::ofstream(results, std::ios::app) << last.substr(0, last.size() / 2);

  Bench resumed(dir, 3);
  ASSERT_TRUE(resumed.Succeeded()) << resumed.err();
  EXPECT_NE(resumed.err().find("ends in an unfinished line"), std::string::npos) << resumed.err();
  EXPECT_NE(Slurp(dir + ".out")
                .find("ran " + std::to_string(kEpisodes - after_second) + " episodes, skipped " +
                      std::to_string(after_second)),
            std::string::npos)
      << Slurp(dir + ".out");

  std::string whole = root + "/whole";
  ASSERT_TRUE(Bench(whole, 1).Succeeded());
  EXPECT_EQ(Bench::CompleteLines(results), kEpisodes);
  EXPECT_EQ(Records(dir).size(), static_cast<size_t>(kEpisodes));
  EXPECT_EQ(Records(dir), Records(whole));
  EXPECT_EQ(RatesAndCounts(dir), RatesAndCounts(whole));
}

TEST(Resume, AKilledWorkersEpisodeRunsAgainAndTheBenchGoesOn) {
  std::string root = testing::TempDir() + "/resume_worker_test";
  std::filesystem::remove_all(root);
  std::filesystem::create_directories(root);
  std::string dir = root + "/worker_killed", results = dir + "/results.jsonl";

  Bench bench(dir, 1, /*jobs=*/2);
  ASSERT_TRUE(bench.KillAWorkerAfter(results, 10)) << "the bench ended before a worker was killed";
  ASSERT_TRUE(bench.Succeeded()) << bench.err();
  // (its episode "runs again", unless it was killed in the microseconds between two)
  EXPECT_NE(bench.err().find("a bench worker killed by signal 9"), std::string::npos)
      << bench.err();
  EXPECT_NE(Slurp(dir + ".out").find("ran " + std::to_string(kEpisodes) + " episodes, skipped 0"),
            std::string::npos)
      << Slurp(dir + ".out");

  // the same records as one worker running them all, uninterrupted
  std::string whole = root + "/whole";
  ASSERT_TRUE(Bench(whole, 1, /*jobs=*/1).Succeeded());
  EXPECT_EQ(Records(dir).size(), static_cast<size_t>(kEpisodes));
  EXPECT_EQ(Records(dir), Records(whole));
  EXPECT_EQ(RatesAndCounts(dir), RatesAndCounts(whole));
}

}  // namespace
