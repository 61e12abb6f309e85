// JSON for results, configs and HTTP: nlohmann::json under a project name, plus parsing that
// turns malformed input into an InputError naming the source and the position.
//
//   i2a::Json j = i2a::ParseJson(text, "results.jsonl line 3");
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace i2a {

// insertion-ordered, so records keep the field order of the contract
using Json = nlohmann::ordered_json;

// parses `text`; `source` names where it came from in the error message
Json ParseJson(std::string_view text, const std::string& source);

}  // namespace i2a
