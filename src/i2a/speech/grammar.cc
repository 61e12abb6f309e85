#include "i2a/speech/grammar.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <sstream>

namespace i2a::speech {
namespace {

// The phrases of a slot as a tree of their words, so that phrases that begin alike share their
// beginning: "red", "red swirl", "red and yellow stripe" -> "red [swirl | and yellow stripe]".
// A decoder then follows one "red" instead of one per phrase, which keeps its search small.
struct PhraseTree {
  std::vector<std::pair<std::string, PhraseTree>> next;  // in the order first given
  bool ends = false;                                     // a phrase ends here

  void Add(const std::vector<std::string>& words, size_t from) {
    if (from == words.size()) {
      ends = true;
      return;
    }
    auto it = std::find_if(next.begin(), next.end(),
                           [&](const auto& child) { return child.first == words[from]; });
    if (it == next.end()) it = next.insert(next.end(), {words[from], PhraseTree{}});
    it->second.Add(words, from + 1);
  }

  // the JSGF alternatives of the continuations from here
  std::string Jsgf() const {
    std::string out;
    for (const auto& [word, tree] : next) {
      out += (out.empty() ? "" : " | ") + word;
      if (tree.next.empty()) continue;
      if (tree.ends) {
        out += " [" + tree.Jsgf() + "]";
      } else {
        // one way on needs no grouping: "l shaped block"
        out += tree.next.size() == 1 ? " " + tree.Jsgf() : " (" + tree.Jsgf() + ")";
      }
    }
    return out;
  }
};

// the JSGF alternatives of the phrases' spoken forms
std::string Alternatives(const std::vector<std::string>& phrases) {
  PhraseTree tree;
  for (const std::string& p : phrases) {
    std::vector<std::string> words;
    std::istringstream in(SpokenForm(p));
    for (std::string w; in >> w;) words.push_back(w);
    if (!words.empty()) tree.Add(words, 0);
  }
  return tree.next.empty() ? "<VOID>" : tree.Jsgf();
}

// English numbers up to 399 in words, as the instruction reader takes them ("one hundred and
// twenty", "forty five"); rotations beyond a full turn are not asked for
const char* const kNumberRules[] = {
    "<digit> = one | two | three | four | five | six | seven | eight | nine;",
    "<teen> = ten | eleven | twelve | thirteen | fourteen | fifteen | sixteen | seventeen | "
    "eighteen | nineteen;",
    "<tens> = twenty | thirty | forty | fifty | sixty | seventy | eighty | ninety;",
    "<below_hundred> = <digit> | <teen> | <tens> [<digit>];",
    "<number> = zero | <below_hundred> | [one | a | two | three] hundred [[and] "
    "<below_hundred>];",
};

// the sentences: put (once, or into two bases in turn and back), rotate, cancel
const char* const kSentenceRules[] = {
    "public <instruction> = [please] (<put> | <rotate> | <cancel>) [please];",
    "<object> = [the] (<texture> (<shape> | object) | <shape>);",
    "<put> = <put_verb> <object> <preposition> <object> [<then> [<preposition>] <object>] "
    "[(finally | <then>) <restore>];",
    "<then> = [and] then | next;",
    "<restore> = (restore it | put it back | return it) [<preposition> its original container];",
    "<rotate> = <rotate_verb> <object> [by] <angle> [<direction>];",
    "<angle> = <number> degrees | a (quarter | half) turn;",
    "<direction> = clockwise | anticlockwise | counterclockwise | counter clockwise;",
    "<cancel> = [i] cancel [this task] [stop] | stop | never mind | forget it | do nothing;",
};

// the words of the rule bodies: everything after '=' that is not a <rule> or an operator
std::vector<std::string> WordsOf(const std::string& jsgf) {
  std::set<std::string> words;
  std::istringstream lines(jsgf);
  for (std::string line; std::getline(lines, line);) {
    size_t equals = line.find('=');
    if (line.empty() || line[0] == '#' || equals == std::string::npos) continue;
    std::string word;
    bool in_rule = false;
    for (size_t i = equals + 1; i <= line.size(); ++i) {
      char c = i < line.size() ? line[i] : ' ';
      if (c == '<') in_rule = true;
      if (!in_rule && std::islower(static_cast<unsigned char>(c))) {
        word += c;
        continue;
      }
      if (c == '>') in_rule = false;
      if (!word.empty()) words.insert(word);
      word.clear();
    }
  }
  return {words.begin(), words.end()};
}

}  // namespace

std::string SpokenForm(const std::string& written) {
  std::string out;
  for (unsigned char c : written) {
    if (std::isalpha(c)) {
      out += static_cast<char>(std::tolower(c));
    } else if ((c == '-' || std::isspace(c)) && !out.empty() && out.back() != ' ') {
      out += ' ';
    }
  }
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

Grammar InstructionGrammar(const Vocabulary& v) {
  std::string jsgf = "#JSGF V1.0;\ngrammar instruction;\n";
  for (const char* rule : kSentenceRules) jsgf += std::string(rule) + "\n";
  jsgf += "<put_verb> = " + Alternatives(v.put_verbs) + ";\n";
  jsgf += "<rotate_verb> = " + Alternatives(v.rotate_verbs) + ";\n";
  jsgf += "<preposition> = " + Alternatives(v.prepositions) + ";\n";
  jsgf += "<shape> = " + Alternatives(v.shapes) + ";\n";
  jsgf += "<texture> = " + Alternatives(v.textures) + ";\n";
  for (const char* rule : kNumberRules) jsgf += std::string(rule) + "\n";
  return {jsgf, WordsOf(jsgf)};
}

}  // namespace i2a::speech
