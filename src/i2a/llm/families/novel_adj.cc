// novel_adj (06, 08): put the object a made-up adjective, shown by examples, fits. The first
// object of each example pair has it and the second lacks it. A height word (taller, shorter)
// shows in the front views as a difference in height (MaskHeight), a colour word (lighter,
// darker) from above as a difference in lightness (MaskColor), each pair's as a share of its
// sum; the larger of the two says which the word is, and its sign which end of it.
#include <algorithm>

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

const char* const kComparisonVerbs[] = {"is", "looks", "seems", "appears"};

// the word of [from, to) when it is "{a} is [more] <word> than {b}", the word being none the
// reader knows; "" otherwise
std::string ComparisonWord(const Tokens& t, size_t from, size_t to) {
  size_t w = from + 2;
  if (w < to && t[w].Is("more")) ++w;
  bool form = w + 3 == to && t[from].kind == Token::Kind::kPlaceholder &&
              IsWordOf(t[from + 1], kComparisonVerbs) && t[w].kind == Token::Kind::kWord &&
              t[w + 1].Is("than") && t[w + 2].kind == Token::Kind::kPlaceholder;
  return form && !KnownWords().count(t[w].text) ? t[w].text : "";
}

}  // namespace

// takes the comparison sentences out of `t` into `*out`, and the word (with a "less" or "more"
// before it, "less" setting `*less`) out of the sentences that use it
Tokens TakeComparisons(const Tokens& t, Comparisons* out, bool* less) {
  Tokens rest;
  for (size_t from = 0; from < t.size();) {
    size_t end = SentenceEnd(t, from), next = std::min(end + 1, t.size());
    std::string word = ComparisonWord(t, from, end);
    if (word.empty()) {
      rest.insert(rest.end(), t.begin() + from, t.begin() + next);
    } else if (!out->word.empty() && word != out->word) {
      CannotRead("its examples compare by two words, '" + out->word + "' and '" + word + "'");
    } else {
      out->word = word;
      out->pairs.push_back({t[from].text, t[end - 1].text});
    }
    from = next;
  }
  if (out->word.empty()) return t;
  Tokens used;
  bool uses = false;
  for (const Token& x : rest) {
    if (!x.Is(out->word.c_str())) {
      used.push_back(x);
      continue;
    }
    uses = true;
    if (!used.empty() && (used.back().Is("less") || used.back().Is("more"))) {
      *less = used.back().Is("less");
      used.pop_back();
    }
  }
  if (!uses) CannotRead("its examples show what '" + out->word + "' means, but it does not use it");
  return used;
}

// "{a} is kobar than {b}": a comparison by a word the reader does not know that is not between
// two images, so nothing shows what it means; a program that ignored it would pick either object
void RefuseUnknownComparisons(const Tokens& t) {
  for (size_t i = 1; i + 1 < t.size(); ++i) {
    if (t[i - 1].Is("is") && t[i].kind == Token::Kind::kWord && t[i + 1].Is("than") &&
        !KnownWords().count(t[i].text)) {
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
