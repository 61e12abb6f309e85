// The `openai` program writer: a client of any OpenAI-compatible chat-completions server (hosted
// APIs, llama.cpp's server, vLLM, Ollama). It POSTs the request's chat body to
// `{url}/chat/completions` and takes the program from the answer's content.
//
// It retries 429 and 5xx replies with exponential backoff, honouring Retry-After (and holding
// back every thread that shares the writer until then), and fails at once on a refused API key,
// a timeout or a connection that cannot be made; every failure is one `llm: ...` line that never
// holds the API key. `concurrency` bounds the requests in flight over all threads. These HTTP
// rules are core/http_client.h's, shared with the transcription client.
//
//   llm::WriterOptions o{.name = "openai", .url = "http://127.0.0.1:8080/v1", .model = "qwen"};
//   std::unique_ptr<llm::ProgramWriter> writer = llm::MakeOpenAiWriter(o);  // InputError: no url
//   llm::Answer a = writer->Write(request);  // WriteFailure("llm: timeout after 60 s ...")
#pragma once

#include <memory>

#include "i2a/llm/writer.h"

namespace i2a::llm {

// the writer for `options` (url, api_key, model, timeout_seconds, max_retries, concurrency); a
// request without a model is sent with `options.model`. Throws InputError for a missing or
// malformed url, a missing model or limits out of range.
std::unique_ptr<ProgramWriter> MakeOpenAiWriter(const WriterOptions& options);

}  // namespace i2a::llm
