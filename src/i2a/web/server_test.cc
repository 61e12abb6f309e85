// The web UI's server through its HTTP API, as a browser talks to it: every bad request gets a
// 4xx with a message that names the problem, sessions are limited, expire and never mix (two
// running at once), a run while another runs is refused, the trace folder is served without
// any path out of it, the writer's API key never reaches the page, and a program's looking
// again (its checks, verify()'s verdict, the replan) is streamed.
#include "i2a/web/server.h"

#include <gtest/gtest.h>

#include <condition_variable>
#include <filesystem>
#include <fstream>
#include <future>
#include <thread>

#include "i2a/agent/pointing.h"
#include "i2a/agent/test_programs.h"
#include "i2a/llm/fake_chat_server.h"
#include "i2a/tasks/episode.h"
#include "i2a/tasks/task.h"

namespace i2a::web {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSecretKey = "sk-web-test-secret-0123456789";

// a server on a free loopback port, answering on its own thread for the test's lifetime
class Served {
 public:
  explicit Served(ServeOptions o, const std::string& name) {
    o.host = "127.0.0.1";
    o.port = 0;
    o.trace_dir = ::testing::TempDir() + "/web_" + name;
    fs::remove_all(o.trace_dir);
    fs::create_directories(o.trace_dir);
    trace_dir_ = o.trace_dir;
    server_ = std::make_unique<Server>(o);
    port_ = server_->Bind();
    thread_ = std::thread([this] { server_->Listen(); });
  }
  ~Served() {
    server_->Stop();
    thread_.join();
  }

  httplib::Client Client() const {
    httplib::Client c("127.0.0.1", port_);
    c.set_read_timeout(120, 0);
    return c;
  }
  const std::string& trace_dir() const { return trace_dir_; }

