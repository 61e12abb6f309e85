// old_neighbour (16): an object into a base, then the one that stood beside it. The old
// neighbour is the nearest other object ahead in the direction (within 45 degrees of it), from
// where the dragged object stood before anything moved.
#include "i2a/llm/families/family_specs.h"

namespace i2a::llm::internal {
namespace {

std::vector<Example> Examples(const std::string& modality) {
  if (modality == "text") {
    return {{Family::kOldNeighbour,
             Naming::kQuery,
             "First put the red swirl block into the green bowl then put the object that was "
             "previously at its west into the same green bowl.",
             0,
             {{"dragged_obj", "'the red swirl block'"},
              {"base_obj", "'the green bowl'"},
              {"direction", "'west'"}}}};
  }
  if (modality == "pointing") return {};
  return {{Family::kOldNeighbour,
           Naming::kQuery,
           "First put {dragged_obj} into {base_obj} then put the object that was previously at "
           "its north into the same {base_obj}.",
           0,
           {{"dragged_obj", TemplateRef("dragged_obj")},
            {"base_obj", TemplateRef("base_obj")},
            {"direction", "'north'"}}}};
}

}  // namespace

const FamilySpec& OldNeighbourFamily() {
  static const FamilySpec spec = {Family::kOldNeighbour, "old_neighbour", "manipulate_old_neighbor",
                                  "old_neighbour.py",    nullptr,         &Examples};
  return spec;
}

}  // namespace i2a::llm::internal
