// Program writers: what turns a prompt into a program. One interface, several backends picked
// by name (`MakeWriter`): `offline` (deterministic, built in, not a language model), `openai`
// (any OpenAI-compatible chat-completions server), `replay` (answers recorded in a JSONL file),
// and a cache decorator that records every live answer (`--llm-cache FILE`).
//
// A writer sees only what a language model would be sent: the chat messages (the prompt, then
// each earlier answer and the feedback it got) and the same facts in structured form for
// writers that are not chat models (the instruction, the number of clicks, the last error).
// Nothing of the task's spec, its object roles or its goals reaches it.
//
//   llm::WriterOptions w{.name = "openai", .url = "http://127.0.0.1:8000/v1", .model = "m"};
//   std::unique_ptr<llm::ProgramWriter> writer = llm::MakeWriter(w);
//   llm::Answer a = writer->Write(request);   // throws llm::WriteFailure ("llm: timeout")
//   a.program                                 // the code taken from the answer
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "i2a/core/error.h"
#include "i2a/core/json.h"

namespace i2a::llm {

struct Message {
  std::string role;  // "system" | "user" | "assistant"
  std::string content;
};

// one request to a writer
struct Request {
  // the chat so far: the prompt as a user message, then each earlier answer and its feedback
  std::vector<Message> messages;
  std::string model;  // empty for writers without models
  double temperature = 0;
  int max_tokens = 1024;
  // the sampling seed sent to the server (servers that honour it sample reproducibly); one
  // per episode, so that episodes never share one sample through the cache, as the original's
  // cache by instruction text made them do. Negative: none sent.
  int64_t seed = -1;
  // the same facts in structured form (a chat model reads them from the messages)
  std::string instruction;  // the instruction as the prompt states it
  int clicks = 0;           // pointing mode: how many points the user clicked, in order
  int attempt = 1;          // 1 for the first request of an episode
  std::string last_error;   // the feedback of the previous attempt; empty on attempt 1

  // the model, messages and parameters as the chat-completions body sends them (what a
  // replay key is made from)
  Json ChatBody() const;
};

struct Usage {
  int prompt_tokens = 0;
  int completion_tokens = 0;
};

struct Answer {
  std::string text;     // the whole answer
  std::string program;  // the code taken from it; empty when the writer declines
  // why the writer wrote no program on purpose ("planner: the instruction cancels the task:
  // ..."); the episode then ends without action and the record says this
  std::string declined;
  Usage usage;
};

// A writer that could not answer. `what()` is the record's failure reason: "llm: timeout",
// "llm: HTTP 401: the server refused the API key", "planner: cannot read instruction: ...".
class WriteFailure : public Error {
 public:
  using Error::Error;
};

class ProgramWriter {
 public:
  virtual ~ProgramWriter() = default;
  // the planner name records carry ("offline", "openai", "replay")
  virtual std::string name() const = 0;
  // answers one request; thread-safe (bench workers share one writer)
  virtual Answer Write(const Request& request) = 0;
};

struct WriterOptions {
  std::string name = "offline";  // offline | openai | replay
  // openai
  std::string url = {};      // base URL, e.g. http://127.0.0.1:8000/v1 ("/chat/completions" added)
  std::string api_key = {};  // never logged, traced, recorded or put in an error message
  std::string model = {};
  double temperature = 0;
  int max_tokens = 1024;
  double timeout_seconds = 60;
  int max_retries = 4;  // on 429 and 5xx, with backoff honouring Retry-After
  int concurrency = 4;  // requests in flight at once, over every thread that shares the writer
  // replay: the JSONL file of recorded answers; cache: where live answers are appended
  std::string replay_file = {};
  std::string cache_file = {};
};

// the writer of that name (with the cache decorator when `cache_file` is set); throws
// InputError for an unknown name or options that do not fit it
std::unique_ptr<ProgramWriter> MakeWriter(const WriterOptions& options);
// the writer names MakeWriter accepts
std::vector<std::string> WriterNames();

// the code of an answer: the first fenced block (```python ... ``` or ``` ... ```), else
// everything from the first line that starts with `def`, `import` or `from`; empty when neither
std::string ExtractCode(const std::string& answer);

// the key under which an answer to `request` is recorded and replayed: a hex SHA-256 of the
// chat body (model, messages, parameters)
std::string RequestKey(const Request& request);

}  // namespace i2a::llm
