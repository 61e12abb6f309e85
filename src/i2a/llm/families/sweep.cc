// sweep (12, 13): push some objects of one look into a zone without the pushed ones touching a
// line. The program reads everything from the masks: the objects of the swept object's mean
// colour (a small object's texture blurs in the top view), the zone's open side (from the mask's
// centroid towards its box's centre), and whether the line lies across the zone (or, drawn over
// it, is one mask with it: the places are then just inside the open side) or outside it (the
// places are then in its middle). Each object goes to a free place by PlanPush, the API's motion
// planning round the line's mask and past the other objects; after each object the robot looks
// again.
#include <algorithm>
#include <cmath>

#include "i2a/llm/angles.h"
#include "i2a/llm/families/family_specs.h"
#include "i2a/llm/families/readings.h"
#include "i2a/llm/lexicon.h"
#include "i2a/llm/object_phrases.h"

namespace i2a::llm {

std::string CountSlot(int count) { return std::to_string(count); }

namespace internal {
namespace {

std::vector<Example> Examples(const std::string& modality) {
  if (modality == "text") {
    return {{Family::kSweep,
             Naming::kQuery,
             "Sweep all red small blocks into the blue three-sided rectangle without exceeding "
             "the green line.",
             0,
             {{"swept_obj", "'the red small block'"},
              {"bounds", "'the blue three-sided rectangle'"},
              {"constraint", "'the green line'"},
              {"count", CountSlot(0)}}}};
  }
  if (modality == "pointing") return {};
  return {{Family::kSweep,
           Naming::kQuery,
           "Sweep any {swept_obj} into {bounds} without exceeding {constraint}.",
           0,
           {{"swept_obj", TemplateRef("swept_obj")},
            {"bounds", TemplateRef("bounds")},
            {"constraint", TemplateRef("constraint")},
            {"count", CountSlot(1)}}}};
}

const char* const kSweepAll[] = {"all", "every", "each"};

// a plural object description names its singular: "the red small blocks" -> "the red small
// block"
std::string Singular(const std::string& text) {
  size_t last = text.rfind(' ') + 1;
  std::string word = text.substr(last);
  bool plural = word.size() > 1 && word.back() == 's' &&
                CatalogueWords().count(word.substr(0, word.size() - 1)) > 0;
  return plural ? text.substr(0, text.size() - 1) : text;
}

// "Sweep {det} {swept_obj} into {bounds} without exceeding {constraint}.": how many (all, any,
// one of, two ...) right after the verb, the objects up to the preposition, the zone up to
// "without", and the line after the word for how it is kept clear
Reading ReadSweep(const Tokens& t, size_t verb, int clicks) {
  if (clicks > 0) CannotRead("a sweep names its objects, zone and line, not by pointing");
  size_t end = SentenceEnd(t, verb);
  Reading r;
  r.family = Family::kSweep;
  size_t from = verb + 1;
  bool all = false;
  int count = 0;
  for (; from < end; ++from) {
    size_t used = 0;
    std::optional<double> n = t[from].kind == Token::Kind::kNumber
                                  ? std::optional<double>(t[from].number)
                                  : NumberInWords(t, from, &used);
    if (IsWordOf(t[from], kSweepAll)) {
      all = true;
    } else if (n && *n >= 1 && *n == std::floor(*n)) {
      count = static_cast<int>(*n);
    } else if (IsWordOf(t[from], lexicon::kSweepOne)) {
      count = std::max(count, 1);
    } else if (!t[from].Is("of") && !t[from].Is("the")) {
      break;
    }
  }
  r.count = all ? 0 : count;
  std::optional<size_t> prep = FindWord(t, lexicon::kPrepositions, from, end);
  if (!prep) CannotRead("it does not say where to sweep the objects (into ...)");
  std::optional<size_t> without = std::nullopt;
  for (size_t i = *prep; i < end && !without; ++i) {
    if (t[i].Is("without") ||
        (t[i].Is("not") && i + 1 < end && IsWordOf(t[i + 1], lexicon::kSweepLimits))) {
      without = i;
    }
  }
  if (!without)
    CannotRead("it does not say which line the objects must keep clear of (without ...)");
  std::optional<size_t> limit = FindWord(t, lexicon::kSweepLimits, *without, end);
  if (!limit) CannotRead("it does not say how the objects keep clear of the line (exceeding ...)");
  ObjectReader objects(t, 0);
  ObjectRef swept = objects.Read(from, *prep, "dragged_obj");
  if (swept.kind == ObjectRef::Kind::kText) swept.text = Singular(swept.text);
  r.objects["swept_obj"] = swept;
  r.objects["bounds"] = objects.Read(*prep + 1, *without, "base_obj");
  r.objects["constraint"] = objects.Read(*limit + 1, end, "base_obj");
  return r;
}

bool Claims(const Cues& c) { return c.sweep && !c.put; }

Reading Read(const Cues& c) { return ReadSweep(c.t, *c.sweep, c.clicks); }

}  // namespace

const FamilySpec& SweepFamily() {
  static const FamilySpec spec = {Family::kSweep, "sweep", "sweep_without_exceeding",
                                  "sweep.py",     nullptr, &Examples,
                                  "sweep",        2,       &Claims,
                                  &Read};
  return spec;
}

}  // namespace internal
}  // namespace i2a::llm