 private:
  std::unique_ptr<Server> server_;
  int port_ = 0;
  std::thread thread_;
  std::string trace_dir_;
};

struct Reply {
  int status = 0;
  Json body;
  std::string text;
};

Reply Post(httplib::Client& c, const std::string& path, const std::string& body) {
  httplib::Result r = c.Post(path.c_str(), body, "application/json");
  if (!r) return {0, nullptr, "no answer: " + httplib::to_string(r.error())};
  Json j = Json::parse(r->body, nullptr, false);
  return {r->status, j, r->body};
}

Reply Post(httplib::Client& c, const std::string& path, const Json& body) {
  return Post(c, path, body.dump());
}

Reply Get(httplib::Client& c, const std::string& path) {
  httplib::Result r = c.Get(path.c_str());
  if (!r) return {0, nullptr, "no answer: " + httplib::to_string(r.error())};
  return {r->status, Json::parse(r->body, nullptr, false), r->body};
}

std::string NewSession(httplib::Client& c) {
  Reply r = Post(c, "/api/sessions", Json::object());
  EXPECT_EQ(r.status, 200) << r.text;
  return r.body.value("session", "");
}

// the error of a refused request: its status and that its message names `words`
void ExpectError(const Reply& r, int status, const std::string& words) {
  EXPECT_EQ(r.status, status) << r.text;
  ASSERT_TRUE(r.body.is_object()) << "not JSON: " << r.text;
  ASSERT_TRUE(r.body.contains("error")) << r.text;
  EXPECT_NE(r.body["error"].get<std::string>().find(words), std::string::npos)
      << "error \"" << r.body["error"].get<std::string>() << "\" does not say \"" << words << "\"";
}

Json Episode(const std::string& session, uint64_t seed = 3) {
  return {{"session", session}, {"task", "visual_manipulation"}, {"level", "L1"}, {"seed", seed}};
}

// the events of the session's run until it finished (polling, as the page does)
std::vector<Json> RunEvents(httplib::Client& c, const std::string& session) {
  std::vector<Json> events;
  size_t from = 0;
  for (;;) {
    Reply r = Get(c, "/api/events?session=" + session + "&from=" + std::to_string(from));
    EXPECT_EQ(r.status, 200) << r.text;
    if (r.status != 200) return events;
    for (const Json& e : r.body["events"]) events.push_back(e);
    from = r.body["next"].get<size_t>();
    if (r.body["done"].get<bool>()) return events;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
}

const Json& Last(const std::vector<Json>& events) {
  static const Json none = Json::object();
  return events.empty() ? none : events.back();
}

// the true pixel of each pointed object, as the simulated pointing user clicks them
Json TrueClicks(uint64_t seed) {
  tasks::EpisodeSpec spec =
      tasks::FindTask("visual_manipulation").Sample(assets::ParseLevel("L1"), seed);
  tasks::Episode episode(spec, {});
  Json clicks = Json::array();
  for (const perception::Point& p :
       agent::SimulatedClicks(spec, episode.world().Observe(world::ViewName::kTop), seed)) {
    clicks.push_back({{"row", p.row}, {"col", p.col}});
  }
  return clicks;
}

ServeOptions Small() {
  ServeOptions o;
  o.limits.max_sessions = 3;
  o.limits.max_body_bytes = 8192;
  o.limits.max_program_bytes = 2048;
  return o;
}

TEST(WebServer, ServesThePageWithNothingFromElsewhere) {
  Served s(Small(), "page");
  httplib::Client c = s.Client();
  httplib::Result r = c.Get("/");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_NE(r->body.find("<title>instruct2act</title>"), std::string::npos);
  for (const char* outside : {"http://", "https://", "//cdn", "@import"}) {
    EXPECT_EQ(r->body.find(outside), std::string::npos) << "the page names " << outside;
  }
  Reply config = Get(c, "/api/config");
  EXPECT_EQ(config.status, 200);
  EXPECT_EQ(config.body["writer"]["name"], "offline");
  EXPECT_FALSE(config.body["tasks"].empty());
}

TEST(WebServer, RefusesBadJson) {
  Served s(Small(), "bad_json");
  httplib::Client c = s.Client();
  ExpectError(Post(c, "/api/preview", std::string("{\"task\": ")), 400, "invalid JSON");
  ExpectError(Post(c, "/api/preview", std::string("[1, 2]")), 400, "must be a JSON object");
  ExpectError(Post(c, "/api/sessions", std::string("not json")), 400, "invalid JSON");
  std::string id = NewSession(c);
  ExpectError(Post(c, "/api/preview", Json{{"session", id}}), 400, "\"task\" is missing");
  ExpectError(Post(c, "/api/preview", Json{{"session", id}, {"task", 7}}), 400,
              "\"task\" must be a string");
}

// what a hostile client sends: each refused with a 400 that says what is wrong, and the server
// answers the next request
TEST(WebServer, RefusesHostileBodies) {
  Served s(Small(), "hostile");
  httplib::Client c = s.Client();
  std::string id = NewSession(c);
  std::string episode = "{\"session\": \"" + id + "\", \"task\": \"visual_manipulation\"";
  ExpectError(Post(c, "/api/sessions", std::string("\xff\xfe\x00", 3)), 400,
              "invalid JSON at byte 1 (0xff; a body is UTF-8 text)");
  ExpectError(Post(c, "/api/run", episode + ", \"level\": \"L\xc3\"}"), 400, "UTF-8");
  ExpectError(Post(c, "/api/preview", std::string(4000, '[') + std::string(4000, ']')), 400,
              "nested deeper than 16 levels");
  ExpectError(Post(c, "/api/run",
                   episode + ", \"clicks\": " + std::string(20, '[') + std::string(20, ']') + "}"),
              400, "nested deeper than 16 levels");
  ExpectError(Post(c, "/api/preview", episode + ", \"seed\": 1e400}"), 400, "a number too large");
  ExpectError(Post(c, "/api/preview", episode + ", \"seed\": 184467440737095516160}"), 400,
              "\"seed\" must be an integer from 0 to 2147483647, got 1.84467440737095");
  ExpectError(Post(c, "/api/run",
                   episode + ", \"modality\": \"pointing\", \"clicks\": "
                             "[{\"row\": 18446744073709551615, \"col\": 0}]}"),
              400, "\"clicks\" item 1 must be {\"row\": integer, \"col\": integer}");
  ExpectError(Post(c, "/api/run", episode + ", \"task\": \"rotate\"}"), 400,
              "has the key \"task\" twice in one object");
  ExpectError(Post(c, "/api/run", episode + ", \"program\": \"\\u0000\\u0000\"}"), 400,
              "\"program\" holds the control character U+0000 at byte 1");
  ExpectError(Post(c, "/api/preview", episode + ", \"instruction\": \"a\\u001bb\"}"), 400,
              "\"instruction\" holds the control character U+001B at byte 2");
  ExpectError(Post(c, "/api/run", std::string("{\"session\": 5, \"task\": \"rotate\"}")), 400,
              "\"session\" must be a string, got 5");
  ExpectError(Post(c, "/api/run", episode + ", \"level\": [\"L1\"]}"), 400,
              "\"level\" must be a string, got [\"L1\"]");
  // what the client sent comes back in a message only as valid UTF-8
  Reply unknown = Get(c, "/api/events?session=%FF%FE");
  ExpectError(unknown, 404, "no session '");
  EXPECT_EQ(Post(c, "/api/preview", Episode(id)).status, 200);
}

// the trace folders: the newest kept, the oldest gone with their empty session folders, what
// the server did not make left alone
TEST(WebServer, KeepsTheNewestTraceFolders) {
  fs::path root = ::testing::TempDir() + "/web_trace_folders";
  fs::remove_all(root);
  auto page = [&](const std::string& run, int age_seconds) {
    fs::create_directories(root / run);
    fs::path index = root / run / "index.html";
    std::ofstream(index) << run;
    fs::last_write_time(index,
                        fs::file_time_type::clock::now() - std::chrono::seconds(age_seconds));
  };
  page("00000000000000aa/1", 50);
  page("00000000000000aa/2", 40);
  page("00000000000000bb/1", 30);
  page("00000000000000cc/1", 10);
  page("00000000000000cc/2", 20);
  fs::create_directories(root / "00000000000000cc/3");  // still running: no page yet
  fs::create_directories(root / "notes/1");             // not the server's
  TraceFolders traces(root, 3);
  EXPECT_EQ(traces.Prune(), 3u);
  std::vector<std::string> kept;
  for (const fs::path& p : traces.Runs()) kept.push_back(fs::relative(p, root).string());
  EXPECT_EQ(kept, (std::vector<std::string>{"00000000000000cc/2", "00000000000000cc/1",
                                            "00000000000000cc/3"}));
  EXPECT_FALSE(fs::exists(root / "00000000000000aa"));
  EXPECT_FALSE(fs::exists(root / "00000000000000bb"));
  EXPECT_TRUE(fs::exists(root / "notes/1"));
  EXPECT_EQ(traces.Prune(), 0u);
}

TEST(WebServer, RefusesUnknownTaskAndLevel) {
  Served s(Small(), "unknown");
  httplib::Client c = s.Client();
  std::string id = NewSession(c);
  Json body = Episode(id);
  body["task"] = "juggle";
  ExpectError(Post(c, "/api/preview", body), 400, "juggle");
  body = Episode(id);
  body["level"] = "L9";
  ExpectError(Post(c, "/api/preview", body), 400, "L9");
  body = Episode(id);
  body["modality"] = "telepathy";
  ExpectError(Post(c, "/api/run", body), 400, "telepathy");
}

TEST(WebServer, RefusesSeedsOutOfRange) {
  Served s(Small(), "seed");
  httplib::Client c = s.Client();
  std::string id = NewSession(c);
  for (Json seed : {Json(-1), Json(kMaxSeed + 1), Json(1.5), Json("3")}) {
    Json body = Episode(id);
    body["seed"] = seed;
    ExpectError(Post(c, "/api/preview", body), 400, "\"seed\" must be an integer from 0 to");
  }
  Json body = Episode(id);
  body["seed"] = kMaxSeed;
  EXPECT_EQ(Post(c, "/api/preview", body).status, 200);
}

TEST(WebServer, RefusesClicksOutsideTheImage) {
  Served s(Small(), "clicks");
  httplib::Client c = s.Client();
  std::string id = NewSession(c);
  Json body = Episode(id);
  body["modality"] = "pointing";
  body["clicks"] = {{{"row", 40}, {"col", 60}}, {{"row", 128}, {"col", 10}}};
  ExpectError(Post(c, "/api/run", body), 400, "click 2 (row 128, col 10) is outside");
  body["clicks"] = {{{"row", 40}, {"col", -1}}, {{"row", 10}, {"col", 10}}};
  ExpectError(Post(c, "/api/run", body), 400, "click 1 (row 40, col -1) is outside");
  body["clicks"] = {{{"row", 40}, {"col", 60}}};
  ExpectError(Post(c, "/api/run", body), 400, "2 clicks, got 1");
  body["clicks"] = {{{"row", "a"}, {"col", 60}}, {{"row", 1}, {"col", 1}}};
  ExpectError(Post(c, "/api/run", body), 400, "\"clicks\" item 1 must be");
  body = Episode(id);
  body["clicks"] = {{{"row", 1}, {"col", 1}}};
  ExpectError(Post(c, "/api/run", body), 400, "are for modality pointing");
}

TEST(WebServer, RefusesAProgramOverTheLimit) {
  Served s(Small(), "program");
  httplib::Client c = s.Client();
  std::string id = NewSession(c);
  Json body = Episode(id);
  body["program"] = "def main():\n" + std::string(3000, '#') + "\n";
  ExpectError(Post(c, "/api/run", body), 413, "the limit is 2048");
}

TEST(WebServer, RefusesAnOversizedBody) {
  Served s(Small(), "body");
  httplib::Client c = s.Client();
  std::string id = NewSession(c);
  Json body = Episode(id);
  body["instruction"] = std::string(10000, 'a');
  ExpectError(Post(c, "/api/preview", body), 413, "larger than the limit of 8192 bytes");
  // the server is still there
  EXPECT_EQ(Post(c, "/api/preview", Episode(id)).status, 200);
}

TEST(WebServer, LimitsSessionsAndEndsIdleOnes) {
  {
    Served s(Small(), "sessions");
    httplib::Client c = s.Client();
    for (int i = 0; i < 3; ++i) EXPECT_FALSE(NewSession(c).empty());
    ExpectError(Post(c, "/api/sessions", Json::object()), 429, "too many sessions: 3");
    ExpectError(Post(c, "/api/preview", Episode("0123456789abcdef")), 404, "no session");
  }
  ServeOptions o = Small();
  o.limits.idle_seconds = 0;  // every session has been idle long enough by its next request
  Served s(o, "idle");
  httplib::Client c = s.Client();
  std::string id = NewSession(c);
  ExpectError(Post(c, "/api/preview", Episode(id)), 404, "no session '" + id + "'");
  for (int i = 0; i < 5; ++i) EXPECT_FALSE(NewSession(c).empty());
}

TEST(WebServer, RefusesBadEventRequests) {
  Served s(Small(), "events");
  httplib::Client c = s.Client();
  std::string id = NewSession(c);
  ExpectError(Get(c, "/api/events?session=" + id), 404, "has not run anything yet");
  ExpectError(Get(c, "/api/events?session=" + id + "&from=-1"), 400, "\"from\" must be");
  ExpectError(Get(c, "/api/nothing"), 404, "no such path: /api/nothing");
}

TEST(WebServer, PreviewShowsWhatAPersonSees) {
  Served s(Small(), "preview");
  httplib::Client c = s.Client();
  std::string id = NewSession(c);
  Reply multi = Post(c, "/api/preview", Episode(id));
  ASSERT_EQ(multi.status, 200) << multi.text;
  EXPECT_EQ(multi.body["instruction"], "Put the {dragged_obj} into the {base_obj}.");
  EXPECT_EQ(multi.body["images"].size(), 2u);
  EXPECT_EQ(multi.body["width"], 256);
  EXPECT_EQ(multi.body["height"], 128);
  EXPECT_EQ(multi.body["top"].get<std::string>().rfind("data:image/png;base64,", 0), 0u);
  Json body = Episode(id);
  body["modality"] = "pointing";
  Reply pointing = Post(c, "/api/preview", body);
  EXPECT_EQ(pointing.body["instruction"], "Put this object into that one.");
  EXPECT_EQ(pointing.body["clicks"], 2);
  EXPECT_TRUE(pointing.body["images"].empty());
  // nothing but the views, the instruction and its images
  std::vector<std::string> keys;
  for (auto& [k, v] : pointing.body.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"instruction", "top", "front", "width", "height",
                                            "images", "clicks"}));
}

