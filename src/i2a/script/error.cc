#include "i2a/script/error.h"

#include <utility>

namespace i2a::script {
namespace {

std::string Format(const std::string& type, const std::string& message, int line) {
  std::string text = line > 0 ? "line " + std::to_string(line) + ": " + type : type;
  if (!message.empty()) text += ": " + message;
  return text;
}

}  // namespace

ScriptError::ScriptError(std::string type, std::string message, int line)
    : type_(std::move(type)), message_(std::move(message)), line_(line) {
  text_ = Format(type_, message_, line_);
}

void ScriptError::set_line(int line) {
  line_ = line;
  text_ = Format(type_, message_, line_);
}

bool ScriptError::catchable() const {
  return type_ != "ResourceError" && type_ != "SandboxError" && type_ != "Halt";
}

ScriptError ResourceError(const std::string& message) {
  return ScriptError("ResourceError", message);
}

ScriptError Halt(const std::string& reason) { return ScriptError("Halt", reason); }

}  // namespace i2a::script
