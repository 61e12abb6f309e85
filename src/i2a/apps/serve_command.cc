// `i2a serve`: the web UI (web/server.h) on --host:--port until interrupted.
#include <csignal>
#include <cstdio>

#include "i2a/apps/commands.h"
#include "i2a/apps/episode_options.h"
#include "i2a/web/server.h"

namespace i2a::apps {
namespace {

web::Server* g_server = nullptr;

// Ctrl-C and SIGTERM stop the server, which lets running episodes end first
void StopOnSignal(int) {
  if (g_server) g_server->Stop();
}

void RunServeCommand(web::ServeOptions& o) {
  ReadWriterEnvironment(o.episode.writer);
  web::Server server(o);
  int port = server.Bind();
  if (!web::IsLoopback(o.host)) {
    std::fprintf(stderr,
                 "WARNING: listening on %s, not on loopback: anyone who can reach this machine "
                 "on port %d can use this server and run episodes on it\n",
                 o.host.c_str(), port);
  }
  std::printf("serving the web UI at http://%s:%d/ (traces in %s/)\n", o.host.c_str(), port,
              o.trace_dir.c_str());
  std::fflush(stdout);
  g_server = &server;
  std::signal(SIGINT, StopOnSignal);
  std::signal(SIGTERM, StopOnSignal);
  server.Listen();
  g_server = nullptr;
}

}  // namespace

Run AddServeCommand(CLI::App& app) {
  auto o = std::make_shared<web::ServeOptions>();
  CLI::App* cmd = app.add_subcommand("serve", "the web UI: instruct, point, watch it act");
  cmd->add_option("--host", o->host,
                  "address to listen on; anything but loopback lets other machines in")
      ->capture_default_str();
  cmd->add_option("--port", o->port, "port to listen on (0: any free port)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  cmd->add_option("--planner", o->episode.planner, "program writer: offline, openai or replay")
      ->capture_default_str();
  cmd->add_option("--trace-dir", o->trace_dir, "where the runs' trace pages are written")
      ->capture_default_str();
  cmd->add_option("--jobs", o->jobs,
                  "episodes doing CPU work at once, across sessions (0: one per core)")
      ->check(CLI::Range(0, 1024))
      ->capture_default_str();
  cmd->add_option("--max-traces", o->max_traces,
                  "the newest run trace folders kept under --trace-dir (about 0.6 MB each); "
                  "older ones are removed after each run")
      ->check(CLI::Range(size_t{1}, size_t{10000000}))
      ->capture_default_str();
  cmd->add_option("--max-sessions", o->limits.max_sessions, "browser sessions at once")
      ->check(CLI::Range(1, 1000))
      ->capture_default_str();
  cmd->add_option("--max-body", o->limits.max_body_bytes, "largest request body, in bytes")
      ->check(CLI::Range(1024, 64 << 20))
      ->capture_default_str();
  cmd->add_option("--max-program", o->limits.max_program_bytes, "largest program, in bytes")
      ->check(CLI::Range(64, 1 << 20))
      ->capture_default_str();
  cmd->add_option("--idle-seconds", o->limits.idle_seconds,
                  "a session not heard from this long ends")
      ->check(CLI::Range(0.0, 7.0 * 24 * 3600))
      ->capture_default_str();
  AddWriterOptions(cmd, o->episode);
  AddPerceptionOptions(cmd, o->episode.segmenter, o->episode.retriever, o->episode.processing,
                       o->episode.models);
  cmd->add_option("--scale", o->episode.world.scale, "image scale (128*scale x 256*scale)")
      ->check(CLI::Range(1, 8))
      ->capture_default_str();
  return [o] { RunServeCommand(*o); };
}

}  // namespace i2a::apps
