#include "i2a/core/http_client.h"

#include <httplib.h>
#include <netdb.h>
#include <sys/socket.h>
#include <sys/time.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <system_error>
#include <thread>

#include "i2a/core/json.h"

namespace i2a::http {
namespace {

using Clock = RequestGate::Clock;

// a longer Retry-After is cut to this: a bench should rather fail a request than hang for hours
constexpr double kMaxRetryAfterSeconds = 60;
// the backoff without Retry-After: 0.5 s, 1 s, 2 s, ... at most 30 s
constexpr double kFirstBackoffSeconds = 0.5;
constexpr double kMaxBackoffSeconds = 30;
std::chrono::microseconds Microseconds(double seconds) {
  return std::chrono::microseconds(std::llround(seconds * 1e6));
}

double SecondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// `text` with U+FFFD for bytes that are not UTF-8
std::string ValidUtf8(const std::string& text) {
  return Json::parse(Json(text).dump(-1, ' ', false, Json::error_handler_t::replace))
      .get<std::string>();
}

int ParsePort(const std::string& text, const std::string& url, const std::string& flag) {
  bool digits =
      !text.empty() && text.size() <= 5 &&
      std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c); });
  int port = digits ? std::stoi(text) : 0;
  if (port < 1 || port > 65535) {
    throw InputError(flag + " has a port that is not 1 to 65535: '" + url + "'");
  }
  return port;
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

void CheckLimits(const ClientOptions& o) {
  if (!(o.timeout_seconds > 0)) {
    throw InputError("the " + o.what + " timeout must be more than 0 s, got " +
                     FormatSeconds(o.timeout_seconds));
  }
  if (o.max_retries < 0) {
    throw InputError("the " + o.what + " retries must be 0 or more, got " +
                     std::to_string(o.max_retries));
  }
  if (o.concurrency < 1) {
    throw InputError("the " + o.what + " requests in flight must be 1 or more, got " +
                     std::to_string(o.concurrency));
  }
}

}  // namespace

std::string FormatSeconds(double seconds) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", seconds);
  return text;
}

bool IsBlank(const std::string& text) {
  return std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isspace(c); });
}

std::string OneLine(const std::string& text, const char* if_empty, size_t max_chars) {
  std::string line;
  for (unsigned char c : text) {
    if (!std::isspace(c)) {
      line += static_cast<char>(c);
    } else if (!line.empty() && line.back() != ' ') {
      line += ' ';
    }
  }
  if (!line.empty() && line.back() == ' ') line.pop_back();
  if (line.size() > max_chars) {
    size_t cut = max_chars;
    while (cut > 0 && (static_cast<unsigned char>(line[cut]) & 0xC0) == 0x80) --cut;
    line = line.substr(0, cut) + "...";
  }
  return line.empty() ? if_empty : ValidUtf8(line);
}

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

std::string Secret::Hide(std::string text) const {
  static const std::string kMask = "[api key]";
  if (key_.empty()) return text;
  for (size_t at = text.find(key_); at != std::string::npos;
       at = text.find(key_, at + kMask.size())) {
    text.replace(at, key_.size(), kMask);
  }
  return text;
}

std::string Endpoint::Authority() const {
  bool ipv6 = host.find(':') != std::string::npos;
  return (ipv6 ? "[" + host + "]" : host) + ":" + std::to_string(port);
}

std::string Endpoint::Origin() const { return scheme + "://" + Authority(); }

