// A fake OpenAI chat-completions server for tests: core/fake_http_server.h's server, and the
// body of a chat-completions reply holding one answer.
//
//   llm::FakeChatServer server;
//   server.Push({.body = llm::ChatReply("```python\ndef main():\n    pass\n```", 120, 30)});
//   server.Push({.status = 429, .body = "slow down", .headers = {{"Retry-After", "1"}}});
//   llm::WriterOptions o{.name = "openai", .url = server.url(), .model = "m"};
//   ...
//   server.received()[0].body  // the chat body the writer sent
#pragma once

#include <string>

#include "i2a/core/fake_http_server.h"
#include "i2a/core/json.h"

namespace i2a::llm {

using FakeChatServer = FakeHttpServer;
using ReceivedRequest = i2a::ReceivedRequest;
using ScriptedReply = i2a::ScriptedReply;

// the body of a chat-completions reply holding one answer
inline std::string ChatReply(const std::string& content, int prompt_tokens = 0,
                             int completion_tokens = 0) {
  Json reply = {{"id", "chatcmpl-fake"}, {"object", "chat.completion"}};
  reply["choices"] = Json::array({{{"index", 0},
                                   {"message", {{"role", "assistant"}, {"content", content}}},
                                   {"finish_reason", "stop"}}});
  reply["usage"] = {{"prompt_tokens", prompt_tokens},
                    {"completion_tokens", completion_tokens},
                    {"total_tokens", prompt_tokens + completion_tokens}};
  return reply.dump();
}

}  // namespace i2a::llm
