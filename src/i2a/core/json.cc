#include "i2a/core/json.h"

#include "i2a/core/error.h"

namespace i2a {

Json ParseJson(std::string_view text, const std::string& source) {
  try {
    return Json::parse(text.begin(), text.end());
  } catch (const Json::parse_error& e) {
    throw InputError(source + ": invalid JSON at byte " + std::to_string(e.byte) + ": " +
                     e.what());
  }
}

}  // namespace i2a
