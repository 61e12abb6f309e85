#include "i2a/agent/spoken_instruction.h"

#include <algorithm>
#include <filesystem>

#include "i2a/assets/catalogue.h"
#include "i2a/assets/texture.h"
#include "i2a/llm/instruction.h"

namespace i2a::agent {

namespace {

// prepositions the reader takes but people seldom say, which the recogniser then hears in
// place of "into": with them in the grammar, "atop" was heard for "into" in most of the
// synthesised instructions of spoken_episode_test.cc
const char* const kUnspokenPrepositions[] = {"atop", "within", "over"};

std::vector<std::string> SpokenPrepositions(const std::vector<std::string>& all) {
  std::vector<std::string> out;
  for (const std::string& p : all) {
    if (std::find(std::begin(kUnspokenPrepositions), std::end(kUnspokenPrepositions), p) ==
        std::end(kUnspokenPrepositions)) {
      out.push_back(p);
    }
  }
  return out;
}

}  // namespace

speech::Vocabulary InstructionVocabulary() {
  const llm::ReaderWords& words = llm::InstructionWords();
  return {.shapes = assets::KindNames(),
          .textures = assets::TextureNames(),
          .put_verbs = words.put_verbs,
          .rotate_verbs = words.rotate_verbs,
          .prepositions = SpokenPrepositions(words.prepositions)};
}

std::shared_ptr<speech::Recogniser> MakeEpisodeRecogniser(speech::RecogniserOptions options) {
  if (options.name == "offline" && !options.dictation && options.vocabulary.shapes.empty()) {
    options.vocabulary = InstructionVocabulary();
  }
  return speech::MakeRecogniser(options);
}

std::string RecordingPath(const std::string& dir, const std::string& task, const std::string& level,
                          uint64_t seed) {
  return (std::filesystem::path(dir) / (task + "_" + level + "_" + std::to_string(seed) + ".wav"))
      .string();
}

}  // namespace i2a::agent
