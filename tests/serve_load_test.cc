// `i2a serve` under load, on loopback: 8 sessions each run 50 episodes one after another, with
// hostile requests between the runs (bytes that are not UTF-8, JSON nested 100,000 deep,
// numbers past 64 bits, wrong types, a key twice, a program of NUL bytes, paths out of the
// trace folder). Every run must finish, every hostile request must get a 4xx with a message,
// the server must answer afterwards, keep no more trace folders than --max-traces and stop
// cleanly on SIGTERM. Runs are cheap on purpose (scale 1, the three-object visual_manipulation
// L1, one run in ten by the offline writer and the others a program that only prints): the
// test is about the server, not the episodes. Memory is measured by scripts/serve_rss.py, not
// asserted here.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "i2a/core/json.h"

namespace {

namespace fs = std::filesystem;
using i2a::Json;

constexpr int kSessions = 8;
constexpr int kRunsPerSession = 50;
constexpr int kMaxTraces = 30;
constexpr int kWriterEvery = 10;

// `i2a serve` on a free loopback port, stopped with SIGTERM when done
class ServeProcess {
 public:
  explicit ServeProcess(const std::string& trace_dir) {
    int out[2];
    if (pipe(out) != 0) return;
    pid_ = fork();
    if (pid_ == 0) {
      dup2(out[1], 1);
      close(out[0]);
      std::string traces = std::to_string(kMaxTraces);
      execl(I2A_BINARY, I2A_BINARY, "serve", "--port", "0", "--scale", "1", "--trace-dir",
            trace_dir.c_str(), "--max-traces", traces.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    close(out[1]);
    // "serving the web UI at http://127.0.0.1:PORT/ ..."
    std::string line;
    char c;
    while (read(out[0], &c, 1) == 1 && c != '\n') line += c;
    close(out[0]);
    size_t colon = line.find(':', line.find("127.0.0.1"));
    if (colon != std::string::npos) port_ = std::atoi(line.c_str() + colon + 1);
  }
  // SIGTERM, then its exit status (-1 when it did not exit by itself)
  int Stop() {
    if (pid_ <= 0) return -1;
    kill(pid_, SIGTERM);
    int status = 0;
    waitpid(pid_, &status, 0);
    pid_ = 0;
    return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  }
  ~ServeProcess() {
    if (pid_ > 0) {
      kill(pid_, SIGKILL);
      waitpid(pid_, nullptr, 0);
    }
  }
  int port() const { return port_; }

 private:
  pid_t pid_ = 0;
  int port_ = 0;
};

struct Reply {
  int status = 0;
  Json body;
  std::string text;
};

Reply Answer(const httplib::Result& r) {
  if (!r) return {0, nullptr, "no answer: " + httplib::to_string(r.error())};
  return {r->status, Json::parse(r->body, nullptr, false), r->body};
}

class Client {
 public:
  explicit Client(int port) : http_("127.0.0.1", port) { http_.set_read_timeout(120, 0); }
  Reply Post(const std::string& path, const std::string& body) {
    return Answer(http_.Post(path.c_str(), body, "application/json"));
  }
  Reply Get(const std::string& path) { return Answer(http_.Get(path.c_str())); }

 private:
  httplib::Client http_;
};

struct Hostile {
  std::string what, method, path, body;
};

std::string PrintingProgram(int run) {
  return "def main():\n    print('run', " + std::to_string(run) + ")\n\nmain()\n";
}

std::string Nested(size_t depth) { return std::string(depth, '[') + std::string(depth, ']'); }

// requests no server should take, naming `session` where a live one makes them go further
std::vector<Hostile> HostileRequests(const std::string& session) {
  std::string s = "\"session\": \"" + session + "\"";
  std::string episode = "{" + s + ", \"task\": \"visual_manipulation\"";
  return {
      {"bytes that are not UTF-8", "POST", "/api/sessions", std::string("\xff\xfe\x00", 3)},
      {"not UTF-8 inside a string", "POST", "/api/run", episode + ", \"level\": \"L\xc3\"}"},
      {"JSON nested 100,000 deep", "POST", "/api/run",
       "{" + s + ", \"task\": " + Nested(100000) + "}"},
      {"a bare array nested 100,000 deep", "POST", "/api/preview", Nested(100000)},
      {"a seed past 64 bits", "POST", "/api/run", episode + ", \"seed\": 184467440737095516160}"},
      {"a seed past int64", "POST", "/api/run", episode + ", \"seed\": 9223372036854775808}"},
      {"a number past double", "POST", "/api/preview", episode + ", \"seed\": 1e400}"},
      {"a click past 64 bits", "POST", "/api/run",
       episode + ", \"modality\": \"pointing\", \"clicks\": [{\"row\": 18446744073709551615, "
                 "\"col\": 0}]}"},
      {"a task that is a number", "POST", "/api/run", "{" + s + ", \"task\": 17}"},
      {"a session that is an object", "POST", "/api/run",
       "{\"session\": {}, \"task\": \"rotate\"}"},
      {"clicks that are a string", "POST", "/api/draft", episode + ", \"clicks\": \"0,0\"}"},
      {"a key twice", "POST", "/api/run", episode + ", \"task\": \"rotate\"}"},
      {"a program of NUL bytes", "POST", "/api/run",
       episode + ", \"program\": \"\\u0000\\u0000\\u0000\\u0000\"}"},
      {"a body that is a string", "POST", "/api/sessions", "\"hello\""},
      {"a body cut short", "POST", "/api/run", episode},
      {"a body over the limit", "POST", "/api/run", std::string(300 * 1024, ' ')},
      {"an events count that is not one", "GET", "/api/events?session=" + session + "&from=-1", ""},
      {"a session id that is not UTF-8", "GET", "/api/events?session=%FF%FE&from=0", ""},
      {"a path out of the trace folder", "GET", "/trace/../../../etc/passwd", ""},
      {"an encoded path out of it", "GET", "/trace/%2e%2e/%2e%2e/etc/passwd", ""},
  };
}

// a 4xx with {"error": message}, or what was wrong
std::string RefusalProblem(const Reply& r) {
  if (r.status < 400 || r.status > 499)
    return "status " + std::to_string(r.status) + ": " + r.text.substr(0, 200);
  if (!r.body.is_object() || !r.body.contains("error") || !r.body["error"].is_string() ||
      r.body["error"].get<std::string>().empty()) {
    return "no {\"error\": message} in " + r.text.substr(0, 200);
  }
  return "";
}

// the finished event of the session's run, polling as the page does; null when it never came
Json WaitFinished(Client& c, const std::string& session, int run) {
  size_t from = 0;
  for (int polls = 0; polls < 20000; ++polls) {
    Reply r = c.Get("/api/events?session=" + session + "&from=" + std::to_string(from));
    if (r.status != 200 || r.body["run"] != run) return nullptr;
    for (const Json& e : r.body["events"]) {
      if (e["type"] == "finished") return e;
    }
    from = r.body["next"].get<size_t>();
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return nullptr;
}

struct Tally {
  std::mutex mutex;
  std::vector<std::string> problems;
  std::atomic<int> finished{0}, refused{0};
  void Problem(const std::string& p) {
    std::lock_guard lock(mutex);
    if (problems.size() < 20) problems.push_back(p);
  }
};

void RunSession(int port, int index, Tally& tally) {
  Client c(port);
  Reply created = c.Post("/api/sessions", "{}");
  if (created.status != 200) return tally.Problem("no session: " + created.text);
  std::string session = created.body["session"].get<std::string>();
  std::vector<Hostile> hostile = HostileRequests(session);
  for (int run = 1; run <= kRunsPerSession; ++run) {
    Json body = {{"session", session},
                 {"task", "visual_manipulation"},
                 {"level", "L1"},
                 {"seed", index * kRunsPerSession + run}};
    // the writer's whole episode every kWriterEvery runs; between them a program of the page's
    // editor that only prints, which still builds, renders, judges and traces the episode
    if (run % kWriterEvery != 1) body["program"] = PrintingProgram(run);
    Reply started = c.Post("/api/run", body.dump());
    if (started.status != 200 || started.body["run"] != run) {
      return tally.Problem("session " + std::to_string(index) + " run " + std::to_string(run) +
                           " did not start: " + started.text.substr(0, 200));
    }
    // while it runs: the next hostile request of this session's turn
    const Hostile& h = hostile[static_cast<size_t>(index + run) % hostile.size()];
    Reply refused = h.method == "GET" ? c.Get(h.path) : c.Post(h.path, h.body);
    std::string problem = RefusalProblem(refused);
    if (problem.empty()) {
      ++tally.refused;
    } else {
      tally.Problem(h.what + ": " + problem);
    }
    Json finished = WaitFinished(c, session, run);
    if (finished.is_null() || !finished.contains("success")) {
      tally.Problem("session " + std::to_string(index) + " run " + std::to_string(run) +
                    " never finished");
      return;
    }
    ++tally.finished;
  }
}

TEST(ServeLoad, EightSessionsOfFiftyRunsWithHostileRequestsBetween) {
  std::string traces = testing::TempDir() + "/serve_load_traces";
  fs::remove_all(traces);
  ServeProcess server(traces);
  ASSERT_GT(server.port(), 0) << "i2a serve printed no port";
  Tally tally;
  std::vector<std::thread> sessions;
  for (int i = 0; i < kSessions; ++i) {
    sessions.emplace_back(RunSession, server.port(), i, std::ref(tally));
  }
  for (std::thread& t : sessions) t.join();
  for (const std::string& p : tally.problems) ADD_FAILURE() << p;
  EXPECT_EQ(tally.finished.load(), kSessions * kRunsPerSession);
  EXPECT_EQ(tally.refused.load(), kSessions * kRunsPerSession);

  // every hostile request once more, now that nothing runs, and then the server still answers
  Client c(server.port());
  for (const Hostile& h : HostileRequests("0123456789abcdef")) {
    Reply r = h.method == "GET" ? c.Get(h.path) : c.Post(h.path, h.body);
    EXPECT_EQ(RefusalProblem(r), "") << h.what;
  }
  Reply config = c.Get("/api/config");
  EXPECT_EQ(config.status, 200) << config.text;
  // the load's 8 sessions are still open: a ninth is refused, with its reason
  Reply ninth = c.Post("/api/sessions", "{}");
  EXPECT_EQ(ninth.status, 429) << ninth.text;
  EXPECT_EQ(RefusalProblem(ninth), "");

  // stopping waits for the runs' threads, which prune the trace folders after each run
  EXPECT_EQ(server.Stop(), 0);
  size_t kept = 0;
  for (const auto& session : fs::directory_iterator(traces)) {
    for (const auto& run : fs::directory_iterator(session.path())) {
      kept += fs::exists(run.path() / "index.html");
    }
  }
  EXPECT_EQ(kept, static_cast<size_t>(kMaxTraces));
}

}  // namespace
