#include "i2a/llm/openai_writer.h"

#include <httplib.h>
#include <netdb.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <optional>
#include <system_error>
#include <thread>

namespace i2a::llm {
namespace {

using Clock = std::chrono::steady_clock;

// a longer Retry-After is cut to this: a bench should rather fail a request than hang for hours
constexpr double kMaxRetryAfterSeconds = 60;
// the backoff without Retry-After: 0.5 s, 1 s, 2 s, ... at most 30 s
constexpr double kFirstBackoffSeconds = 0.5;
constexpr double kMaxBackoffSeconds = 30;
// a server's message or an answer quoted in a failure reason is cut to this many characters
constexpr size_t kMaxQuoteChars = 200;

std::chrono::microseconds Microseconds(double seconds) {
  return std::chrono::microseconds(std::llround(seconds * 1e6));
}

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// "0.5", "60": seconds as a person writes them
std::string FormatSeconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", seconds);
  return text;
}

bool IsBlank(const std::string& text) {
  return std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isspace(c); });
}

// `text` with U+FFFD for bytes that are not UTF-8: a failure reason ends up in JSON records
std::string ValidUtf8(const std::string& text) {
  return Json::parse(Json(text).dump(-1, ' ', false, Json::error_handler_t::replace))
      .get<std::string>();
}

// `text` on one line with its whitespace runs collapsed, cut to kMaxQuoteChars (between
// characters) and valid UTF-8; `if_empty` when nothing is left
std::string OneLine(const std::string& text, const char* if_empty = "(empty)") {
  std::string line;
  for (unsigned char c : text) {
    if (!std::isspace(c)) {
      line += static_cast<char>(c);
    } else if (!line.empty() && line.back() != ' ') {
      line += ' ';
    }
  }
  if (!line.empty() && line.back() == ' ') line.pop_back();
  if (line.size() > kMaxQuoteChars) {
    size_t cut = kMaxQuoteChars;
    while (cut > 0 && (static_cast<unsigned char>(line[cut]) & 0xC0) == 0x80) --cut;
    line = line.substr(0, cut) + "...";
  }
  return line.empty() ? if_empty : ValidUtf8(line);
}

// The API key, and its removal from any text that leaves the writer: a server may echo the key
// back in an error message or an answer.
class Secret {
 public:
  explicit Secret(std::string key) : key_(std::move(key)) {}
  bool empty() const { return key_.empty(); }
  const std::string& value() const { return key_; }

  std::string Hide(std::string text) const {
    static const std::string kMask = "[api key]";
    if (key_.empty()) return text;
    for (size_t at = text.find(key_); at != std::string::npos;
         at = text.find(key_, at + kMask.size())) {
      text.replace(at, key_.size(), kMask);
    }
    return text;
  }

 private:
  std::string key_;
};

// The base URL in parts: httplib's client takes only scheme://host:port and is sent the path
// with each request, so the path of a base URL such as http://host:8080/v1 is split off here.
struct Endpoint {
  std::string scheme;  // http | https
  std::string host;    // a name or an address, IPv6 without brackets
  int port = 0;
  std::string path;  // the base path without a trailing slash, e.g. "/v1"

