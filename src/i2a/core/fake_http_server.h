// A fake OpenAI-compatible HTTP server for tests of the clients that talk to one (chat
// completions, audio transcriptions; header-only). It listens on 127.0.0.1 at a free port on its
// own thread, answers every POST from a queue of scripted replies (then from a handler, if one
// is set), records each request it received (a multipart form's parts in `files`) and counts the
// requests in flight. The destructor stops it, cutting short any reply still waiting out its
// delay.
//
//   FakeHttpServer server;
//   server.Push({.body = R"({"text": "put the red heart into the green bowl"})"});
//   server.Push({.status = 429, .body = "slow down", .headers = {{"Retry-After", "1"}}});
//   ... a client of server.url() ...
//   server.received()[0].body          // the body the client sent
//   server.received()[0].files["model"].content   // or a part of its multipart form
#pragma once

#include <httplib.h>

#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace i2a {

// what the fake server sends for one request
struct ScriptedReply {
  int status = 200;
  std::string body = {};
  httplib::Headers headers = {};  // e.g. {{"Retry-After", "1"}}
  double delay_seconds = 0;       // waited before replying
};

// what the fake server received
struct ReceivedRequest {
  std::string path;
  std::string body;  // empty for a multipart form, whose parts are in `files`
  httplib::Headers headers;
  std::chrono::steady_clock::time_point arrival;
  httplib::MultipartFormDataMap files = {};
};

class FakeHttpServer {
 public:
  // the reply to the request numbered `index` (0 for the first), once the queue is empty
  using Handler = std::function<ScriptedReply(const ReceivedRequest& request, int index)>;

  FakeHttpServer() {
    server_.Post(".*", [this](const httplib::Request& request, httplib::Response& response) {
      Serve(request, response);
    });
    port_ = server_.bind_to_any_port("127.0.0.1");
    thread_ = std::thread([this] { server_.listen_after_bind(); });
    // stop() does nothing to a server that is not running yet
    while (!server_.is_running()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }

  ~FakeHttpServer() {
    {
      std::lock_guard lock(mutex_);
      stopping_ = true;
    }
    stopped_.notify_all();
    server_.stop();
    thread_.join();
  }

  FakeHttpServer(const FakeHttpServer&) = delete;
  FakeHttpServer& operator=(const FakeHttpServer&) = delete;

  int port() const { return port_; }
  // the base URL a client takes (`--llm-url`, `--asr-url`)
  std::string url() const { return "http://127.0.0.1:" + std::to_string(port_) + "/v1"; }

  void Push(ScriptedReply reply) {
    std::lock_guard lock(mutex_);
    queue_.push_back(std::move(reply));
  }

  void SetHandler(Handler handler) {
    std::lock_guard lock(mutex_);
    handler_ = std::move(handler);
  }

  std::vector<ReceivedRequest> received() const {
    std::lock_guard lock(mutex_);
    return received_;
  }

  // the most requests the server was answering at one time
  int max_in_flight() const {
    std::lock_guard lock(mutex_);
    return max_in_flight_;
  }

 private:
  void Serve(const httplib::Request& request, httplib::Response& response) {
    ScriptedReply reply = NextReply({request.path, request.body, request.headers,
                                     std::chrono::steady_clock::now(), request.files});
    WaitOut(reply.delay_seconds);
    response.status = reply.status;
    for (const auto& [name, value] : reply.headers) response.set_header(name, value);
    response.set_content(reply.body, "application/json");
  }

  // records `request` and picks its reply; the handler runs unlocked, so it may call the server
  ScriptedReply NextReply(const ReceivedRequest& request) {
    Handler handler;
    int index = 0;
    {
      std::lock_guard lock(mutex_);
      index = static_cast<int>(received_.size());
      received_.push_back(request);
      if (!queue_.empty()) {
        ScriptedReply reply = std::move(queue_.front());
        queue_.pop_front();
        return reply;
      }
      handler = handler_;
    }
    if (handler) return handler(request, index);
    return {.status = 500, .body = R"({"error": {"message": "fake server: nothing scripted"}})"};
  }

  // the request counts as in flight while it waits out its delay (cut short by the destructor)
  void WaitOut(double seconds) {
    std::unique_lock lock(mutex_);
    max_in_flight_ = std::max(max_in_flight_, ++in_flight_);
    stopped_.wait_for(lock, std::chrono::duration<double>(seconds), [this] { return stopping_; });
    --in_flight_;
  }

  httplib::Server server_;
  std::thread thread_;
  int port_ = 0;
  mutable std::mutex mutex_;
  std::condition_variable stopped_;
  bool stopping_ = false;
  std::deque<ScriptedReply> queue_;
  Handler handler_;
  std::vector<ReceivedRequest> received_;
  int in_flight_ = 0;
  int max_in_flight_ = 0;
};

}  // namespace i2a
