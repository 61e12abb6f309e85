#include "i2a/speech/pronunciation.h"

#include <algorithm>
#include <fstream>
#include <functional>
#include <optional>
#include <sstream>

#include "i2a/core/error.h"

namespace i2a::speech {
namespace {

// the names of the letters, for words spelled out
const char* const kLetterNames[26] = {"EY",
                                      "B IY",
                                      "S IY",
                                      "D IY",
                                      "IY",
                                      "EH F",
                                      "JH IY",
                                      "EY CH",
                                      "AY",
                                      "JH EY",
                                      "K EY",
                                      "EH L",
                                      "EH M",
                                      "EH N",
                                      "OW",
                                      "P IY",
                                      "K Y UW",
                                      "AA R",
                                      "EH S",
                                      "T IY",
                                      "Y UW",
                                      "V IY",
                                      "D AH B AH L Y UW",
                                      "EH K S",
                                      "W AY",
                                      "Z IY"};

// pronunciations people use that the dictionary lacks: the letter G said with a weak /dZ/
// (fast or synthesised speech) is heard as "D IY"; no letter D stands in the catalogue for it
// to be mistaken for, and without it G is heard as the nearest letter there, T
const std::pair<const char*, const char*> kVariants[] = {{"g", "D IY"}};

// a compound is split into parts of at least this many letters: shorter dictionary entries
// ("a", "s") would let almost any word pass as a compound
constexpr size_t kMinPart = 2;
constexpr int kMaxParts = 3;

std::string Spelled(const std::string& word) {
  std::string out;
  for (char c : word) {
    if (c < 'a' || c > 'z') continue;
    out += (out.empty() ? "" : " ") + std::string(kLetterNames[c - 'a']);
  }
  return out;
}

}  // namespace

Dictionary Dictionary::Load(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error("cannot read the pronunciation dictionary '" + path + "'");
  std::stringstream text;
  text << in.rdbuf();
  return Parse(text.str());
}

Dictionary Dictionary::Parse(const std::string& text) {
  Dictionary d;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    size_t space = line.find(' ');
    if (space == std::string::npos || space == 0) continue;
    std::string word = line.substr(0, space);
    // "word(2)" is the second pronunciation of "word"
    if (size_t paren = word.find('('); paren != std::string::npos) word.resize(paren);
    size_t phones = line.find_first_not_of(' ', space);
    // a comment after the phones ("# place, e.g. ...") is not part of them
    size_t end = line.find('#', phones);
    std::string p = line.substr(phones, end == std::string::npos ? end : end - phones);
    while (!p.empty() && p.back() == ' ') p.pop_back();
    if (!p.empty()) d.entries_[word].push_back(p);
  }
  return d;
}

const std::vector<std::string>& Dictionary::Find(const std::string& word) const {
  static const std::vector<std::string> kNone;
  auto it = entries_.find(word);
  return it == entries_.end() ? kNone : it->second;
}

std::vector<std::string> Dictionary::Pronounce(const std::string& word) const {
  if (const std::vector<std::string>& known = Find(word); !known.empty()) {
    std::vector<std::string> out = known;
    for (const auto& [w, phones] : kVariants) {
      if (word == w && std::find(out.begin(), out.end(), phones) == out.end())
        out.push_back(phones);
    }
    return out;
  }
  // the first pronunciation of each part, the fewest parts first, longer first parts first
  std::function<std::optional<std::string>(const std::string&, int)> compose =
      [&](const std::string& rest, int parts) -> std::optional<std::string> {
    if (parts == 1) {
      const std::vector<std::string>& p = Find(rest);
      return p.empty() ? std::nullopt : std::optional(p[0]);
    }
    if (rest.size() < 2 * kMinPart) return std::nullopt;
    for (size_t cut = rest.size() - kMinPart; cut >= kMinPart; --cut) {
      const std::vector<std::string>& head = Find(rest.substr(0, cut));
      if (head.empty()) continue;
      if (std::optional<std::string> tail = compose(rest.substr(cut), parts - 1)) {
        return head[0] + " " + *tail;
      }
    }
    return std::nullopt;
  };
  for (int parts = 2; parts <= kMaxParts; ++parts) {
    if (word.size() < parts * kMinPart) break;
    if (std::optional<std::string> p = compose(word, parts)) return {*p};
  }
  return {Spelled(word)};
}

std::string DictionaryFor(const std::vector<std::string>& words, const Dictionary& dictionary) {
  std::string out;
  for (const std::string& w : words) {
    std::vector<std::string> p = dictionary.Pronounce(w);
    for (size_t i = 0; i < p.size(); ++i) {
      out += w + (i == 0 ? "" : "(" + std::to_string(i + 1) + ")") + " " + p[i] + "\n";
    }
  }
  return out;
}

}  // namespace i2a::speech