TEST(WebServer, PointingRunsThePersonsClicks) {
  Served s(Small(), "pointing");
  httplib::Client c = s.Client();
  std::string id = NewSession(c);
  Json body = Episode(id);
  body["modality"] = "pointing";
  Reply draft = Post(c, "/api/draft", body);
  ASSERT_EQ(draft.status, 200) << draft.text;
  EXPECT_TRUE(draft.body["error"].is_null()) << draft.text;
  body["program"] = draft.body["program"];
  body["clicks"] = TrueClicks(3);
  ASSERT_EQ(Post(c, "/api/run", body).status, 200);
  std::vector<Json> events = RunEvents(c, id);
  ASSERT_EQ(Last(events)["type"], "finished");
  EXPECT_TRUE(Last(events)["success"].get<bool>()) << Last(events).dump();
  EXPECT_EQ(events.front()["clicks"], body["clicks"]);
  // the same objects the other way round: the base goes onto the dragged object
  std::reverse(body["clicks"].begin(), body["clicks"].end());
  ASSERT_EQ(Post(c, "/api/run", body).status, 200);
  events = RunEvents(c, id);
  EXPECT_FALSE(Last(events)["success"].get<bool>());
  EXPECT_FALSE(Last(events)["failure"].get<std::string>().empty());
  // its trace page is served, from the session's run 2
  std::string trace = Last(events)["trace"];
  EXPECT_EQ(trace, "/trace/" + id + "/2/index.html");
  httplib::Result page = c.Get(trace.c_str());
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("failure: "), std::string::npos);
}

