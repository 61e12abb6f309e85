// rearrange_restore (05): rearrange to a goal scene as rearrange.py does, then look again and
// bring each moved object back to where it stood at the start.
#include "i2a/llm/families/family_specs.h"

namespace i2a::llm::internal {
namespace {

std::vector<Example> Examples(const std::string& modality) {
  if (modality != "multi") return {};
  return {{Family::kRearrangeRestore,
           Naming::kQuery,
           "Rearrange objects to this setup {scene} and then restore.",
           0,
           {{"scene", TemplateRef("scene")}}}};
}

}  // namespace

const FamilySpec& RearrangeRestoreFamily() {
  static const FamilySpec spec = {Family::kRearrangeRestore,
                                  "rearrange_restore",
                                  "rearrange_then_restore",
                                  "rearrange_restore.py",
                                  nullptr,
                                  &Examples,
                                  "rearrange then restore",
                                  0,
                                  nullptr,
                                  nullptr};
  return spec;
}

}  // namespace i2a::llm::internal
