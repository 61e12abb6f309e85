// sweep (12, 13): push some objects of one look into a zone without the pushed ones touching a
// line. The program reads everything from the masks: the objects of the swept object's mean
// colour (a small object's texture blurs in the top view), the zone's open side (from the mask's
// centroid towards its box's centre), and whether the line lies across the zone (or, drawn over
// it, is one mask with it: the places are then just inside the open side) or outside it (the
// places are then in its middle). Each object goes to a free place by PlanPush, the API's motion
// planning round the line's mask and past the other objects; after each object the robot looks
// again.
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