  std::string Authority() const {
    bool ipv6 = host.find(':') != std::string::npos;
    return (ipv6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
  }
  std::string Origin() const { return scheme + "://" + Authority(); }
};

int ParsePort(const std::string& text, const std::string& url) {
  bool digits =
      !text.empty() && text.size() <= 5 &&
      std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
  int port = digits ? std::stoi(text) : 0;
  if (port < 1 || port > 65535) {
    throw InputError("--llm-url has a port that is not 1 to 65535: '" + url + "'");
  }
  return port;
}

// parses a base URL such as http://127.0.0.1:8080/v1 or https://api.openai.com/v1; `url` is
// quoted in errors only with the key hidden
Endpoint ParseEndpoint(const std::string& raw_url, const Secret& secret) {
  const std::string url = secret.Hide(raw_url);
  Endpoint e;
  size_t scheme_end = raw_url.find("://");
  if (scheme_end != std::string::npos) e.scheme = raw_url.substr(0, scheme_end);
  std::transform(e.scheme.begin(), e.scheme.end(), e.scheme.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (e.scheme != "http" && e.scheme != "https") {
    throw InputError("--llm-url must start with http:// or https://, got '" + url + "'");
  }
  std::string rest = raw_url.substr(scheme_end + 3);
  size_t slash = rest.find('/');
  std::string authority = rest.substr(0, slash);
  if (slash != std::string::npos) e.path = rest.substr(slash);
  while (!e.path.empty() && e.path.back() == '/') e.path.pop_back();
  if (authority.find('@') != std::string::npos) {
    throw InputError("--llm-url must not hold a user or password, got '" + url +
                     "' (the API key comes from OPENAI_API_KEY)");
  }
  // a colon after the last ']' separates the port (an IPv6 address holds colons of its own)
  size_t bracket = authority.rfind(']');
  size_t colon = authority.rfind(':');
  bool has_port = colon != std::string::npos && (bracket == std::string::npos || colon > bracket);
  e.host = has_port ? authority.substr(0, colon) : authority;
  e.port =
      has_port ? ParsePort(authority.substr(colon + 1), url) : (e.scheme == "https" ? 443 : 80);
  if (e.host.size() >= 2 && e.host.front() == '[' && e.host.back() == ']') {
    e.host = e.host.substr(1, e.host.size() - 2);
  }
  if (e.host.empty()) throw InputError("--llm-url has no host: '" + url + "'");
  return e;
}

// the errno of one plain connect to `address`, 0 when it connected
int ConnectError(const addrinfo& address, double timeout_seconds) {
  int fd = socket(address.ai_family, address.ai_socktype, address.ai_protocol);
  if (fd < 0) return errno;
  std::chrono::microseconds limit = Microseconds(timeout_seconds);
  timeval wait{.tv_sec = static_cast<time_t>(limit.count() / 1000000),
               .tv_usec = static_cast<suseconds_t>(limit.count() % 1000000)};
  // a blocking connect gives up after the send timeout
  setsockopt(fd, SOL_SOCKET, SO_SNDTIMEO, &wait, sizeof wait);
  int error = connect(fd, address.ai_addr, address.ai_addrlen) == 0 ? 0 : errno;
  close(fd);
  return error;
}

std::string ConnectReason(int error) {
  if (error == 0) return "it failed once, then accepted a second try";
  if (error == EINPROGRESS || error == EAGAIN || error == ETIMEDOUT) return "connection timed out";
  std::string reason = std::system_category().message(error);  // "Connection refused"
  if (!reason.empty()) reason[0] = static_cast<char>(std::tolower(reason[0]));
  return reason;
}

// why nothing could connect to the endpoint, as the system names it: httplib reports every
// failure to connect as one error, but a refused port, an unknown host and an unreachable
// network each want a different fix, so one more plain connect asks the system
std::string ConnectFailure(const Endpoint& e, double timeout_seconds) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  addrinfo* found = nullptr;
  const std::string port = std::to_string(e.port);
  if (int rc = getaddrinfo(e.host.c_str(), port.c_str(), &hints, &found); rc != 0) {
    return "cannot resolve host " + e.host + " (" + gai_strerror(rc) + ")";
  }
  int error = 0;
  for (addrinfo* a = found; a != nullptr; a = a->ai_next) {
    error = ConnectError(*a, timeout_seconds);
    if (error == 0) break;
  }
  freeaddrinfo(found);
  return "cannot connect to " + e.Authority() + " (" + ConnectReason(error) + ")";
}

// Retry-After in seconds (at most kMaxRetryAfterSeconds); nullopt when absent or an HTTP date,
// which then waits the backoff
std::optional<double> RetryAfterSeconds(const std::string& header) {
  if (header.empty()) return std::nullopt;
  char* end = nullptr;
  double seconds = std::strtod(header.c_str(), &end);
  if (!IsBlank(end) || !std::isfinite(seconds) || seconds < 0) return std::nullopt;
  return std::min(seconds, kMaxRetryAfterSeconds);
}

bool Retryable(int status) { return status == 429 || (status >= 500 && status <= 599); }

// the server's own words for a failed request: OpenAI's {"error": {"message": ...}}, else a
// {"error": "..."} or {"message": "..."}, else the body itself, on one line
std::string ServerMessage(const std::string& body) {
  Json reply = Json::parse(body, nullptr, false);
  if (reply.is_object()) {
    const Json& error = reply.contains("error") ? reply["error"] : reply;
    if (error.is_string()) return OneLine(error.get<std::string>(), "(no message)");
    if (error.is_object() && error.contains("message") && error["message"].is_string()) {
      return OneLine(error["message"].get<std::string>(), "(no message)");
    }
  }
  return OneLine(body, "(no message)");
}

std::string StringAt(const Json& json, const char* pointer) {
  Json::json_pointer at(pointer);
  return json.contains(at) && json[at].is_string() ? json[at].get<std::string>() : "";
}

int IntAt(const Json& json, const char* pointer) {
  Json::json_pointer at(pointer);
  return json.contains(at) && json[at].is_number_integer() ? json[at].get<int>() : 0;
}

// Admits at most `limit` requests in flight over all threads, and none before a time a
// server's Retry-After named: the workers of a bench then honour a rate limit as one client.
class RequestGate {
 public:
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
  void HoldUntil(Clock::time_point time) {
    std::lock_guard lock(mutex_);
    not_before_ = std::max(not_before_, time);
  }

