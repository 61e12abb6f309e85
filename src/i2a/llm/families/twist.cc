// twist (09): turn every object of a texture by the angle examples show, not say: how far the
// object of each (before, after) example turned, the median of them.
#include <algorithm>

#include "i2a/llm/families/family_specs.h"
#include "i2a/llm/families/frame_parts.h"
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

// ---- the twist frame: a rotation shown by pairs of before and after images, said again as
// twist's sentence ----

namespace {

bool IsBefore(const Token& x) { return x.IsPlaceholder() && x.text.rfind("before", 0) == 0; }

// pairs of before and after images, and a rotate verb (the angle is not said)
bool FrameAsks(const frames::Reader& r) {
  const Tokens& t = r.tokens();
  return std::any_of(t.begin(), t.end(), &IsBefore) && r.Has(frames::Frame::kRotate);
}

// each before image and the image after it, and the texture of the last rotation's objects
std::string FrameSays(const frames::Reader& r, Rephrasing& out) {
  const Tokens& t = r.tokens();
  std::string examples, texture;
  size_t last_example = 0;
  for (size_t i = 0; i < t.size(); ++i) {
    if (!IsBefore(t[i])) continue;
    size_t k = i + 1;
    while (k < t.size() && !t[k].IsPlaceholder()) ++k;
    if (k == t.size()) CannotRead("its twist example {" + t[i].text + "} has no after image");
    examples += " from {" + t[i].text + "} to {" + t[k].text + "}.";
    last_example = k;
  }
  for (auto c = r.clauses().rbegin(); c != r.clauses().rend() && texture.empty(); ++c) {
    if (c->frame == frames::Frame::kRotate && !c->object.empty()) {
      texture = frames::CatalogueText(t, c->object);
    }
  }
  // "... do the same to all red objects": the objects named in words after the examples
  for (auto c = r.clauses().rbegin(); c != r.clauses().rend() && texture.empty(); ++c) {
    if (c->span.from < last_example) break;
    for (const frames::Phrase* p : {&c->target, &c->object}) {
      if (texture.empty() && p->kind == frames::Phrase::Kind::kWords) {
        texture = frames::CatalogueText(t, *p);
      }
    }
  }
  if (texture.empty()) {
    out.question = "which objects should be twisted (their colour or texture)?";
    return "";
  }
  out.reading = "twist: objects of texture '" + texture + "', examples" + examples;
  return "\"twist\" is defined as rotating object a specific angle. for examples:" + examples +
         " now twist all " + texture + " objects.";
}

constexpr frames::Part kFramePart = {{}, {}, 20, &FrameAsks, &FrameSays};

}  // namespace

const FamilySpec& TwistFamily() {
  static const FamilySpec spec = {Family::kTwist, "twist",   "twist",    "twist.py",
                                  nullptr,        &Examples, "twist",    1,
                                  &Claims,        &Read,     &kFramePart};
  return spec;
}

}  // namespace i2a::llm::internal
