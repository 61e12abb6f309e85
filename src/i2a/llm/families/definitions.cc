// definitions (07's and 08's made-up nouns): a word the reader does not know, given to an object
// image or to words that describe an object, in any of the ways people say it, and used again
// later in the instruction. Each definition is taken out, and each later use of its word becomes
// what it stands for.
//
//   this is a W {x}      this is a W: {x}      here is a W: {x}      meet the W: {x}
//   {x} is [called | named | known as] [a] W   {x} is what we call a W   let {x} be a W
//   the diamond is a W   [we | let's | I] call {x} [a] W   [a | the] W is {x}
//   a W is a square      W means {x}           a W looks like {x}    the W stands for {x}
//   by W I mean {x}        {x} is what I mean by W          {x} counts as a W     {x} = W
//   the word W means {x}   think of {x} as a W   treat {x} as a W   let's say {x} is a W
//
// A definition may stand before or after the instruction that uses its word, in a sentence of
// its own, in parentheses, or before the instruction in its sentence ("the round is a dax, so
// stick the dax into ..."); a lead-in ("hey", "here", "so", "let's say") is left out.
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
  if (from < to && t[from].IsPunct(':')) ++from;  // "a wug is this: {x}"
  if (from < to && IsWordOf(t[from], kArticles)) ++from;
  // "the thing like {x} is a dax", "the object in {x}"
  static const char* const kHeads[] = {"thing", "object", "one", "item"};
  static const char* const kLike[] = {"like", "in", "shown"};
  if (from + 2 < to && IsWordOf(t[from], kHeads) && IsWordOf(t[from + 1], kLike)) from += 2;
  // "this {x} is a dax"
  if (from + 1 < to && (t[from].Is("this") || t[from].Is("that"))) {
    size_t image = from + 1 < to && t[from + 1].Is("one") ? from + 2 : from + 1;  // "this one {x}"
    if (image < to && t[image].IsPlaceholder()) from = image;
  }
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

// whether `word` is said somewhere as a degree ("less blicker", "blicker than"): an adjective
// the examples compare by, which no definition names
bool ComparesBy(const Tokens& t, const std::string& word) {
  for (size_t k = 0; k < t.size(); ++k) {
    if (!t[k].Is(word.c_str())) continue;
    if (k > 0 && (t[k - 1].Is("more") || t[k - 1].Is("less"))) return true;
    if (k + 1 < t.size() && t[k + 1].Is("than")) return true;
  }
  return false;
}

