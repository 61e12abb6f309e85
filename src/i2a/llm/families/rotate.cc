// rotate (03): an object by an angle, clockwise seen from above; <<imports>> brings `math` in
// when the angle is written in radians.
#include "i2a/llm/families/family_specs.h"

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

}  // namespace

const FamilySpec& RotateFamily() {
  static const FamilySpec spec = {Family::kRotate,      "rotate", "rotate", "rotate.py",
                                  "rotate_pointing.py", &Examples};
  return spec;
}

}  // namespace i2a::llm::internal
