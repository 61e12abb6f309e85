// The `openai` recogniser: a client of any server with the OpenAI audio transcription endpoint
// (OpenAI itself, a whisper.cpp server, faster-whisper servers, ...).
//
// Each transcription is one `POST {url}/audio/transcriptions`, a multipart form with `file`
// (the audio as a 16 kHz mono 16-bit WAV, which every such server reads), `model` and
// `response_format=json`; the transcript is the reply's `text`. Its confidence is the mean
// token probability when the reply has `logprobs` (OpenAI's gpt-4o transcription models) or
// the mean of exp(avg_logprob) over `segments` (verbose replies), else none.
// Timeouts, retries, the API key and its hiding, and the failures' wording are the chat
// client's (core/http_client.h, docs/llm.md), with `asr:` in front:
// "asr: HTTP 500 after 5 attempts: ...", "asr: timeout after 60 s waiting for the answer of ...".
//
//   speech::RecogniserOptions o{.name = "openai", .url = "http://127.0.0.1:8081/v1"};
//   auto asr = speech::MakeOpenAiTranscriber(o);   // InputError: no URL, a malformed one
//   asr->Transcribe(audio);                        // TranscriptionFailure("asr: ...")
#pragma once

#include <memory>

#include "i2a/speech/recogniser.h"

namespace i2a::speech {

std::unique_ptr<Recogniser> MakeOpenAiTranscriber(const RecogniserOptions& options);

}  // namespace i2a::speech