TEST(WebServer, ShowsTheInterpretersErrorAtItsLine) {
  Served s(Small(), "error_line");
  httplib::Client c = s.Client();
  std::string id = NewSession(c);
  Json body = Episode(id);
  body["program"] = "def main():\n    image = GetObsImage(obs)\n    return undefined_name\n";
  ASSERT_EQ(Post(c, "/api/run", body).status, 200);
  std::vector<Json> events = RunEvents(c, id);
  auto ran =
      std::find_if(events.begin(), events.end(), [](const Json& e) { return e["type"] == "ran"; });
  ASSERT_NE(ran, events.end());
  EXPECT_FALSE((*ran)["ok"].get<bool>());
  EXPECT_EQ((*ran)["line"], 3);
  EXPECT_NE((*ran)["error"].get<std::string>().find("NameError"), std::string::npos);
  EXPECT_FALSE(Last(events)["success"].get<bool>());
}

TEST(WebServer, ServesTracesWithNoPathOut) {
  Served s(Small(), "paths");
  std::ofstream(fs::path(s.trace_dir()).parent_path() / "web_paths_secret.txt")
      << "the secret's contents";
  fs::create_directories(s.trace_dir() + "/abc");
  std::ofstream(s.trace_dir() + "/abc/index.html") << "<p>trace</p>";
  fs::create_symlink(fs::path(s.trace_dir()).parent_path() / "web_paths_secret.txt",
                     s.trace_dir() + "/abc/link.txt");
  httplib::Client c = s.Client();
  Reply ok = Get(c, "/trace/abc/index.html");
  EXPECT_EQ(ok.status, 200);
  EXPECT_EQ(ok.text, "<p>trace</p>");
  for (const char* path :
       {"/trace/../web_paths_secret.txt", "/trace/%2e%2e/web_paths_secret.txt",
        "/trace/abc/../../web_paths_secret.txt", "/trace/abc/%2E%2E/%2E%2E/web_paths_secret.txt",
        "/trace/abc/link.txt", "/trace//etc/passwd", "/trace/abc", "/trace/abc/missing.png"}) {
    Reply r = Get(c, path);
    EXPECT_GE(r.status, 400) << path;
    EXPECT_LT(r.status, 500) << path;
    EXPECT_EQ(r.text.find("the secret's contents"), std::string::npos) << path;
    EXPECT_TRUE(r.body.contains("error")) << path;
  }
}

