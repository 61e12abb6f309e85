#include "i2a/speech/pocketsphinx_recogniser.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <thread>

#include "i2a/speech/espeak.h"

namespace i2a::speech {
namespace {

Vocabulary TestVocabulary() {
  return {.shapes = {"heart", "letter R", "L-shaped block", "bowl", "pan"},
          .textures = {"red", "green", "purple", "red and yellow stripe", "tiger"},
          .put_verbs = {"put", "place"},
          .rotate_verbs = {"rotate", "turn"},
          .prepositions = {"into", "onto"}};
}

TEST(PocketSphinx, RecognisesInstructionsOfItsGrammar) {
  auto asr = MakePocketSphinxRecogniser({.vocabulary = TestVocabulary()});
  EXPECT_EQ(asr->name(), "offline");
  struct Case {
    const char* said;
    const char* heard;
  };
  for (const Case& c :
       {Case{"Put the red and yellow stripe heart into the green bowl.",
             "put the red and yellow stripe heart into the green bowl"},
        Case{"Rotate the purple letter R 120 degrees.",
             "rotate the purple letter r one hundred twenty degrees"},
        Case{"Put the tiger L-shaped block into the red pan then the green pan. Finally restore "
             "it into its original container.",
             "put the tiger l shaped block into the red pan then the green pan finally restore "
             "it into its original container"}}) {
    Transcript t = asr->Transcribe(Speak(c.said, "en-us", 160));
    EXPECT_EQ(t.text, c.heard);
    ASSERT_TRUE(t.confidence.has_value());
    EXPECT_GT(*t.confidence, 0.5) << c.said;
    EXPECT_GT(t.ms, 0);
  }
}

TEST(PocketSphinx, HasLittleConfidenceInSpeechItsGrammarDoesNotHold) {
  auto asr = MakePocketSphinxRecogniser({.vocabulary = TestVocabulary()});
  Transcript t = asr->Transcribe(
      Speak("The weather is nice today, let us go for a walk in the park.", "en-us", 160));
  ASSERT_TRUE(t.confidence.has_value());
  EXPECT_LT(*t.confidence, 0.3) << t.text;
  Transcript silence = asr->Transcribe({std::vector<int16_t>(kSampleRate, 0)});
  EXPECT_EQ(silence.text, "");
  EXPECT_EQ(silence.confidence, 0.0);
}

TEST(PocketSphinx, GivesTheSameTranscriptOnEveryThread) {
  auto asr = MakePocketSphinxRecogniser({.vocabulary = TestVocabulary()});
  Audio audio = Speak("Turn the green heart sixty degrees.", "en-gb", 170);
  std::vector<Transcript> got(3);
  std::vector<std::thread> threads;
  for (Transcript& t : got) threads.emplace_back([&] { t = asr->Transcribe(audio); });
  for (std::thread& t : threads) t.join();
  for (const Transcript& t : got) {
    EXPECT_EQ(t.text, "turn the green heart sixty degrees");
    EXPECT_EQ(t.confidence, got[0].confidence);
  }
}

TEST(PocketSphinx, TakesDictationWithTheGeneralLanguageModel) {
  auto asr = MakePocketSphinxRecogniser({.dictation = true});
  Transcript t = asr->Transcribe(Speak("Stop.", "en-us", 160));
  ASSERT_TRUE(t.confidence.has_value());
  EXPECT_GE(*t.confidence, 0.0);
  EXPECT_LE(*t.confidence, 1.0);
}

}  // namespace
}  // namespace i2a::speech
