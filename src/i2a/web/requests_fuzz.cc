// libFuzzer target: arbitrary bytes as the body of an API request, read as the server reads it
// (web/requests.h): parsed, its session and its episode fields checked. Every input must end
// as a value or as an HttpError with a 4xx status and a message fit for a JSON answer (UTF-8);
// any other exception, crash or sanitizer report is a bug.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "i2a/web/requests.h"

namespace {

using i2a::Json;
using i2a::web::HttpError;

// an error the server would answer: a 4xx, and a message the answer's JSON holds as it is
void CheckRefusal(const HttpError& e) {
  if (e.status() < 400 || e.status() > 499) std::abort();
  // throws (an uncaught exception, reported) when the message is not UTF-8
  (void)Json{{"error", e.what()}}.dump();
}

// a body that parsed prints and parses back to itself
void CheckRoundTrip(const Json& body) {
  if (i2a::web::ParseBody(body.dump()) != body) std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  static const i2a::web::Limits limits = {.max_program_bytes = 512};
  std::string text(reinterpret_cast<const char*>(data), size);
  try {
    Json body = i2a::web::ParseBody(text);
    CheckRoundTrip(body);
    if (body.contains("session")) i2a::web::StringField(body, "session");
    i2a::web::EpisodeFields e = i2a::web::ReadEpisode(body, limits);
    if (e.seed > i2a::web::kMaxSeed || e.program.size() > limits.max_program_bytes) std::abort();
  } catch (const HttpError& e) {
    CheckRefusal(e);
  }
  return 0;
}
