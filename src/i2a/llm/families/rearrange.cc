// rearrange (04): the objects to a goal scene seen by the same camera, whose masks mark the
// places; objects not in the scene go out of the way first.
#include "i2a/llm/families/family_specs.h"

namespace i2a::llm::internal {
namespace {

std::vector<Example> Examples(const std::string& modality) {
  if (modality != "multi") return {};
  return {{Family::kRearrange,
           Naming::kQuery,
           "Rearrange to this {scene}.",
           0,
           {{"scene", TemplateRef("scene")}}}};
}

}  // namespace

const FamilySpec& RearrangeFamily() {
  static const FamilySpec spec = {Family::kRearrange, "rearrange", "rearrange",
                                  "rearrange.py",     nullptr,     &Examples};
  return spec;
}

}  // namespace i2a::llm::internal