Endpoint ParseEndpoint(const std::string& raw_url, const std::string& flag, const Secret& secret) {
  const std::string url = secret.Hide(raw_url);
  Endpoint e;
  size_t scheme_end = raw_url.find("://");
  if (scheme_end != std::string::npos) e.scheme = raw_url.substr(0, scheme_end);
  std::transform(e.scheme.begin(), e.scheme.end(), e.scheme.begin(),
                 [](unsigned char c) { return std::tolower(c); });
  if (e.scheme != "http" && e.scheme != "https") {
    throw InputError(flag + " must start with http:// or https://, got '" + url + "'");
  }
  std::string rest = raw_url.substr(scheme_end + 3);
  size_t slash = rest.find('/');
  std::string authority = rest.substr(0, slash);
  if (slash != std::string::npos) e.path = rest.substr(slash);
  while (!e.path.empty() && e.path.back() == '/') e.path.pop_back();
  if (authority.find('@') != std::string::npos) {
    throw InputError(flag + " must not hold a user or password, got '" + url +
                     "' (the API key comes from OPENAI_API_KEY)");
  }
  // a colon after the last ']' separates the port (an IPv6 address holds colons of its own)
  size_t bracket = authority.rfind(']');
  size_t colon = authority.rfind(':');
  bool has_port = colon != std::string::npos && (bracket == std::string::npos || colon > bracket);
  e.host = has_port ? authority.substr(0, colon) : authority;
  e.port = has_port ? ParsePort(authority.substr(colon + 1), url, flag)
                    : (e.scheme == "https" ? 443 : 80);
  if (e.host.size() >= 2 && e.host.front() == '[' && e.host.back() == ']') {
    e.host = e.host.substr(1, e.host.size() - 2);
  }
  if (e.host.empty()) throw InputError(flag + " has no host: '" + url + "'");
  return e;
}

void RequestGate::HoldUntil(Clock::time_point time) {
  std::lock_guard lock(mutex_);
  not_before_ = std::max(not_before_, time);
}

void RequestGate::Enter() {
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

void RequestGate::Leave() {
  {
    std::lock_guard lock(mutex_);
    --in_flight_;
  }
  // every waiter: some wait for a place, others for the hold to pass
  changed_.notify_all();
}

Client::Client(const ClientOptions& options)
    : options_(options),
      secret_(options.api_key),
      endpoint_(ParseEndpoint(options.url, options.url_flag, secret_)),
      gate_(std::max(options.concurrency, 1)) {
  CheckLimits(options_);
}

Reply Client::Post(const std::string& path, const std::string& body,
                   const std::string& content_type) {
  for (int attempt = 1;; ++attempt) {
    Reply reply = PostOnce(path, body, content_type);
    if (reply.status >= 200 && reply.status <= 299) return reply;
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

// every failure passes here, so none can carry the key
RequestFailure Client::Failure(const std::string& reason) const {
  return RequestFailure(secret_.Hide(reason));
}

std::string Client::KeyRefusal() const {
  return secret_.empty() ? "the server wants an API key (set OPENAI_API_KEY)"
                         : "the server refused the API key";
}

// one POST, within the gate
Reply Client::PostOnce(const std::string& path, const std::string& body,
                       const std::string& content_type) {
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
  httplib::Result result = client.Post(endpoint_.path + path, headers, body, content_type);
  if (!result) throw TransportFailure(static_cast<int>(result.error()), SecondsSince(start));
  return {result->status, result->body, RetryAfterSeconds(result->get_header_value("Retry-After"))};
}

RequestFailure Client::TransportFailure(int code, double elapsed) const {
  const std::string where = endpoint_.Authority();
  const std::string timeout = "timeout after " + FormatSeconds(options_.timeout_seconds) + " s";
  // httplib reports a read or a write that ran out of time as a plain read or write error
  const bool out_of_time = elapsed >= 0.95 * options_.timeout_seconds;
  const auto error = static_cast<httplib::Error>(code);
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

// a server's Retry-After holds back every thread that shares the client (the next Post of each
// waits at the gate); without one, only this request backs off
void Client::WaitBeforeRetry(const Reply& reply, int attempt) {
  if (reply.retry_after) {
    gate_.HoldUntil(Clock::now() + Microseconds(*reply.retry_after));
    return;
  }
  double backoff = kFirstBackoffSeconds * std::pow(2.0, attempt - 1);
  std::this_thread::sleep_for(Microseconds(std::min(backoff, kMaxBackoffSeconds)));
}

}  // namespace i2a::http
