// The grammar of spoken instructions: a JSGF grammar that allows only sentences the robot can
// carry out, built from the words that fill its slots (the catalogue's shape and texture names,
// the instruction reader's verbs and prepositions), so that the offline recogniser picks among
// them instead of taking dictation.
//
// Sentences, in lower case without punctuation (numbers as words, hyphens as spaces):
//   put the red and yellow stripe heart into the green bowl
//   put the blue l shaped block into the wooden pan then the tiger pan finally restore it into
//     its original container
//   rotate the purple letter r one hundred and twenty degrees [clockwise | anticlockwise]
//   cancel this task
// with any of the put or rotate verbs, optional "please", "the", "by", textures and "object".
//
//   speech::Grammar g = speech::InstructionGrammar(vocabulary);
//   g.jsgf    // "#JSGF V1.0;\ngrammar instruction;\npublic <instruction> = ..."
//   g.words   // every word it uses, each once: what the dictionary must pronounce
#pragma once

#include <string>
#include <vector>

namespace i2a::speech {

// the words of a grammar's slots, as written ("letter A", "L-shaped block")
struct Vocabulary {
  std::vector<std::string> shapes;        // "heart", "letter A", "L-shaped block", "bowl"
  std::vector<std::string> textures;      // "red", "red and yellow stripe", "dark blue swirl"
  std::vector<std::string> put_verbs;     // "put", "place", ...
  std::vector<std::string> rotate_verbs;  // "rotate", "turn", ...
  std::vector<std::string> prepositions;  // "into", "onto", ...
};

struct Grammar {
  std::string jsgf;
  std::vector<std::string> words;  // sorted, each once
};

Grammar InstructionGrammar(const Vocabulary& vocabulary);

// `written` as the recogniser says it: lower case, hyphens as spaces, other punctuation dropped
// ("L-shaped block" -> "l shaped block")
std::string SpokenForm(const std::string& written);

}  // namespace i2a::speech
