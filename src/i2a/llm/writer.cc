#include "i2a/llm/writer.h"

#include <openssl/evp.h>

#include <cstdio>
#include <sstream>

namespace i2a::llm {
namespace {

bool StartsWith(const std::string& line, const char* prefix) { return line.rfind(prefix, 0) == 0; }

// the first ``` fenced block, its language tag dropped; nullopt when there is none
std::optional<std::string> FencedBlock(const std::string& answer) {
  size_t open = answer.find("```");
  if (open == std::string::npos) return std::nullopt;
  size_t body = answer.find('\n', open);
  if (body == std::string::npos) return std::nullopt;
  size_t close = answer.find("```", body + 1);
  // an unclosed fence (the answer was cut at max_tokens) holds code to its end
  std::string code =
      answer.substr(body + 1, close == std::string::npos ? std::string::npos : close - body - 1);
  return code;
}

}  // namespace

Json Request::ChatBody() const {
  Json body;
  body["model"] = model;
  body["messages"] = Json::array();
  for (const Message& m : messages)
    body["messages"].push_back({{"role", m.role}, {"content", m.content}});
  body["temperature"] = temperature;
  body["max_tokens"] = max_tokens;
  if (seed >= 0) body["seed"] = seed;
  return body;
}

std::string ExtractCode(const std::string& answer) {
  if (std::optional<std::string> block = FencedBlock(answer)) return *block;
  std::istringstream in(answer);
  std::string line, code;
  bool started = false;
  while (std::getline(in, line)) {
    if (!started &&
        (StartsWith(line, "def ") || StartsWith(line, "import ") || StartsWith(line, "from "))) {
      started = true;
    }
    if (started) code += line + "\n";
  }
  return code;
}

std::string RequestKey(const Request& request) {
  std::string body = request.ChatBody().dump();
  unsigned char digest[EVP_MAX_MD_SIZE];
  unsigned int size = 0;
  EVP_Digest(body.data(), body.size(), digest, &size, EVP_sha256(), nullptr);
  std::string hex;
  char buf[3];
  for (unsigned int i = 0; i < size; ++i) {
    std::snprintf(buf, sizeof buf, "%02x", digest[i]);
    hex += buf;
  }
  return hex;
}

}  // namespace i2a::llm