 private:
  void Enter() {
    std::unique_lock lock(mutex_);
    for (;;) {
      Clock::time_point not_before = not_before_;
      if (in_flight_ >= limit_) {
        changed_.wait(lock);
      } else if (Clock::now() < not_before) {
        changed_.wait_until(lock, not_before);
      } else {
        break;
      }
    }
    ++in_flight_;
  }

  void Leave() {
    {
      std::lock_guard lock(mutex_);
      --in_flight_;
    }
    // every waiter: some wait for a place, others for the hold to pass
    changed_.notify_all();
  }

  const int limit_;
  std::mutex mutex_;
  std::condition_variable changed_;
  int in_flight_ = 0;
  Clock::time_point not_before_;
};

// one HTTP reply of the server
struct Reply {
  int status = 0;
  std::string body;
  std::optional<double> retry_after;  // seconds, when the server named them
};

class OpenAiWriter : public ProgramWriter {
 public:
  OpenAiWriter(const WriterOptions& options, Endpoint endpoint)
      : options_(options),
        endpoint_(std::move(endpoint)),
        secret_(options.api_key),
        gate_(options.concurrency) {}

  std::string name() const override { return "openai"; }

  Answer Write(const Request& request) override {
    Json chat = request.ChatBody();
    if (request.model.empty()) chat["model"] = options_.model;
    const std::string body = chat.dump();
    for (int attempt = 1;; ++attempt) {
      Reply reply = Post(body);
      if (reply.status >= 200 && reply.status <= 299) return ReadAnswer(reply.body);
      const std::string status = "HTTP " + std::to_string(reply.status);
      // the server's words are left out: they may quote part of the key
      if (reply.status == 401 || reply.status == 403) throw Failure(status + ": " + KeyRefusal());
      if (!Retryable(reply.status)) throw Failure(status + ": " + ServerMessage(reply.body));
      if (attempt > options_.max_retries) {
        throw Failure(status + " after " + std::to_string(attempt) +
                      (attempt == 1 ? " attempt: " : " attempts: ") + ServerMessage(reply.body));
      }
      WaitBeforeRetry(reply, attempt);
    }
  }

 private:
  // every failure passes here, so none can carry the key
  WriteFailure Failure(const std::string& reason) const {
    return WriteFailure(secret_.Hide("llm: " + reason));
  }

  std::string KeyRefusal() const {
    return secret_.empty() ? "the server wants an API key (set OPENAI_API_KEY)"
                           : "the server refused the API key";
  }

  // one POST of the chat body, within the gate
  Reply Post(const std::string& body) {
    RequestGate::Slot slot(gate_);
    // a client per request: httplib serialises the requests of one client
    httplib::Client client(endpoint_.Origin());
    std::chrono::microseconds timeout = Microseconds(options_.timeout_seconds);
    client.set_connection_timeout(timeout);
    client.set_read_timeout(timeout);
    client.set_write_timeout(timeout);
    httplib::Headers headers = {{"Accept", "application/json"}};
    if (!secret_.empty()) headers.emplace("Authorization", "Bearer " + secret_.value());
    Clock::time_point start = Clock::now();
    httplib::Result result =
        client.Post(endpoint_.path + "/chat/completions", headers, body, "application/json");
    if (!result) throw TransportFailure(result.error(), SecondsSince(start));
    return {result->status, result->body,
            RetryAfterSeconds(result->get_header_value("Retry-After"))};
  }

