#include "i2a/speech/recogniser.h"

#include "i2a/speech/openai_transcriber.h"
#include "i2a/speech/pocketsphinx_recogniser.h"

namespace i2a::speech {

std::unique_ptr<Recogniser> MakeRecogniser(const RecogniserOptions& options) {
  if (options.name == "offline") return MakePocketSphinxRecogniser(options);
  if (options.name == "openai") return MakeOpenAiTranscriber(options);
  throw InputError("unknown speech recogniser '" + options.name + "'; accepted: offline, openai");
}

}  // namespace i2a::speech
