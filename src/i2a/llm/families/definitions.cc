// definitions (07's and 08's made-up nouns): a word the reader does not know, given to an object
// image or to words that describe an object, in any of the ways people say it, and used again
// later in the instruction. Each definition is taken out, and each later use of its word becomes
// what it stands for.
//
//   this is a W {x}      this is a W: {x}      here is a W: {x}      meet the W: {x}
//   {x} is [called | named | known as] [a] W   {x} is what we call a W   let {x} be a W
//   the diamond is a W   [we | let's | I] call {x} [a] W   [a | the] W is {x}
//   a W is a square      W means {x}           a W looks like {x}    the W stands for {x}
//   by W I mean {x}
//
// Several are joined by "and" or commas ("{x} is a dax and {y} is a zup"); a description may hold
// "and" itself ("a dax is a red and yellow stripe heart, and a wug is a bowl"), so a sentence is
// cut at a joiner only where both sides read as definitions.
#include <algorithm>
#include <map>
#include <optional>

#include "i2a/llm/families/frame_parts.h"
#include "i2a/llm/families/readings.h"
#include "i2a/llm/lexicon.h"

namespace i2a::llm::internal {
namespace {

struct Definition {
  std::string word;
  Tokens meaning;
};

constexpr const char* kArticles[] = {"a", "an", "the"};
// the words a description may hold besides the catalogue's
constexpr const char* kDescriptionWords[] = {"a", "an", "the", "and", "with", "of"};
// what joins two definitions
constexpr const char* kJoiners[] = {"and", "also", "while", "whereas"};

// what a word may be defined as, from [from, to): one object image, or words that describe an
// object (catalogue words and the few that join them); an article before either is left out
std::optional<Tokens> Meaning(const Tokens& t, size_t from, size_t to) {
  if (from < to && IsWordOf(t[from], kArticles)) ++from;
  if (from >= to) return std::nullopt;
  if (to == from + 1 && frames::IsObjectImage(t[from])) return Tokens{t[from]};
  bool named = false;
  for (size_t i = from; i < to; ++i) {
    if (t[i].kind != Token::Kind::kWord) return std::nullopt;
    bool catalogue = CatalogueWords().count(t[i].text) > 0;
    if (!catalogue && !IsWordOf(t[i], kDescriptionWords)) return std::nullopt;
    named |= catalogue && !IsWordOf(t[i], kArticles);
  }
  if (!named) return std::nullopt;
  return Tokens(t.begin() + from, t.begin() + to);
}

// where "[a] W", the word last in [from, to), starts: at its article, if it has one
size_t LastWordPhrase(const Tokens& t, size_t from, size_t to) {
  size_t word = to - 1;
  return word > from && IsWordOf(t[word - 1], kArticles) ? word - 1 : word;
}

std::optional<Definition> Defined(const Tokens& t, size_t word, size_t from, size_t to) {
  if (!IsNewWord(t[word])) return std::nullopt;
  std::optional<Tokens> meaning = Meaning(t, from, to);
  if (!meaning) return std::nullopt;
  return Definition{t[word].text, *meaning};
}

using Phrases = std::vector<std::vector<std::string>>;

// the length of the first of `phrases` that stands at t[i], or 0
size_t PhraseAt(const Tokens& t, size_t i, const Phrases& phrases) {
  for (const std::vector<std::string>& p : phrases) {
    if (MatchesAt(t, i, p)) return p.size();
  }
  return 0;
}

// "this is a W [:] X", "here's a W: X", "this one is the W X", "meet the W: X"
std::optional<Definition> PointedAt(const Tokens& t, size_t from, size_t to) {
  static const Phrases kPointing = {{"this", "is"},
                                    {"this", "one", "is"},
                                    {"this", "here", "is"},
                                    {"that", "is"},
                                    {"that", "one", "is"},
                                    {"here", "is"},
                                    {"heres"},
                                    {"here", "we", "have"},
                                    {"there", "is"},
                                    {"theres"},
                                    {"thats"},
                                    {"meet"}};
  size_t i = from + PhraseAt(t, from, kPointing);
  if (i == from) return std::nullopt;
  if (i < to && IsWordOf(t[i], kArticles)) ++i;
  size_t word = i++;
  if (word >= to) return std::nullopt;
  if (i < to && t[i].IsPunct(':')) ++i;
  return Defined(t, word, i, to);
}

// "X is [called | named | known as] [a] W", "X is what we call a W", "let X be a W": the word
// last
std::optional<Definition> NamedLast(const Tokens& t, size_t from, size_t to) {
  static const Phrases kNaming = {{"is"},
                                  {"s"},
                                  {"be"},
                                  {"is", "called"},
                                  {"is", "named"},
                                  {"s", "called"},
                                  {"is", "known", "as"},
                                  {"is", "referred", "to", "as"},
                                  {"will", "be"},
                                  {"will", "be", "called"},
                                  {"shall", "be"},
                                  {"is", "going", "to", "be"},
                                  {"is", "what", "we", "call"},
                                  {"is", "what", "i", "call"},
                                  {"is", "our"},
                                  {"is", "my"},
                                  {"we", "call"}};
  if (to < from + 3) return std::nullopt;
  size_t end = LastWordPhrase(t, from, to);
  if (t[from].Is("let")) ++from;  // "let {x} be a dax"
  for (const std::vector<std::string>& p : kNaming) {
    if (end < from + p.size() + 1 || !MatchesAt(t, end - p.size(), p)) continue;
    if (std::optional<Definition> d = Defined(t, to - 1, from, end - p.size())) return d;
  }
  return std::nullopt;
}

// "[we | let's] call X [a] W", "name X the W"
std::optional<Definition> CalledBy(const Tokens& t, size_t from, size_t to) {
  static const Phrases kCalling = {{"call"},
                                   {"name"},
                                   {"we", "call"},
                                   {"lets", "call"},
                                   {"let", "us", "call"},
                                   {"i", "call"},
                                   {"ill", "call"},
                                   {"well", "call"},
                                   {"we", "will", "call"},
                                   {"we", "shall", "call"},
                                   {"i", "will", "call"},
                                   {"you", "can", "call"},
                                   {"we", "can", "call"},
                                   {"we", "name"},
                                   {"lets", "name"}};
  size_t i = from + PhraseAt(t, from, kCalling);
  if (i == from || to < i + 2) return std::nullopt;
  return Defined(t, to - 1, i, LastWordPhrase(t, i, to));
}

// "[a | the] W is [a] X", "W means X", "a W looks like X", "the W stands for X"
std::optional<Definition> WordFirst(const Tokens& t, size_t from, size_t to) {
  static const Phrases kMeaning = {{"is"},
                                   {"s"},
                                   {"means"},
                                   {"looks", "like"},
                                   {"refers", "to"},
                                   {"stands", "for"},
                                   {"is", "shown", "in"},
                                   {"is", "shown", "by"},
                                   {"is", "represented", "by"},
                                   {"is", "pictured", "in"}};
  size_t word = from;
  if (word < to && IsWordOf(t[word], kArticles)) ++word;
  if (word + 1 >= to) return std::nullopt;
  size_t said = PhraseAt(t, word + 1, kMeaning);
  if (said == 0) return std::nullopt;
  return Defined(t, word, word + 1 + said, to);
}

// "X [as] [a] W" after another definition, its verb left out: "we call {x} a zup and {y} a
// wug", "{x} is known as a zup, {y} as a wug"
std::optional<Definition> VerbLeftOut(const Tokens& t, size_t from, size_t to) {
  if (to < from + 2) return std::nullopt;
  size_t end = LastWordPhrase(t, from, to);
  if (end > from + 1 && t[end - 1].Is("as")) --end;
  return Defined(t, to - 1, from, end);
}

// "by W [I | we] mean X": the word first, said as what the speaker means by it
std::optional<Definition> MeantBy(const Tokens& t, size_t from, size_t to) {
  static const Phrases kMeaning = {{"i", "mean"}, {"we", "mean"}, {"mean"}, {"i", "meant"}};
  if (to < from + 4 || !t[from].Is("by")) return std::nullopt;
  size_t said = PhraseAt(t, from + 2, kMeaning);
  if (said == 0) return std::nullopt;
  return Defined(t, from + 1, from + 2 + said, to);
}

// the definition [from, to) is; `after` says whether another one comes before it in its sentence
std::optional<Definition> OneDefinition(const Tokens& t, size_t from, size_t to, bool after) {
  for (auto form : {&PointedAt, &NamedLast, &CalledBy, &WordFirst, &MeantBy}) {
    if (std::optional<Definition> d = form(t, from, to)) return d;
  }
  return after ? VerbLeftOut(t, from, to) : std::nullopt;
}

bool IsJoiner(const Token& x) { return x.IsPunct(',') || IsWordOf(x, kJoiners); }

// the definitions [from, to) is made of, joined by "and" or commas, into `out`; false (and
// `out` as it was) when some part of it is none. `after`: whether a definition comes before it
bool Definitions(const Tokens& t, size_t from, size_t to, bool after,
                 std::vector<Definition>& out) {
  while (from < to && IsJoiner(t[from])) ++from;
  while (to > from && IsJoiner(t[to - 1])) --to;
  if (from >= to) return false;
  if (std::optional<Definition> d = OneDefinition(t, from, to, after)) {
    out.push_back(*d);
    return true;
  }
  for (size_t j = from + 1; j + 1 < to; ++j) {
    if (!IsJoiner(t[j])) continue;
    std::optional<Definition> first = OneDefinition(t, from, j, after);
    std::vector<Definition> more;
    if (first && Definitions(t, j + 1, to, /*after=*/true, more)) {
      out.push_back(*first);
      out.insert(out.end(), more.begin(), more.end());
      return true;
    }
  }
  return false;
}

// whether `word` is written in [from, to)
bool Uses(const Tokens& t, const std::string& word, size_t from, size_t to) {
  return std::any_of(t.begin() + from, t.begin() + to,
                     [&](const Token& x) { return x.Is(word.c_str()); });
}

// the definitions of the sentence [from, end), each of a word used after it; a lead-in before
// a colon ("Names: {x} is a dax, {y} is a wug.") is allowed when it shows no object
std::vector<Definition> SentenceDefinitions(const Tokens& t, size_t from, size_t end) {
  std::vector<Definition> defs;
  bool read = Definitions(t, from, end, /*after=*/false, defs);
  for (size_t colon = from; !read && colon < end; ++colon) {
    if (!t[colon].IsPunct(':')) continue;
    if (!Placeholders(t, from, colon).empty()) break;
    read = Definitions(t, colon + 1, end, /*after=*/false, defs);
    break;
  }
  bool used = read && std::all_of(defs.begin(), defs.end(), [&](const Definition& d) {
                return Uses(t, d.word, end, t.size());
              });
  return used ? defs : std::vector<Definition>{};
}

}  // namespace

bool IsNewWord(const Token& x) {
  return x.kind == Token::Kind::kWord && !KnownWords().count(x.text);
}

Tokens ApplyDefinitions(const Tokens& t) {
  std::map<std::string, Tokens> defined;
  Tokens rest;
  for (size_t from = 0; from < t.size();) {
    size_t end = SentenceEnd(t, from), next = std::min(end + 1, t.size());
    std::vector<Definition> defs = SentenceDefinitions(t, from, end);
    if (defs.empty()) rest.insert(rest.end(), t.begin() + from, t.begin() + next);
    for (Definition& d : defs) defined[d.word] = std::move(d.meaning);
    from = next;
  }
  Tokens out;
  for (const Token& x : rest) {
    auto it = x.kind == Token::Kind::kWord ? defined.find(x.text) : defined.end();
    if (it == defined.end()) {
      out.push_back(x);
    } else {
      out.insert(out.end(), it->second.begin(), it->second.end());
    }
  }
  return out;
}

}  // namespace i2a::llm::internal