// an openai writer behind a fake server whose answers wait until the test lets them go
class HeldWriter {
 public:
  explicit HeldWriter(std::string program) : program_(std::move(program)) {
    server_.SetHandler([this](const llm::ReceivedRequest&, int) {
      std::unique_lock lock(mutex_);
      ++waiting_;
      changed_.notify_all();
      changed_.wait(lock, [this] { return released_; });
      return llm::ScriptedReply{.body = llm::ChatReply("```python\n" + program_ + "```")};
    });
  }
  ~HeldWriter() { Release(); }

  ServeOptions Options() const {
    ServeOptions o = Small();
    o.episode.planner = "openai";
    o.episode.writer.url = server_.url();
    o.episode.writer.model = "held";
    o.episode.writer.api_key = kSecretKey;
    o.episode.attempts = 1;
    return o;
  }
  // waits until `n` requests are held
  void AwaitHeld(int n) {
    std::unique_lock lock(mutex_);
    changed_.wait(lock, [&] { return waiting_ >= n; });
  }
  void Release() {
    std::lock_guard lock(mutex_);
    released_ = true;
    changed_.notify_all();
  }
  std::vector<llm::ReceivedRequest> received() const { return server_.received(); }

 private:
  std::string program_;
  std::mutex mutex_;
  std::condition_variable changed_;
  int waiting_ = 0;
  bool released_ = false;
  llm::FakeChatServer server_;
};

