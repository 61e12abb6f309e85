// twist (09): turn every object of a texture by the angle examples show, not say: how far the
// object of each (before, after) example turned, the median of them.
#include "i2a/llm/families/family_specs.h"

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

}  // namespace

const FamilySpec& TwistFamily() {
  static const FamilySpec spec = {Family::kTwist, "twist", "twist", "twist.py", nullptr, &Examples};
  return spec;
}

}  // namespace i2a::llm::internal