  WriteFailure TransportFailure(httplib::Error error, double elapsed) const {
    const std::string where = endpoint_.Authority();
    const std::string timeout = "timeout after " + FormatSeconds(options_.timeout_seconds) + " s";
    // httplib reports a read or a write that ran out of time as a plain read or write error
    const bool out_of_time = elapsed >= 0.95 * options_.timeout_seconds;
    switch (error) {
      case httplib::Error::ConnectionTimeout:
        return Failure(timeout + " connecting to " + where);
      case httplib::Error::Read:
        return Failure(out_of_time ? timeout + " waiting for the answer of " + where
                                   : where + " closed the connection before answering");
      case httplib::Error::Write:
        return Failure(out_of_time ? timeout + " sending the request to " + where
                                   : "cannot send the request to " + where);
      case httplib::Error::Connection:
        return Failure(ConnectFailure(endpoint_, options_.timeout_seconds));
      case httplib::Error::SSLConnection:
        return Failure("TLS handshake with " + where + " failed (is it an https server?)");
      case httplib::Error::SSLServerVerification:
        return Failure("cannot verify the TLS certificate of " + endpoint_.host);
      case httplib::Error::SSLLoadingCerts:
        return Failure("cannot load the system's CA certificates for https");
      default:
        return Failure("request to " + where + " failed (" + httplib::to_string(error) + ")");
    }
  }

  // a server's Retry-After holds back every thread that shares the writer (the next Post of
  // each waits at the gate); without one, only this request backs off
  void WaitBeforeRetry(const Reply& reply, int attempt) {
    if (reply.retry_after) {
      gate_.HoldUntil(Clock::now() + Microseconds(*reply.retry_after));
      return;
    }
    double backoff = kFirstBackoffSeconds * std::pow(2.0, attempt - 1);
    std::this_thread::sleep_for(Microseconds(std::min(backoff, kMaxBackoffSeconds)));
  }

  Answer ReadAnswer(const std::string& body) const {
    Json reply = Json::parse(body, nullptr, false);
    if (reply.is_discarded()) throw Failure("the server's reply is not JSON: " + OneLine(body));
    static const Json::json_pointer kContent("/choices/0/message/content");
    if (!reply.contains(kContent) || !reply[kContent].is_string()) {
      throw Failure("the server's reply has no choices[0].message.content: " + OneLine(body));
    }
    Answer answer;
    answer.text = secret_.Hide(reply[kContent].get<std::string>());
    if (IsBlank(answer.text)) {
      std::string finish = StringAt(reply, "/choices/0/finish_reason");
      throw Failure("the model's answer is empty" +
                    (finish.empty() ? "" : " (finish_reason: " + finish + ")"));
    }
    answer.program = ExtractCode(answer.text);
    if (IsBlank(answer.program)) {
      throw Failure(
          "the model's answer holds no code (no ``` block, no line starting with def, "
          "import or from): " +
          OneLine(answer.text));
    }
    answer.usage.prompt_tokens = IntAt(reply, "/usage/prompt_tokens");
    answer.usage.completion_tokens = IntAt(reply, "/usage/completion_tokens");
    return answer;
  }

  const WriterOptions options_;
  const Endpoint endpoint_;
  const Secret secret_;
  RequestGate gate_;
};

}  // namespace

std::unique_ptr<ProgramWriter> MakeOpenAiWriter(const WriterOptions& options) {
  if (options.url.empty()) {
    throw InputError(
        "the openai planner needs a server URL: give --llm-url URL or set "
        "OPENAI_BASE_URL (e.g. http://127.0.0.1:8080/v1)");
  }
  Endpoint endpoint = ParseEndpoint(options.url, Secret(options.api_key));
  if (options.model.empty()) {
    throw InputError("the openai planner needs a model name: give --model NAME");
  }
  if (!(options.timeout_seconds > 0)) {
    throw InputError("the llm timeout must be more than 0 s, got " +
                     FormatSeconds(options.timeout_seconds));
  }
  if (options.max_retries < 0) {
    throw InputError("the llm retries must be 0 or more, got " +
                     std::to_string(options.max_retries));
  }
  if (options.concurrency < 1) {
    throw InputError("the llm requests in flight must be 1 or more, got " +
                     std::to_string(options.concurrency));
  }
  return std::make_unique<OpenAiWriter>(options, std::move(endpoint));
}

}  // namespace i2a::llm