std::optional<Definition> Defined(const Tokens& t, size_t word, size_t from, size_t to) {
  if (!IsNewWord(t[word]) || ComparesBy(t, t[word].text)) return std::nullopt;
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
                                    {"meet"},
                                    {"this"}};  // "this is a wug {x} and this a zup {y}"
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
                                  {"is", "what", "i", "mean", "by"},
                                  {"is", "what", "we", "mean", "by"},
                                  {"is", "what", "i", "meant", "by"},
                                  {"counts", "as"},
                                  {"will", "count", "as"},
                                  {"is", "going", "to", "be", "called"},
                                  {"stands", "for"},
                                  {"shall", "be", "called"},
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
  static const Phrases kMeaning = {{"is", "this", "one"},
                                   {"is", "this"},
                                   {"is", "that", "one"},
                                   {"is", "that"},
                                   {"looks", "like", "this"},
                                   {"is"},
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
  if (word + 1 < to && t[word].Is("word")) ++word;  // "the word zup means {x}"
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

// "by W [I | we] mean X", "when I say W I mean X": the word first, said as what the speaker
// means by it
std::optional<Definition> MeantBy(const Tokens& t, size_t from, size_t to) {
  static const Phrases kMeaning = {{"i", "mean"}, {"we", "mean"}, {"mean"}, {"i", "meant"}};
  static const Phrases kSaying = {
      {"by"}, {"when", "i", "say"}, {"when", "we", "say"}, {"if", "i", "say"}};
  size_t word = from + PhraseAt(t, from, kSaying);
  if (word == from || to < word + 3) return std::nullopt;
  size_t said = PhraseAt(t, word + 1, kMeaning);
  if (said == 0) return std::nullopt;
  return Defined(t, word, word + 1 + said, to);
}

// "think of {x} as a W", "treat {x} as a W", "consider {x} a W": the verb that asks to take an
// object as the word, before the object and the word
std::optional<Definition> TakenAs(const Tokens& t, size_t from, size_t to) {
  static const Phrases kTaking = {{"think", "of"}, {"treat"}, {"consider"}, {"regard"},
                                  {"see"},         {"view"},  {"take"}};
  size_t i = from + PhraseAt(t, from, kTaking);
  return i == from ? std::nullopt : VerbLeftOut(t, i, to);
}

// the words that lead in to a definition and say nothing else: "hey, ...", "here a W means
// {x}", "let's say {x} is a W", "suppose that ..."
size_t PastLeadIn(const Tokens& t, size_t from, size_t to) {
  static const Phrases kLeadIns = {{"hey"},
                                   {"ok"},
                                   {"okay"},
                                   {"so"},
                                   {"now"},
                                   {"also"},
                                   {"here"},
                                   {"note"},
                                   {"first"},
                                   {"remember"},
                                   {"robot"},
                                   {"lets", "say"},
                                   {"say"},
                                   {"suppose"},
                                   {"imagine"},
                                   {"pretend"},
                                   {"assume"},
                                   {"that"},
                                   {"and"},
                                   {"well"},
                                   {"alright"},
                                   {"new", "words"},
                                   {"for", "this", "task"},
                                   {"in", "my", "language"},
                                   {"in", "our", "language"},
                                   {"in", "my", "words"}};
  for (size_t n = PhraseAt(t, from, kLeadIns); n > 0 && from + n < to;
       n = PhraseAt(t, from, kLeadIns)) {
    from += n;
    while (from < to && t[from].IsPunct(',')) ++from;
  }
  return from;
}

// "the zup: {x}" (as after "meet the dax: {y}. And ..."): the word, a colon, what it stands for
std::optional<Definition> WordThenColon(const Tokens& t, size_t from, size_t to) {
  size_t word = from < to && IsWordOf(t[from], kArticles) ? from + 1 : from;
  if (word + 2 >= to || !t[word + 1].IsPunct(':')) return std::nullopt;
  return Defined(t, word, word + 2, to);
}

// the definition [from, to) is; `after` says whether another one comes before it in its sentence
std::optional<Definition> OneDefinition(const Tokens& t, size_t from, size_t to, bool after) {
  // "a frame is a dax here": where or when it holds says nothing of what the word means
  static const char* const kTrailing[] = {"here", "now", "today", "too", "then", "please"};
  while (to > from + 2 && IsWordOf(t[to - 1], kTrailing)) --to;
  for (size_t start : {from, PastLeadIn(t, from, to)}) {
    for (auto form :
         {&PointedAt, &NamedLast, &CalledBy, &WordFirst, &MeantBy, &TakenAs, &WordThenColon}) {
      if (std::optional<Definition> d = form(t, start, to)) return d;
    }
  }
  if (!after) return std::nullopt;
  // "by blicket I mean the hexagon, and by zup the pan"
  if (to > from + 2 && t[from].Is("by")) {
    if (std::optional<Definition> d = Defined(t, from + 1, from + 2, to)) return d;
  }
  return VerbLeftOut(t, from, to);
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

// definitions said in [from, to) of `t`, which the tokens [from, to) are taken out for
struct Said {
  std::vector<Definition> defs;
  size_t from, to;
};

// the definitions [from, to) is made of, each of a word used outside [out_from, out_to)
std::optional<Said> DefinitionsUsedElsewhere(const Tokens& t, size_t from, size_t to,
                                             size_t out_from, size_t out_to) {
  std::vector<Definition> defs;
  if (!Definitions(t, from, to, /*after=*/false, defs)) return std::nullopt;
  bool used = std::all_of(defs.begin(), defs.end(), [&](const Definition& d) {
    return Uses(t, d.word, 0, out_from) || Uses(t, d.word, out_to, t.size());
  });
  if (!used) return std::nullopt;
  return Said{defs, out_from, out_to};
}

// where a sentence may be cut between its definitions and what it asks: "the round is a dax,
// so stick the dax into the wug", "put the dax into the wug, where {x} is a dax"
bool CutsSentence(const Token& x) {
  static const char* const kCuts[] = {"so", "now", "then", "where", "with"};
  return x.IsPunct(',') || x.IsPunct(':') || IsWordOf(x, kCuts);
}

// the definitions of the sentence [from, end) (`next` past its last mark), each of a word used
// outside them: the whole sentence, or a part before or after a cut. A lead-in before a colon
// ("Names: {x} is a dax, {y} is a wug.") is allowed when it shows no object
std::vector<Said> SentenceDefinitions(const Tokens& t, size_t from, size_t end, size_t next) {
  // a definition gives a word the reader does not know; a sentence without one has none
  if (std::none_of(t.begin() + from, t.begin() + end, IsNewWord)) return {};
  if (auto said = DefinitionsUsedElsewhere(t, from, end, from, next)) return {*said};
  for (size_t cut = from + 1; cut + 1 < end; ++cut) {
    // a lead-in before a colon that shows no object
    if (!t[cut].IsPunct(':') || !Placeholders(t, from, cut).empty()) continue;
    if (auto said = DefinitionsUsedElsewhere(t, cut + 1, end, from, next)) return {*said};
  }
  // the longest part before a cut, then the longest after one
  for (size_t cut = end; cut-- > from + 1;) {
    if (!CutsSentence(t[cut])) continue;
    if (auto said = DefinitionsUsedElsewhere(t, from, cut, from, cut + 1)) return {*said};
  }
  for (size_t cut = from + 1; cut + 1 < end; ++cut) {
    if (!CutsSentence(t[cut])) continue;
    size_t taken = cut;  // with the commas before the cut: "..., where {x} is a dax"
    while (taken > from && t[taken - 1].IsPunct(',')) --taken;
    if (auto said = DefinitionsUsedElsewhere(t, cut + 1, end, taken, end)) return {*said};
  }
  return {};
}

}  // namespace

bool IsNewWord(const Token& x) {
  return x.kind == Token::Kind::kWord && !KnownWords().count(x.text);
}

// "(The blicket is the pallet; the wug is the star.)": a part in parentheses whose every sentence
// is definitions, of words used outside it
std::vector<Said> ParenthesisedDefinitions(const Tokens& t) {
  std::vector<Said> out;
  for (size_t open = 0; open < t.size(); ++open) {
    if (!t[open].IsPunct('(')) continue;
    size_t close = open + 1;
    while (close < t.size() && !t[close].IsPunct(')')) ++close;
    if (close == t.size()) break;
    Said group{{}, open, close + 1};
    bool all = true;
    for (size_t from = open + 1; from < close && all;) {
      size_t end = std::min(SentenceEnd(t, from), close);
      auto said = DefinitionsUsedElsewhere(t, from, end, open, close + 1);
      all = said.has_value();
      if (said) group.defs.insert(group.defs.end(), said->defs.begin(), said->defs.end());
      from = end + 1;
    }
    if (all && !group.defs.empty()) out.push_back(group);
    open = close;
  }
  return out;
}

Tokens ApplyDefinitions(const Tokens& t) {
  std::map<std::string, Tokens> defined;
  std::vector<bool> taken(t.size(), false);
  std::vector<Said> found = ParenthesisedDefinitions(t);
  for (const Said& said : found)
    std::fill(taken.begin() + said.from, taken.begin() + said.to, true);
  for (size_t from = 0; from < t.size();) {
    size_t end = SentenceEnd(t, from), next = std::min(end + 1, t.size());
    bool free = std::none_of(taken.begin() + from, taken.begin() + next, [](bool x) { return x; });
    if (free) {
      std::vector<Said> said = SentenceDefinitions(t, from, end, next);
      found.insert(found.end(), said.begin(), said.end());
    }
    from = next;
  }
  for (Said& said : found) {
    std::fill(taken.begin() + said.from, taken.begin() + said.to, true);
    for (Definition& d : said.defs) defined[d.word] = std::move(d.meaning);
  }
  Tokens out;
  for (size_t i = 0; i < t.size(); ++i) {
    if (taken[i]) continue;
    const Token& x = t[i];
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
