// `i2a serve`: the web UI's HTTP server (cpp-httplib). It serves the page (web/page.h, every
// asset inside the binary), the JSON API of docs/api.md over the browser sessions
// (web/sessions.h), and the runs' trace pages read-only under /trace/. Every bad request gets
// a 4xx with {"error": message}; the writer's API key never leaves the server.
//
//   web::ServeOptions o{.host = "127.0.0.1", .port = 0};   // 0: any free port
//   web::Server server(o);
//   int port = server.Bind();
//   std::thread t([&] { server.Listen(); });
//   ...
//   server.Stop(); t.join();
#pragma once

#include <httplib.h>

#include <string>

#include "i2a/agent/episode_runner.h"
#include "i2a/web/requests.h"
#include "i2a/web/sessions.h"
#include "i2a/web/trace_folders.h"

namespace i2a::web {

struct ServeOptions {
  std::string host = "127.0.0.1";
  int port = 8080;
  Limits limits = {};
  std::string trace_dir = "out/serve";  // the runs' trace pages: DIR/SESSION/RUN/index.html
  // episodes doing CPU work at once, across sessions (0: one per core); the others wait their
  // turn, so that memory holds that many episodes' working sets, not one per session
  int jobs = 0;
  size_t max_traces = 1000;  // the newest run folders kept under trace_dir (about 0.6 MB each)
  // what every episode runs with: planner (a program writer), writer, perception, world
  agent::EpisodeOptions episode = {};
};

// whether `host` is a loopback address (127.0.0.0/8, ::1, localhost)
bool IsLoopback(const std::string& host);

class Server {
 public:
  // throws InputError when the options cannot serve (a planner that is not a writer)
  explicit Server(ServeOptions options);
  // binds host:port; returns the port (the one chosen when `port` is 0); throws Error when the
  // address cannot be bound
  int Bind();
  // answers requests until Stop(); after Bind()
  void Listen();
  void Stop();

 private:
  void Routes();
  Json Config() const;
  Json Preview(const Json& body);
  Json Draft(const Json& body);
  Json Run(const Json& body);
  std::string Events(const httplib::Request& req);
  void ServeTrace(const httplib::Request& req, httplib::Response& res) const;

  ServeOptions options_;
  TraceFolders traces_;  // before sessions_: their runs prune it until they end
  Sessions sessions_;
  httplib::Server http_;
};

}  // namespace i2a::web
