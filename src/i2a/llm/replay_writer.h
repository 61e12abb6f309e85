// Recorded answers. The `replay` writer answers from a JSONL file and never makes a live call;
// the caching writer wraps a live writer and appends each of its answers to such a file at once,
// so any run can be replayed exactly (`--planner replay --replay FILE` on the cache) and a rerun
// never pays for an answer twice (`--llm-cache FILE`).
//
// A record is one line, keyed by RequestKey (the chat body: model, messages, parameters); the
// messages are there for people reading the file:
//   {"key": "3f9a...", "model": "qwen", "messages": [{"role": "user", "content": "..."}],
//    "answer": {"text": "...", "usage": {"prompt_tokens": 812, "completion_tokens": 95}}}
// The program of a recorded answer is ExtractCode(text), as for a live one. A last line without
// its newline that does not parse was cut by a killed run: it is skipped (and the caching writer
// cuts it off before appending).
//
//   auto live = llm::MakeCachingWriter(llm::MakeOpenAiWriter(o), "runs/answers.jsonl");
//   llm::Answer a = live->Write(request);  // asks the server once, then answers from the file
//   auto again = llm::MakeReplayWriter({.name = "replay", .replay_file = "runs/answers.jsonl"});
//   again->Write(request);  // a request of model "" is answered as one of the recorded model
#pragma once

#include <memory>
#include <string>

#include "i2a/llm/writer.h"

namespace i2a::llm {

// the writer answering from `options.replay_file`, loaded once; throws InputError for a missing
// or unreadable file and for a malformed line (naming the file and the line). The file knows the
// model its answers came from: a request that names no model (no --model) is answered as one
// for that model, and `options.model`, when given, must be one the file holds (InputError naming
// the recorded model otherwise; and when a file of several models is given no --model). A
// request the file has no answer for is a WriteFailure.
std::unique_ptr<ProgramWriter> MakeReplayWriter(const WriterOptions& options);

// `inner` behind a cache in `cache_file` (made with its folders when missing): a request whose
// key the file holds is answered from it; any other is asked of `inner` and its answer appended
// and flushed as one line before it is returned. Failures are not cached. name() is the inner's.
std::unique_ptr<ProgramWriter> MakeCachingWriter(std::unique_ptr<ProgramWriter> inner,
                                                 const std::string& cache_file);

}  // namespace i2a::llm
