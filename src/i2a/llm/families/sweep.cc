// sweep (12, 13): push some objects of a texture into the three-sided rectangle (open towards
// the objects) without the pushed ones reaching the line: just inside the open side when the
// line crosses the rectangle (or, drawn over it, is one mask with it), else into its middle. A
// straight push that would carry an object over the line goes round the line's nearer end by a
// lane beside it. Objects whose ways meet fewer others go first; after each push the robot
// looks again, since a push moves the object away from the mask it was found by.
#include "i2a/llm/families/family_specs.h"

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

}  // namespace

const FamilySpec& SweepFamily() {
  static const FamilySpec spec = {Family::kSweep, "sweep", "sweep_without_exceeding",
                                  "sweep.py",     nullptr, &Examples};
  return spec;
}

}  // namespace internal
}  // namespace i2a::llm
