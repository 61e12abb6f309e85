#include "i2a/speech/grammar.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "i2a/speech/pocketsphinx_recogniser.h"
#include "i2a/speech/pronunciation.h"
#include "i2a/speech/word_errors.h"

namespace i2a::speech {
namespace {

using ::testing::Contains;
using ::testing::ElementsAre;
using ::testing::HasSubstr;
using ::testing::Not;

Vocabulary SmallVocabulary() {
  return {.shapes = {"heart", "letter A", "L-shaped block", "bowl"},
          .textures = {"red", "red and yellow stripe", "dark blue swirl"},
          .put_verbs = {"put", "place"},
          .rotate_verbs = {"rotate"},
          .prepositions = {"into", "onto"}};
}

TEST(Grammar, SaysWrittenNamesAsTheyAreSpoken) {
  EXPECT_EQ(SpokenForm("L-shaped block"), "l shaped block");
  EXPECT_EQ(SpokenForm("letter A"), "letter a");
  EXPECT_EQ(SpokenForm("  Three-sided  rectangle. "), "three sided rectangle");
}

TEST(Grammar, FillsItsSlotsFromTheVocabulary) {
  Grammar g = InstructionGrammar(SmallVocabulary());
  EXPECT_THAT(g.jsgf, HasSubstr("public <instruction>"));
  EXPECT_THAT(g.jsgf, HasSubstr("<shape> = heart | letter a | l shaped block | bowl;"));
  // names that begin alike share their beginning
  EXPECT_THAT(g.jsgf, HasSubstr("<texture> = red [and yellow stripe] | dark blue swirl;"));
  EXPECT_THAT(g.jsgf, HasSubstr("<put_verb> = put | place;"));
  // the words are those of the rule bodies, without rule names or the header
  for (const char* w : {"heart", "shaped", "l", "a", "stripe", "hundred", "degrees",
                        "anticlockwise", "restore", "original", "container"}) {
    EXPECT_THAT(g.words, Contains(w));
  }
  for (const char* w : {"grammar", "instruction", "put_verb", "shape", "jsgf", "public"}) {
    EXPECT_THAT(g.words, Not(Contains(w)));
  }
}

TEST(Grammar, SharesTheBeginningsOfNames) {
  Vocabulary v = SmallVocabulary();
  v.shapes = {"letter A", "letter E", "block", "small block", "L-shaped block", "letter A"};
  EXPECT_THAT(InstructionGrammar(v).jsgf,
              HasSubstr("<shape> = letter (a | e) | block | small block | l shaped block;"));
}

TEST(Pronunciation, ComposesOrSpellsWordsTheDictionaryLacks) {
  Dictionary d = Dictionary::Parse(
      "anti AE N T IY\nanti(2) AE N T AY\nclock K L AA K\nclockwise K L AA K W AY Z\n"
      "wise W AY Z\nboard B AO R D  # a comment\n");
  EXPECT_THAT(d.Find("anti"), ElementsAre("AE N T IY", "AE N T AY"));
  EXPECT_THAT(d.Find("board"), ElementsAre("B AO R D"));
  // the fewest parts: anti + clockwise rather than anti + clock + wise
  EXPECT_THAT(d.Pronounce("anticlockwise"), ElementsAre("AE N T IY K L AA K W AY Z"));
  EXPECT_THAT(d.Pronounce("clockboardwise"), ElementsAre("K L AA K B AO R D W AY Z"));
  EXPECT_THAT(d.Pronounce("zq"), ElementsAre("Z IY K Y UW"));
  EXPECT_EQ(DictionaryFor({"anti", "wise"}, d), "anti AE N T IY\nanti(2) AE N T AY\nwise W AY Z\n");
}

TEST(Pronunciation, TheInstalledDictionaryHoldsTheGrammarsWords) {
  Dictionary d = Dictionary::Load(PocketSphinxModelDir() + "/en-us/cmudict-en-us.dict");
  for (const std::string& w : InstructionGrammar(SmallVocabulary()).words) {
    if (w == "anticlockwise") continue;  // composed, above
    EXPECT_FALSE(d.Find(w).empty()) << w;
  }
}

TEST(WordErrors, ComparesTheWordsNotTheirSpelling) {
  EXPECT_THAT(NormalisedWords("Rotate the L-shaped block 120 degrees."),
              ElementsAre("rotate", "the", "l", "shaped", "block", "120", "degrees"));
  EXPECT_THAT(NormalisedWords("one hundred and twenty, forty five and a hundred"),
              ElementsAre("120", "45", "and", "100"));
  EXPECT_THAT(NormalisedWords("one hundred five, twenty twenty, ninety"),
              ElementsAre("105", "20", "20", "90"));
  EXPECT_EQ(CountWordErrors("Rotate the red heart 150 degrees.",
                            "rotate the red heart one hundred fifty degrees")
                .errors,
            0);
  WordErrors e = CountWordErrors("Put the red heart into the green bowl.",
                                 "put the red hard into green bowl bowl");
  EXPECT_EQ(e.errors, 3);  // one substitution, one deletion, one insertion
  EXPECT_EQ(e.words, 8);
  e += CountWordErrors("stop", "stop");
  EXPECT_DOUBLE_EQ(e.rate(), 3.0 / 9);
}

}  // namespace
}  // namespace i2a::speech
