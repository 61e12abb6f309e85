// twist (09): turn every object of a texture by the angle examples show, not say: how far the
// object of each (before, after) example turned, the median of them.
#include "i2a/llm/families/family_specs.h"
#include "i2a/llm/families/readings.h"
#include "i2a/llm/lexicon.h"
#include "i2a/llm/object_phrases.h"

namespace i2a::llm::internal {
namespace {

std::vector<Example> Examples(const std::string& modality) {
  if (modality != "multi") return {};
  return {{Family::kTwist,
           Naming::kQuery,
           "\"Twist\" is defined as rotating object a specific angle. For examples: From "
           "{before_twist_1} to {after_twist_1}. From {before_twist_2} to {after_twist_2}. From "
           "{before_twist_3} to {after_twist_3}. Now twist all red objects.",
           0,
           {{"demos", DemosSlot({{"before_twist_1", "after_twist_1"},
                                 {"before_twist_2", "after_twist_2"},
                                 {"before_twist_3", "after_twist_3"}})},
            {"dragged_texture", "'red objects'"}}}};
}

bool Claims(const Cues& c) { return c.twists; }

// '"Twist" is defined as rotating object a specific angle. For examples: From {before_twist_1}
// to {after_twist_1}. ... Now twist all red objects.': the placeholders in pairs are the
// examples, and the words after the last rotate verb name the objects' texture
Reading Read(const Cues& c) {
  const Tokens& t = c.t;
  std::vector<std::string> shown = Placeholders(t, 0, t.size());
  if (shown.size() % 2 != 0) CannotRead("its examples are not pairs of before and after images");
  Reading r;
  r.family = Family::kTwist;
  for (size_t i = 0; i < shown.size(); i += 2) r.demos.push_back({shown[i], shown[i + 1]});
  size_t verb = t.size();
  for (size_t i = 0; i < t.size(); ++i) {
    if (IsWordOf(t[i], lexicon::kRotateVerbs)) verb = i;
  }
  size_t from = verb + 1, end = SentenceEnd(t, verb);
  while (from < end && IsWordOf(t[from], lexicon::kAllWords)) ++from;
  ObjectRef objects = ObjectReader(t, 0).Read(from, end, "dragged_obj");
  if (objects.kind != ObjectRef::Kind::kText) {
    CannotRead("the objects to twist must be named by their texture in words");
  }
  r.dragged_texture = objects.text.substr(4);  // without "the "
  return r;
}

}  // namespace

const FamilySpec& TwistFamily() {
  static const FamilySpec spec = {Family::kTwist, "twist", "twist", "twist.py", nullptr,
                                  &Examples,      "twist", 1,       &Claims,    &Read};
  return spec;
}

}  // namespace i2a::llm::internal