// the offline writer's program for visual_manipulation, multimodal
std::string OfflineProgram(uint64_t seed = 3) {
  agent::EpisodeOptions o{.task = "visual_manipulation", .seed = seed};
  return agent::DraftProgram(o).program;
}

TEST(WebServer, RefusesARunWhileAnotherRuns) {
  HeldWriter writer(OfflineProgram());
  Served s(writer.Options(), "busy");
  httplib::Client c = s.Client();
  std::string id = NewSession(c);
  ASSERT_EQ(Post(c, "/api/run", Episode(id)).status, 200);
  writer.AwaitHeld(1);  // run 1 is waiting for its program
  ExpectError(Post(c, "/api/run", Episode(id)), 409, "run 1 of this session is still going");
  writer.Release();
  std::vector<Json> events = RunEvents(c, id);
  EXPECT_TRUE(Last(events)["success"].get<bool>()) << Last(events).dump();
  EXPECT_EQ(Post(c, "/api/run", Episode(id)).status, 200) << "a run after it ended is refused";
  RunEvents(c, id);
}

TEST(WebServer, TwoSessionsRunAtOnceWithoutMixing) {
  HeldWriter writer(OfflineProgram());
  Served s(writer.Options(), "two");
  httplib::Client a = s.Client(), b = s.Client();
  std::string ida = NewSession(a), idb = NewSession(b);
  Reply preview_a = Post(a, "/api/preview", Episode(ida, 3));
  Reply preview_b = Post(b, "/api/preview", Episode(idb, 7));
  ASSERT_NE(preview_a.body["top"], preview_b.body["top"]);
  ASSERT_EQ(Post(a, "/api/run", Episode(ida, 3)).status, 200);
  ASSERT_EQ(Post(b, "/api/run", Episode(idb, 7)).status, 200);
  writer.AwaitHeld(2);  // both episodes are running, each waiting for its program
  writer.Release();
  std::vector<Json> ea, eb;
  std::thread ta([&] { ea = RunEvents(a, ida); });
  std::thread tb([&] { eb = RunEvents(b, idb); });
  ta.join();
  tb.join();
  ASSERT_FALSE(ea.empty());
  ASSERT_FALSE(eb.empty());
  EXPECT_EQ(ea.front()["top"], preview_a.body["top"]);
  EXPECT_EQ(eb.front()["top"], preview_b.body["top"]);
  EXPECT_EQ(Last(ea)["seed"], 3);
  EXPECT_EQ(Last(eb)["seed"], 7);
  EXPECT_TRUE(Last(ea)["success"].get<bool>()) << Last(ea).dump();
  EXPECT_TRUE(Last(eb)["success"].get<bool>()) << Last(eb).dump();
  EXPECT_EQ(Last(ea)["trace"], "/trace/" + ida + "/1/index.html");
  EXPECT_EQ(Last(eb)["trace"], "/trace/" + idb + "/1/index.html");
}

TEST(WebServer, NeverSendsTheApiKey) {
  HeldWriter writer(OfflineProgram());
  writer.Release();
  Served s(writer.Options(), "key");
  httplib::Client c = s.Client();
  std::string seen = c.Get("/")->body + Get(c, "/api/config").text;
  std::string id = NewSession(c);
  seen += Post(c, "/api/preview", Episode(id)).text + Post(c, "/api/draft", Episode(id)).text;
  ASSERT_EQ(Post(c, "/api/run", Episode(id)).status, 200);
  for (const Json& e : RunEvents(c, id)) seen += e.dump();
  seen += c.Get(("/trace/" + id + "/1/index.html").c_str())->body;
  EXPECT_EQ(seen.find(kSecretKey), std::string::npos);
  // the writer did use it
  ASSERT_FALSE(writer.received().empty());
  EXPECT_EQ(writer.received()[0].headers.find("Authorization")->second,
            std::string("Bearer ") + kSecretKey);
}

