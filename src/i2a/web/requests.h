// The API's requests as the server reads them (docs/api.md): the JSON body, the session it
// names and the episode it asks for, each checked with an error that names the field and what
// was wrong with it, and the HTTP status that goes with it (HttpError). Nothing here needs more
// than the body, so that a fuzzer (requests_fuzz.cc) drives it alone.
//
//   Json body = web::ParseBody(req.body);        // 400: "the request body: invalid JSON at ..."
//   web::EpisodeFields e = web::ReadEpisode(body, limits);   // 400 or 413 naming the field
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "i2a/core/error.h"
#include "i2a/core/json.h"
#include "i2a/perception/frame.h"

namespace i2a::web {

// an error the API answers with its status and {"error": message}
class HttpError : public InputError {
 public:
  HttpError(int status, const std::string& message) : InputError(message), status_(status) {}
  int status() const { return status_; }

 private:
  int status_;
};

// what one session and one request may use
struct Limits {
  size_t max_body_bytes = 256 * 1024;    // a request body
  size_t max_program_bytes = 64 * 1024;  // a program sent to run
  int max_sessions = 8;                  // sessions at once
  double idle_seconds = 30 * 60;  // a session not heard from this long ends (not while it runs)
};

// the largest seed a request may ask for
constexpr uint64_t kMaxSeed = 2147483647;
// the deepest nesting of arrays and objects a body may have (the API's bodies need 3)
constexpr int kMaxBodyDepth = 16;

// the body as a JSON object; HttpError 400 when it is not one: not UTF-8 text, not JSON, nested
// deeper than kMaxBodyDepth, a key twice in one object, a number too large for a double
Json ParseBody(const std::string& body);

// the string field `name` of `body`; HttpError 400 when it is missing or not a string
std::string StringField(const Json& body, const std::string& name);

// what an episode body asks for (docs/api.md), before the server's defaults fill the rest
struct EpisodeFields {
  std::string task;
  std::string level = "L1";
  uint64_t seed = 0;
  std::string modality = "multi";
  std::string instruction;  // empty: the task's own
  std::vector<perception::Point> clicks;
  std::string program;  // empty: the writer writes one
};

// the episode `body` asks for; HttpError 400 (413 for a program over
// `limits.max_program_bytes`) naming the field that is wrong: missing, of the wrong type, an
// integer out of range, text holding control characters (a NUL). Whether the task and level
// exist is checked where the episode is made (InputError).
EpisodeFields ReadEpisode(const Json& body, const Limits& limits);

}  // namespace i2a::web
