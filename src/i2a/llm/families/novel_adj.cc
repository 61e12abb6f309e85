// novel_adj (06, 08): put the object a made-up adjective, shown by examples, fits. The first
// object of each example pair has it and the second lacks it. A height word (taller, shorter)
// shows in the front views as a difference in height (MaskHeight), a colour word (lighter,
// darker) from above as a difference in lightness (MaskColor), each pair's as a share of its
// sum; the larger of the two says which the word is, and its sign which end of it.
//
// The examples are comparisons by a word the reader does not know, wherever they stand in a
// sentence: "{a} is [a bit] [more] kobar than {b}" (or "compared to {b}"), "{b} is less kobar
// than {a}" (the pair reversed), several joined by commas, "and" or semicolons, behind a lead-in
// ("Here's what kobar means:"), and continued by pairs said after nothing but words that
// continue them ("same for {c} and {d}, and for {e} and {f}", "so is {c} than {d}", "likewise
// {c} vs {d}").
#include <algorithm>
#include <optional>

#include "i2a/llm/families/family_specs.h"
#include "i2a/llm/families/readings.h"
#include "i2a/llm/lexicon.h"

namespace i2a::llm::internal {
namespace {

std::vector<Example> Examples(const std::string& modality) {
  if (modality != "multi") return {};
  return {{Family::kNovelAdj,
           Naming::kQuery,
           "This is a dax {dragged_obj}. This is a blicket {base_obj}. {demo_blicker_obj_1} is "
           "kobar than {demo_less_blicker_obj_1}. {demo_blicker_obj_2} is kobar than "
           "{demo_less_blicker_obj_2}. {demo_blicker_obj_3} is kobar than "
           "{demo_less_blicker_obj_3}. Put the less kobar dax into the blicket.",
           0,
           {{"dragged_obj", TemplateRef("dragged_obj")},
            {"base_obj", TemplateRef("base_obj")},
            {"demos", DemosSlot({{"demo_blicker_obj_1", "demo_less_blicker_obj_1"},
                                 {"demo_blicker_obj_2", "demo_less_blicker_obj_2"},
                                 {"demo_blicker_obj_3", "demo_less_blicker_obj_3"}})},
            {"less", "True"}},
           "novel_adj_and_noun"}};
}

const char* const kComparisonVerbs[] = {"is", "s", "looks", "seems", "appears"};
// the words that lead in to, join or continue comparisons and say nothing else ("Here's what
// kobar means:", "same for {c} and {d}", "and likewise for {e} vs {f}", "so is {c} than {d}")
const char* const kComparisonWords[] = {
    "same",   "for",      "and",     "likewise", "similarly", "so",     "is",        "are",
    "too",    "also",     "ditto",   "again",    "as",        "with",   "the",       "goes",
    "go",     "holds",    "hold",    "than",     "it",        "true",   "of",        "applies",
    "apply",  "compared", "here",    "heres",    "what",      "means",  "mean",      "compare",
    "look",   "see",      "example", "examples", "instance",  "eg",     "note",      "that",
    "since",  "because",  "given",   "now",      "ok",        "okay",   "well",      "first",
    "second", "third",    "finally", "pair",     "pairs",     "this",   "these",     "shows",
    "show",   "how",      "word",    "whats",    "learn",     "let",    "lets",      "me",
    "in",     "each",     "every",   "one",      "ones",      "below",  "following", "think",
    "way",    "if",       "then",    "compares", "two",       "things", "objects",   "explain",
    "to",     "time",     "notice",  "noticed"};
// what joins the two images of a continued pair: "same for {c} and {d}", "so is {c} than {d}"
const char* const kPairJoiners[] = {"and", "than", "vs", "versus", "over"};
// what may open what a sentence says after its comparisons: "..., so put the kobar {x} ..."
const char* const kAfterComparisons[] = {"and", "so", "now", "then"};

// a comparison, or a pair that continues one, at [from, to) of a sentence: the word, and the
// images compared, the one with more of the word first
struct Compared {
  size_t from, to;
  std::string word;
  std::pair<std::string, std::string> pair;
  bool less;  // said as "{a} is less W than {b}": {b} has more of it
};

// how much more a comparison says ("{a} is a bit more kobar than {b}"), which it does not weigh
const char* const kDegreeWords[] = {"a",       "bit",   "little",   "lot",       "slightly",
                                    "much",    "far",   "somewhat", "even",      "way",
                                    "clearly", "quite", "rather",   "noticeably"};

// what stands between the word and the second image: "than", "compared to" ...
size_t ThanAt(const Tokens& t, size_t i) {
  if (t[i].Is("than")) return 1;
  // "{a} is not as W as {b}"
  if (t[i].Is("as") && i >= 3 && t[i - 2].Is("as") && (t[i - 3].Is("not") || t[i - 3].Is("isnt"))) {
    return 1;
  }
  bool compared = t[i].Is("compared") || t[i].Is("relative") || t[i].Is("next");
  return compared && i + 1 < t.size() && (t[i + 1].Is("to") || t[i + 1].Is("with")) ? 2 : 0;
}

// where W stands in "{a} is [a bit] [more | less] W" at t[a], W being a word the reader does not
// know, and whether it says "less"; npos when t[a] says no such thing
size_t AdjectiveAt(const Tokens& t, size_t a, size_t end, bool* less) {
  if (a + 1 >= end || !t[a].IsPlaceholder()) return std::string::npos;
  // the verb may be left out, as in a list: "{a} modier than {b}, {c} modier than {d}"; the
  // image may be said again by a pronoun: "you see {a}, it is modier than {b}"
  size_t v = a + 1 < end && t[a + 1].Is("it") ? a + 2 : a + 1;
  size_t w = v < end && IsWordOf(t[v], kComparisonVerbs) ? v + 1 : v;
  while (w < end && IsWordOf(t[w], kDegreeWords)) ++w;
  // "{a} is not as W as {b}", "{a} isn't as W": {a} has less of it
  if (w + 1 < end && (t[w].Is("not") || t[w].Is("isnt")) && t[w + 1].Is("as")) {
    *less = true;
    w += 2;
    return w < end && IsNewWord(t[w]) ? w : std::string::npos;
  }
  *less = w < end && t[w].Is("less");
  if (w < end && (*less || t[w].Is("more"))) ++w;
  return w < end && IsNewWord(t[w]) ? w : std::string::npos;
}

// the comparison [from, to) by `word` of {a} with {b}, said with "less" or not: the one with
// more of the word first
Compared ComparedPair(size_t from, size_t to, const std::string& word, const std::string& a,
                      const std::string& b, bool less) {
  Compared c{from, to, word, {a, b}, less};
  if (less) std::swap(c.pair.first, c.pair.second);
  return c;
}

// "{a} is [a bit] [more | less] W than {b}" (or "compared to {b}") at t[i]
std::optional<Compared> ComparisonAt(const Tokens& t, size_t i, size_t end) {
  bool less = false;
  size_t w = AdjectiveAt(t, i, end, &less);
  if (w == std::string::npos || w + 2 >= end) return std::nullopt;
  size_t than = ThanAt(t, w + 1), b = w + 1 + than;
  if (than == 0 || b >= end || !t[b].IsPlaceholder()) return std::nullopt;
  return ComparedPair(i, b + 1, t[w].text, t[i].text, t[b].text, less);
}

// "compared with {b}, {a} is [more | less] W" (or "next to {b}, ...") at t[i]
std::optional<Compared> ComparedFirstAt(const Tokens& t, size_t i, size_t end) {
  size_t b = i + ThanAt(t, i);
  if (b == i && i + 2 < end && t[i].Is("next") && t[i + 1].Is("to")) b = i + 2;
  if (b == i || b + 3 >= end || !t[b].IsPlaceholder()) return std::nullopt;
  size_t a = t[b + 1].IsPunct(',') ? b + 2 : b + 1;
  bool less = false;
  size_t w = AdjectiveAt(t, a, end, &less);
  if (w == std::string::npos) return std::nullopt;
  return ComparedPair(i, w + 1, t[w].text, t[a].text, t[b].text, less);
}

// how the second of a contrast lacks the word: "{b} is less so", "{b} is not", "{b} isn't as
// much", and the words that may follow it
const char* const kLacks[] = {"less", "not", "isnt", "doesnt", "arent"};
const char* const kAfterLack[] = {"so",    "as",     "much", "at",     "all",
                                  "quite", "really", "very", "nearly", "that"};

// "{a} is W and {b} is less so", "{a} is W, but {b} isn't", "{a} is more W whereas {b} is less
// W" at t[i]: the first has the word, the second lacks it (the other way round when the first
// is said "less W" and the second "more")
std::optional<Compared> ContrastAt(const Tokens& t, size_t i, size_t end) {
  static const char* const kContrasts[] = {"and", "but", "while", "whereas", "yet", "though"};
  bool less = false;
  size_t w = AdjectiveAt(t, i, end, &less);
  if (w == std::string::npos) return std::nullopt;
  size_t b = w + 1;
  while (b < end && (t[b].kind == Token::Kind::kPunct || IsWordOf(t[b], kContrasts))) ++b;
  if (b == w + 1 || b + 1 >= end || !t[b].IsPlaceholder()) return std::nullopt;
  size_t k = b + 1;
  if (IsWordOf(t[k], kComparisonVerbs) || t[k].Is("does")) ++k;
  bool lacks = k < end && IsWordOf(t[k], kLacks);
  bool more = k < end && t[k].Is("more");
  if (!(less ? more : lacks)) return std::nullopt;
  for (++k; k < end && (IsWordOf(t[k], kAfterLack) || t[k].Is(t[w].text.c_str())); ++k) {
  }
  if (k < end && !t[k].EndsSentence() && !t[k].IsPunct(',') && !t[k].IsPunct(';')) {
    return std::nullopt;
  }
  return ComparedPair(i, k, t[w].text, t[i].text, t[b].text, less);
}

// "the first [one] is [more | less] W [than the second]" at t[i], said of pairs listed after
// it ("In each pair the first one is kobar than the second: {a} and {b}, {c} and {d}"): a rule
// with no pair of its own that the listed pairs continue
std::optional<Compared> OrderRuleAt(const Tokens& t, size_t i, size_t end) {
  static const char* const kFirst[] = {"first", "former"};
  static const char* const kSecond[] = {"second", "latter"};
  static const char* const kNouns[] = {"one", "image", "object", "picture", "item", "thing"};
  static const char* const kOfPairs[] = {"of", "in", "each", "every", "the", "pair", "pairs"};
  bool first = IsWordOf(t[i], kFirst);
  if (!first && !IsWordOf(t[i], kSecond)) return std::nullopt;
  size_t v = i + 1 < end && IsWordOf(t[i + 1], kNouns) ? i + 2 : i + 1;
  while (v < end && IsWordOf(t[v], kOfPairs)) ++v;  // "the first of each pair is ..."
  if (v + 1 >= end || !IsWordOf(t[v], kComparisonVerbs)) return std::nullopt;
  size_t w = v + 1;
  while (w < end && IsWordOf(t[w], kDegreeWords)) ++w;
  bool less = w < end && t[w].Is("less");
  if (w < end && (less || t[w].Is("more"))) ++w;
  if (w >= end || !IsNewWord(t[w])) return std::nullopt;
  size_t to = w + 1;
  if (to < end && t[to].Is("than")) {
    ++to;
    if (to < end && t[to].Is("the")) ++to;
    if (to < end && IsWordOf(t[to], first ? kSecond : kFirst)) ++to;
    if (to < end && IsWordOf(t[to], kNouns)) ++to;
  }
  return Compared{i, to, t[w].text, {}, less != !first};
}

// "between {a} and {b}, the first is W", "of {a} and {b} the second one is less W": a pair, then
// an order rule said of it
// "the [more | less] W one is {c}" at t[k], of the pair {a}, {b} said before it: the pair, the
// one with more of the word first
std::optional<Compared> NamedOfPairAt(const Tokens& t, size_t k, size_t end, size_t from,
                                      const std::string& a, const std::string& b) {
  static const char* const kNouns[] = {"one", "object", "image", "picture", "item", "thing"};
  bool less = k < end && t[k].Is("less");
  if (k < end && (less || t[k].Is("more"))) ++k;
  if (k + 2 >= end || !IsNewWord(t[k])) return std::nullopt;
  size_t w = k++;
  if (IsWordOf(t[k], kNouns)) ++k;
  if (k + 1 >= end || !IsWordOf(t[k], kComparisonVerbs) || !t[k + 1].IsPlaceholder()) {
    return std::nullopt;
  }
  const std::string& named = t[k + 1].text;
  if (named != a && named != b) return std::nullopt;
  return ComparedPair(from, k + 2, t[w].text, named, named == a ? b : a, less);
}

std::optional<Compared> PairThenRuleAt(const Tokens& t, size_t i, size_t end) {
  static const char* const kOpeners[] = {"between", "of", "for", "among", "compare", "comparing"};
  static const char* const kBefore[] = {"the", "again", "here", "also"};
  // the pair's first image: after the opener, or first itself ("Compare: {a} vs {b}, the first is
  // W", the opener before a colon or left out)
  size_t a = IsWordOf(t[i], kOpeners) ? i + 1 : i;
  if (a + 3 >= end || !t[a].IsPlaceholder() ||
      !(IsWordOf(t[a + 1], kPairJoiners) || t[a + 1].IsPunct(',')) || !t[a + 2].IsPlaceholder()) {
    return std::nullopt;
  }
  size_t k = a + 3;
  while (k < end && (t[k].kind == Token::Kind::kPunct || IsWordOf(t[k], kBefore))) ++k;
  if (std::optional<Compared> named = NamedOfPairAt(t, k, end, i, t[a].text, t[a + 2].text)) {
    return named;  // "between {a} and {b}, the daxer one is {a}"
  }
  std::optional<Compared> rule = k < end ? OrderRuleAt(t, k, end) : std::nullopt;
  if (!rule) return std::nullopt;
  return ComparedPair(i, rule->to, rule->word, t[a].text, t[a + 2].text, rule->less);
}

// "daxer: {a} more than {b}, {c} more than {d}": the word said before a colon, then its pairs
std::optional<Compared> WordThenPairsAt(const Tokens& t, size_t i, size_t end) {
  if (i + 5 >= end || !IsNewWord(t[i]) || !t[i + 1].IsPunct(':') || !t[i + 2].IsPlaceholder()) {
    return std::nullopt;
  }
  bool less = t[i + 3].Is("less");
  bool than = (less || t[i + 3].Is("more")) && t[i + 4].Is("than");
  if (!than || !t[i + 5].IsPlaceholder()) return std::nullopt;
  return ComparedPair(i, i + 6, t[i].text, t[i + 2].text, t[i + 5].text, less);
}

// "{c} and {d}" at t[i], continuing the comparison `last` in its direction
std::optional<Compared> PairAt(const Tokens& t, size_t i, size_t end, const Compared& last) {
  if (i + 2 >= end || !t[i].IsPlaceholder()) return std::nullopt;
  // "and {c} compared to {d}", "also {c} more than {d}"
  bool more_than =
      i + 3 < end && (t[i + 1].Is("more") || t[i + 1].Is("less")) && t[i + 2].Is("than");
  size_t joiner = more_than ? 2 : IsWordOf(t[i + 1], kPairJoiners) ? 1 : ThanAt(t, i + 1);
  size_t b = i + 1 + joiner;
  if (joiner == 0 || b >= end || !t[b].IsPlaceholder()) return std::nullopt;
  bool reversed = more_than && t[i + 1].Is("less");
  return ComparedPair(i, b + 1, last.word, t[i].text, t[b].text, last.less != reversed);
}

// whether [from, to) says nothing but what leads in to, joins or continues comparisons by `word`
bool OnlyComparisonWords(const Tokens& t, size_t from, size_t to, const std::string& word) {
  for (size_t i = from; i < to; ++i) {
    bool says_nothing = t[i].kind == Token::Kind::kPunct || t[i].Is(word.c_str()) ||
                        IsWordOf(t[i], kComparisonWords);
    if (!says_nothing) return false;
  }
  return true;
}

// the comparisons of the sentence [from, end) and the pairs that continue them ("same for {c}
// and {d}", "so is {c} than {d}", "{c} than {d}"), each said after nothing but comparison words;
// `last` is the comparison before the sentence, if any
std::vector<Compared> SentenceComparisons(const Tokens& t, size_t from, size_t end,
                                          std::optional<Compared> last) {
  std::vector<Compared> out;
  size_t gap = from;  // where the words since the last comparison or pair start
  for (size_t i = from; i < end; ++i) {
    std::optional<Compared> c = ComparisonAt(t, i, end);
    if (!c) c = ComparedFirstAt(t, i, end);
    if (!c) c = ContrastAt(t, i, end);
    if (!c) c = PairThenRuleAt(t, i, end);
    if (!c) c = WordThenPairsAt(t, i, end);
    if (!c) c = OrderRuleAt(t, i, end);
    if (!c && last && OnlyComparisonWords(t, gap, i, last->word)) c = PairAt(t, i, end, *last);
    if (!c) continue;
    out.push_back(*c);
    last = c;
    i = c->to - 1;
    gap = c->to;
  }
  return out;
}

// what the sentence [from, next) says besides its comparisons `found`: each stretch between them
// that says more than comparison words, without the joiners that open it
Tokens BesidesComparisons(const Tokens& t, size_t from, size_t next,
                          const std::vector<Compared>& found) {
  Tokens out;
  const std::string& word = found[0].word;
  auto keep = [&](size_t a, size_t b, bool before_comparison) {
    if (OnlyComparisonWords(t, a, b, word)) return;
    while (a < b && (t[a].kind == Token::Kind::kPunct || IsWordOf(t[a], kAfterComparisons))) ++a;
    // the lead-in that ends a stretch before comparisons, after its last mark: "a blicket is
    // {y}, and kobar compares two things:"
    size_t end = b;
    while (before_comparison && end > a && t[end - 1].kind == Token::Kind::kPunct) --end;
    size_t mark = end;
    while (before_comparison && mark > a && t[mark - 1].kind != Token::Kind::kPunct) --mark;
    if (before_comparison && mark > a && OnlyComparisonWords(t, mark, end, word)) b = mark - 1;
    if (a >= b) return;
    // "dax means {x} and zup means {y} and {a} is W than {b} so put ...": the stretches kept stay
    // apart, so that what defines and what asks do not run into one clause
    if (!out.empty() && out.back().kind != Token::Kind::kPunct) {
      out.push_back({Token::Kind::kPunct, ","});
    }
    out.insert(out.end(), t.begin() + a, t.begin() + b);
  };
  size_t at = from;
  for (const Compared& c : found) {
    keep(at, c.from, /*before_comparison=*/true);
    at = c.to;
  }
  keep(at, next, /*before_comparison=*/false);
  if (!out.empty() && !out.back().EndsSentence() && next > from && t[next - 1].EndsSentence()) {
    out.push_back(t[next - 1]);
  }
  return out;
}

// whether the sentence [from, next) only leads in to the comparisons ("Here's what kobar means.")
bool LeadsIn(const Tokens& t, size_t from, size_t next, const std::string& word) {
  return Placeholders(t, from, next).empty() && OnlyComparisonWords(t, from, next, word) &&
         std::any_of(t.begin() + from, t.begin() + next,
                     [&](const Token& x) { return x.Is(word.c_str()); });
}

// "[So] which {x} is [the] [less | more] W [one]?" at the sentence [from, next): the object a
// question asks for, said before the put that names it by a pronoun ("Put that one into ...")
bool AsksWhich(const Tokens& t, size_t from, size_t next, const std::string& word, Tokens* chosen,
               bool* less) {
  size_t i = from;
  while (i < next && IsWordOf(t[i], kAfterComparisons)) ++i;
  if (i + 3 >= next || !t[i].Is("which") || !t[next - 1].IsPunct('?')) return false;
  size_t verb = i + 1;
  while (verb < next && !IsWordOf(t[verb], kComparisonVerbs)) ++verb;
  size_t w = verb + 1;
  if (w < next && t[w].Is("the")) ++w;
  bool said_less = w < next && t[w].Is("less");
  if (w < next && (said_less || t[w].Is("more"))) ++w;
  if (verb == i + 1 || w >= next || !t[w].Is(word.c_str())) return false;
  *chosen = Tokens(t.begin() + i + 1, t.begin() + verb);
  *less = said_less;
  return true;
}

// the first pronoun of the sentence [from, next) ("that one", "it") made the object `chosen`
void ChosenForPronoun(Tokens& t, size_t from, size_t next, Tokens& chosen) {
  static const char* const kPronouns[] = {"it", "that", "this", "one"};
  for (size_t i = from; i < next; ++i) {
    if (!IsWordOf(t[i], kPronouns)) continue;
    size_t end =
        (t[i].Is("that") || t[i].Is("this")) && i + 1 < next && t[i + 1].Is("one") ? i + 2 : i + 1;
    Tokens said = chosen;
    if (!said[0].IsPlaceholder()) said.insert(said.begin(), {Token::Kind::kWord, "the"});
    t.erase(t.begin() + static_cast<long>(i), t.begin() + static_cast<long>(end));
    t.insert(t.begin() + static_cast<long>(i), said.begin(), said.end());
    chosen.clear();
    return;
  }
}

}  // namespace

Tokens TakeComparisons(const Tokens& t, Comparisons* out, bool* less) {
  Tokens kept;
  std::optional<Compared> last;
  for (size_t from = 0; from < t.size();) {
    size_t end = SentenceEnd(t, from), next = std::min(end + 1, t.size());
    std::vector<Compared> found = SentenceComparisons(t, from, end, last);
    for (const Compared& c : found) {
      if (!out->word.empty() && c.word != out->word) {
        CannotRead("its examples compare by two words, '" + out->word + "' and '" + c.word + "'");
      }
      out->word = c.word;
      if (!c.pair.first.empty()) out->pairs.push_back(c.pair);  // a rule has no pair of its own
    }
    if (found.empty()) {
      kept.insert(kept.end(), t.begin() + from, t.begin() + next);
    } else {
      Tokens besides = BesidesComparisons(t, from, next, found);
      kept.insert(kept.end(), besides.begin(), besides.end());
      last = found.back();
    }
    from = next;
  }
  if (out->word.empty()) return t;
  Tokens used;
  bool uses = false;
  Tokens chosen;  // the object a question chose ("Which {x} is kobar? Put it into ...")
  for (size_t from = 0; from < kept.size();) {
    size_t next = std::min(SentenceEnd(kept, from) + 1, kept.size());
    if (AsksWhich(kept, from, next, out->word, &chosen, less)) {
      uses = true;
      from = next;
      continue;
    }
    if (!chosen.empty()) {
      ChosenForPronoun(kept, from, next, chosen);
      next = std::min(SentenceEnd(kept, from) + 1, kept.size());
    }
    for (size_t i = LeadsIn(kept, from, next, out->word) ? next : from; i < next; ++i) {
      const Token& x = kept[i];
      if (!x.Is(out->word.c_str())) {
        used.push_back(x);
        continue;
      }
      uses = true;
      if (!used.empty() && (used.back().Is("less") || used.back().Is("more"))) {
        *less = used.back().Is("less");
        used.pop_back();
      } else if (used.size() >= 2 && (used.back().Is("as") || used.back().Is("so")) &&
                 used[used.size() - 2].Is("not")) {
        *less = true;  // "the {dragged_obj} that is not as kobar"
        used.resize(used.size() - 2);
      }
    }
    from = next;
  }
  if (!uses) CannotRead("its examples show what '" + out->word + "' means, but it does not use it");
  return used;
}

namespace {

// whether t[i] is a word the reader does not know said as a comparison: "is [more | less] W
// than", "are W than", "is W compared to", "as W as"
bool ComparesBy(const Tokens& t, size_t i) {
  if (i == 0 || i + 1 >= t.size() || !IsNewWord(t[i])) return false;
  if (t[i - 1].Is("as") && t[i + 1].Is("as")) return true;
  size_t verb = i - 1;
  if (verb > 0 && (t[verb].Is("more") || t[verb].Is("less"))) --verb;
  while (verb > 0 && IsWordOf(t[verb], kDegreeWords)) --verb;
  return (IsWordOf(t[verb], kComparisonVerbs) || t[verb].Is("are")) && ThanAt(t, i + 1) > 0;
}

}  // namespace

// "{a} is kobar than {b}": a comparison by a word the reader does not know that is not between
// two images, or not in a way it reads ("{a} is as kobar as {b}", "{a} and {c} are kobar than
// {b} and {d}"), so nothing shows what it means; a program that ignored it would pick either
// object
void RefuseUnknownComparisons(const Tokens& t) {
  for (size_t i = 1; i + 1 < t.size(); ++i) {
    if (ComparesBy(t, i)) {
      CannotRead("it compares objects by '" + t[i].text +
                 "', a word it does not know, and no example images show what it means");
    }
  }
}

// a put of the object the compared word fits (or, with "less", does not): the examples' pairs
// show what the word means, and the object to move is one of the dragged image's shape
void ComparedPut(const Comparisons& compared, bool less, Reading& r) {
  if (r.family != Family::kPut) {
    CannotRead("it shows what '" + compared.word + "' means but does not ask to put the " +
               compared.word + " object into a base");
  }
  if (r.objects["dragged_obj"].kind != ObjectRef::Kind::kPlaceholder) {
    CannotRead("the object to compare by '" + compared.word + "' must be shown as an image");
  }
  r.family = Family::kNovelAdj;
  r.demos = compared.pairs;
  r.less = less;
}

const FamilySpec& NovelAdjFamily() {
  static const FamilySpec spec = {Family::kNovelAdj,
                                  "novel_adj",
                                  "novel_adj",
                                  "novel_adj.py",
                                  nullptr,
                                  &Examples,
                                  "put by a defined adjective",
                                  0,
                                  nullptr,
                                  nullptr};
  return spec;
}

}  // namespace i2a::llm::internal