// the events of `type`, in order
std::vector<Json> OfType(const std::vector<Json>& events, const std::string& type) {
  std::vector<Json> out;
  for (const Json& e : events) {
    if (e["type"] == type) out.push_back(e);
  }
  return out;
}

TEST(WebServer, StreamsTheChecksTheVerdictAndTheReplan) {
  llm::FakeChatServer chat;
  // answer 1 leaves the dragged object where it was and looks again
  chat.Push({.body = llm::ChatReply(agent::StaysPut(agent::kVerifyInside))});
  // answer 2, the offline program, looks again with its own verify() and sees the object in the
  // base
  std::string second = OfflineProgram(2);
  ASSERT_NE(second.find("def verify"), std::string::npos) << second;
  chat.Push({.body = llm::ChatReply("```python\n" + second + "```")});
  ServeOptions o = Small();
  o.episode.planner = "openai";
  o.episode.writer.url = chat.url();
  o.episode.writer.model = "scripted";
  Served s(o, "looking_again");
  httplib::Client c = s.Client();
  std::string id = NewSession(c);
  ASSERT_EQ(Post(c, "/api/run", Episode(id, 2)).status, 200);
  std::vector<Json> events = RunEvents(c, id);
  ASSERT_TRUE(Last(events)["success"].get<bool>()) << Last(events).dump();

  std::vector<Json> checks = OfType(events, "check"), verdicts = OfType(events, "verified");
  std::vector<Json> replans = OfType(events, "replan");
  std::string types;
  for (const Json& e : events) types += e["type"].get<std::string>() + " ";
  ASSERT_GE(checks.size(), 2u) << types;
  EXPECT_EQ(checks[0]["function"], "IsInside");
  EXPECT_FALSE(checks[0]["looked"].get<std::string>().empty());
  EXPECT_FALSE(checks[0]["decided"].get<std::string>().empty());
  EXPECT_EQ(checks[0]["overlay"].get<std::string>().rfind("data:image/png;base64,", 0), 0u);
  ASSERT_EQ(verdicts.size(), 2u);
  EXPECT_EQ(verdicts[0]["attempt"], 1);
  EXPECT_EQ(verdicts[0]["done"], false);
  EXPECT_EQ(verdicts[0]["why"], "the dragged object is not in the base");
  EXPECT_TRUE(verdicts[0]["error"].is_null());
  EXPECT_FALSE(verdicts[0]["seen"].empty());
  EXPECT_EQ(verdicts[1]["attempt"], 2);
  EXPECT_EQ(verdicts[1]["done"], true);
  ASSERT_EQ(replans.size(), 1u);
  EXPECT_EQ(replans[0]["attempt"], 1);
  EXPECT_NE(replans[0]["message"].get<std::string>().find("the dragged object is not in the base"),
            std::string::npos)
      << replans[0]["message"];
  // in order: answer 1's verdict, the replan, then answer 2
  auto at = [&](const Json& e) { return std::find(events.begin(), events.end(), e); };
  auto second_program = std::find_if(events.begin(), events.end(), [](const Json& e) {
    return e["type"] == "program" && e["attempt"] == 2;
  });
  EXPECT_LT(at(verdicts[0]), at(replans[0]));
  EXPECT_LT(at(replans[0]), second_program);
  EXPECT_LT(second_program, at(verdicts[1]));
  const Json& answers = Last(events)["answers"];
  ASSERT_EQ(answers.size(), 2u);
  EXPECT_NE(answers[0]["program"].get<std::string>().find("def verify"), std::string::npos);
  EXPECT_EQ(answers[0]["error"], "verify: not done: the dragged object is not in the base");
  EXPECT_TRUE(answers[1]["error"].is_null());
}

TEST(WebServer, OnlyServesWithAProgramWriter) {
  ServeOptions o;
  o.episode.planner = "oracle";
  EXPECT_THROW(Server{o}, InputError);
  EXPECT_TRUE(IsLoopback("127.0.0.1"));
  EXPECT_TRUE(IsLoopback("::1"));
  EXPECT_FALSE(IsLoopback("0.0.0.0"));
}

}  // namespace
}  // namespace i2a::web
