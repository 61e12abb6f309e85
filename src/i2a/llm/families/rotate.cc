// rotate (03): an object by an angle, clockwise seen from above; <<imports>> brings `math` in
// when the angle is written in radians.
#include "i2a/llm/angles.h"
#include "i2a/llm/families/family_specs.h"
#include "i2a/llm/families/readings.h"
#include "i2a/llm/object_phrases.h"

namespace i2a::llm::internal {
namespace {

std::vector<Example> Examples(const std::string& modality) {
  if (modality == "text") {
    return {
        {Family::kRotate,
         Naming::kQuery,
         "Rotate the green letter G 120 degrees.",
         0,
         {{"imports", ""}, {"dragged_obj", "'the green letter G'"}, {"angle", "120"}}},
        {Family::kRotate,
         Naming::kQuery,
         "Spin the tiger letter M 0.5 radians anticlockwise.",
         0,
         {{"imports", "import math\n"},
          {"dragged_obj", "'the tiger letter M'"},
          {"angle", "-math.degrees(0.5)"}}},
    };
  }
  if (modality == "pointing") {
    return {{Family::kRotate,
             Naming::kPointing,
             "Rotate this object 150 degrees.",
             1,
             {{"imports", ""}, {"dragged_obj", "0"}, {"angle", "150"}}}};
  }
  return {{Family::kRotate,
           Naming::kQuery,
           "Rotate the {dragged_obj} 90 degrees.",
           0,
           {{"imports", ""}, {"dragged_obj", TemplateRef("dragged_obj")}, {"angle", "90"}}}};
}

Reading ReadRotate(const Tokens& t, size_t verb, int clicks) {
  size_t end = SentenceEnd(t, verb);
  size_t angle_at = end;
  std::optional<Angle> angle = FindAngle(t, verb + 1, end, &angle_at);
  if (!angle) CannotRead("it does not say by how much to rotate (an angle in degrees or radians)");
  size_t object_end = angle_at;
  for (size_t i = verb + 1; i < angle_at; ++i) {
    if (t[i].Is("by") || t[i].Is("clockwise") || t[i].Is("anticlockwise") ||
        t[i].Is("counterclockwise") || t[i].Is("counter") || t[i].Is("anti")) {
      object_end = i;
      break;
    }
  }
  Reading r;
  r.family = Family::kRotate;
  r.angle = *angle;
  ObjectReader objects(t, clicks);
  r.objects["dragged_obj"] = objects.Read(verb + 1, object_end, "dragged_obj");
  objects.CheckEveryClickUsed();
  return r;
}

bool Claims(const Cues& c) { return c.rotates; }

Reading Read(const Cues& c) { return ReadRotate(c.t, *c.rotate, c.clicks); }

}  // namespace

const FamilySpec& RotateFamily() {
  static const FamilySpec spec = {
      Family::kRotate, "rotate", "rotate", "rotate.py", "rotate_pointing.py",
      &Examples,       "rotate", 8,        &Claims,     &Read};
  return spec;
}

}  // namespace i2a::llm::internal
