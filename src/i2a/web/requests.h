// The API's requests as the server reads them (docs/api.md): the JSON body, the session it
// names and the episode it asks for, each checked with an error that names the field and what
// was wrong with it, and the HTTP status that goes with it (HttpError).
//
//   Json body = web::ParseBody(req.body);                  // 400: "the body is not JSON: ..."
//   agent::EpisodeOptions o = web::EpisodeRequest(body, defaults, limits);
#pragma once

#include <cstdint>
#include <string>

#include "i2a/agent/episode_runner.h"
#include "i2a/core/error.h"
#include "i2a/core/json.h"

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

// the body as a JSON object; HttpError 400 when it is not one
Json ParseBody(const std::string& body);

// the string field `name` of `body`; HttpError 400 when it is missing or not a string
std::string StringField(const Json& body, const std::string& name);

// the episode `body` asks for: `defaults` (the server's planner, writer, perception) with its
// "task", "level", "seed", "modality", "instruction", "clicks" and "program"; HttpError 400
// (413 for a program over `limits.max_program_bytes`) naming the field that is wrong. Whether
// the task and level exist is checked where the episode is made (InputError).
agent::EpisodeOptions EpisodeRequest(const Json& body, const agent::EpisodeOptions& defaults,
                                     const Limits& limits);

}  // namespace i2a::web
