// Speech recognisers: what turns a spoken instruction into its text. One interface, two
// backends picked by name (`MakeRecogniser`):
// - `offline` (the default): PocketSphinx with its US English model, constrained by a grammar
//   of the instructions the robot can carry out (speech/grammar.h) built from a vocabulary, or
//   taking free dictation with the model's general language model (`dictation`), see
//   speech/pocketsphinx_recogniser.h;
// - `openai`: any server with the OpenAI audio transcription endpoint (OpenAI, a whisper.cpp
//   server, ...), see speech/openai_transcriber.h.
//
//   speech::RecogniserOptions o{.vocabulary = vocabulary};
//   std::unique_ptr<speech::Recogniser> asr = speech::MakeRecogniser(o);
//   speech::Transcript t = asr->Transcribe(speech::ReadWav("put.wav"));
//   t.text        // "put the red heart into the green bowl"
//   t.confidence  // 0.93 (none when the server gives none)
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "i2a/core/error.h"
#include "i2a/speech/audio.h"
#include "i2a/speech/grammar.h"

namespace i2a::speech {

struct Transcript {
  std::string text = {};                  // empty when nothing was recognised
  std::optional<double> confidence = {};  // 0 to 1, when the recogniser gives one
  std::string asr = {};                   // the recogniser's name: "offline", "openai"
  double ms = 0;                          // the time it took
};

// A recogniser that could not answer. `what()` is the record's failure reason:
// "asr: HTTP 500 after 5 attempts: ...", "asr: timeout after 60 s ...".
class TranscriptionFailure : public Error {
 public:
  using Error::Error;
};

class Recogniser {
 public:
  virtual ~Recogniser() = default;
  virtual std::string name() const = 0;
  // the text of `audio`; thread-safe (bench workers share one recogniser). Throws
  // TranscriptionFailure when it cannot answer.
  virtual Transcript Transcribe(const Audio& audio) = 0;
};

struct RecogniserOptions {
  std::string name = "offline";  // offline | openai
  // offline: the grammar's vocabulary, or free dictation instead of a grammar
  Vocabulary vocabulary = {};
  bool dictation = false;
  // openai: base URL ("/audio/transcriptions" is added), key, model and the limits of
  // core/http_client.h
  std::string url = {};
  std::string api_key = {};  // never logged, traced, recorded or put in an error message
  std::string model = "whisper-1";
  double timeout_seconds = 60;
  int max_retries = 4;
  int concurrency = 4;
};

// the recogniser of that name; throws InputError for an unknown name or options that do not
// fit it, Error when the offline model is not installed
std::unique_ptr<Recogniser> MakeRecogniser(const RecogniserOptions& options);

}  // namespace i2a::speech
