// A client of OpenAI-compatible HTTP servers, shared by the chat-completions writer
// (llm/openai_writer.h) and the transcription client (speech/openai_transcriber.h), so that
// both follow one set of rules:
// - a base URL such as http://127.0.0.1:8080/v1 (http or https, a host name, an IPv4 address or
//   a bracketed IPv6 address, the port defaulting to 80 or 443) to which each request's path is
//   added;
// - `Authorization: Bearer KEY` when a key is set; the key never appears in an error: every
//   failure text passes through `Hide`, and the server's words after a 401 or 403 are left out;
// - 429 and 5xx replies retried up to `max_retries` times, waiting the reply's Retry-After (cut
//   to 60 s; it holds back every thread sharing the client) or a backoff of 0.5 s, 1 s, 2 s, ...
//   at most 30 s; other statuses, timeouts and connection failures are not retried;
// - `timeout_seconds` bounds connecting, sending and each wait for reply bytes;
// - at most `concurrency` requests in flight over every thread sharing the client.
//
//   http::Client client({.url = "http://127.0.0.1:8080/v1", .api_key = key});  // InputError
//   http::Reply r = client.Post("/chat/completions", body, "application/json");
//   // throws http::RequestFailure("HTTP 500 after 5 attempts: ...", "timeout after 60 s ...")
#pragma once

#include <chrono>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <string>

#include "i2a/core/error.h"

namespace i2a::http {

// "0.5", "60": seconds as a person writes them
std::string FormatSeconds(double seconds);
bool IsBlank(const std::string& text);
// `text` on one line with its whitespace runs collapsed, cut to `max_chars` characters (between
// UTF-8 characters; 200 suits a quote in a failure reason) and valid UTF-8 (a failure reason
// ends up in JSON records); `if_empty` when nothing is left
std::string OneLine(const std::string& text, const char* if_empty = "(empty)",
                    size_t max_chars = 200);
// the server's own words for a failed request: OpenAI's {"error": {"message": ...}}, else a
// {"error": "..."} or {"message": "..."}, else the body itself, on one line
std::string ServerMessage(const std::string& body);

// The API key, and its removal from any text that leaves a client: a server may echo the key
// back in an error message or an answer.
class Secret {
 public:
  explicit Secret(std::string key) : key_(std::move(key)) {}
  bool empty() const { return key_.empty(); }
  const std::string& value() const { return key_; }
  // `text` with every occurrence of the key replaced by "[api key]"
  std::string Hide(std::string text) const;

 private:
  std::string key_;
};

// A base URL in parts: httplib's client takes only scheme://host:port and is sent the path with
// each request, so the path of a base URL such as http://host:8080/v1 is split off.
struct Endpoint {
  std::string scheme;  // http | https
  std::string host;    // a name or an address, IPv6 without brackets
  int port = 0;
  std::string path;  // the base path without a trailing slash, e.g. "/v1"

  std::string Authority() const;  // "host:port", "[::1]:port"
  std::string Origin() const;     // "scheme://host:port"
};

// parses a base URL; errors name `flag` ("--llm-url") and quote the URL with the key hidden
Endpoint ParseEndpoint(const std::string& url, const std::string& flag, const Secret& secret);

// A request that failed; `what()` is the reason without a prefix ("HTTP 404: not found",
// "timeout after 60 s waiting for the answer of 127.0.0.1:8080"), never holding the key.
class RequestFailure : public Error {
 public:
  using Error::Error;
};

struct ClientOptions {
  std::string url;      // the base URL
  std::string api_key;  // sent as a bearer token when not empty
  double timeout_seconds = 60;
  int max_retries = 4;  // on 429 and 5xx
  int concurrency = 4;  // requests in flight at once, over every thread sharing the client
  // how errors name things: the URL's flag and the client ("llm", "asr")
  std::string url_flag = "--llm-url";
  std::string what = "llm";
};

// one HTTP reply of the server
struct Reply {
  int status = 0;
  std::string body;
  std::optional<double> retry_after;  // seconds, when the server named them
};

// Admits at most `limit` requests in flight over all threads, and none before a time a server's
// Retry-After named: the workers of a bench then honour a rate limit as one client.
class RequestGate {
 public:
  using Clock = std::chrono::steady_clock;
  explicit RequestGate(int limit) : limit_(limit) {}

  // a place in flight, held from construction to destruction
  class Slot {
   public:
    explicit Slot(RequestGate& gate) : gate_(gate) { gate_.Enter(); }
    ~Slot() { gate_.Leave(); }
    Slot(const Slot&) = delete;
    Slot& operator=(const Slot&) = delete;

   private:
    RequestGate& gate_;
  };

  // no request starts before `time`
  void HoldUntil(Clock::time_point time);

 private:
  void Enter();
  void Leave();

  const int limit_;
  std::mutex mutex_;
  std::condition_variable changed_;
  int in_flight_ = 0;
  Clock::time_point not_before_;
};

class Client {
 public:
  // throws InputError for a malformed URL or limits out of range
  explicit Client(const ClientOptions& options);

  // POSTs `body` to the base path + `path` and returns the 2xx reply; retries as above; throws
  // RequestFailure for any other outcome. Thread-safe.
  Reply Post(const std::string& path, const std::string& body, const std::string& content_type);

  // `text` with the key hidden: for every text taken from a reply
  std::string Hide(std::string text) const { return secret_.Hide(std::move(text)); }
  const Endpoint& endpoint() const { return endpoint_; }

 private:
  Reply PostOnce(const std::string& path, const std::string& body, const std::string& content_type);
  RequestFailure Failure(const std::string& reason) const;
  RequestFailure TransportFailure(int error, double elapsed) const;
  std::string KeyRefusal() const;
  void WaitBeforeRetry(const Reply& reply, int attempt);

  const ClientOptions options_;
  const Secret secret_;
  const Endpoint endpoint_;
  RequestGate gate_;
};

}  // namespace i2a::http
