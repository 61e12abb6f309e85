// novel_adj (06, 08): put the object a made-up adjective, shown by examples, fits. The first
// object of each example pair has it and the second lacks it. A colour word (lighter, darker)
// shows as a difference in lightness, each pair's as a share of its sum; a height word (taller,
// shorter) does not show in the example images, which are top views, and then which of the two
// objects it fits is a guess.
#include "i2a/llm/families/family_specs.h"

namespace i2a::llm::internal {
namespace {

std::vector<Example> Examples(const std::string& modality) {
  if (modality != "multi") return {};
  return {{Family::kNovelAdj,
           Naming::kQuery,
           "This is a dax {dragged_obj}. This is a blicket {base_obj}. {demo_blicker_obj_1} is "
           "kobar than {demo_less_blicker_obj_1}. {demo_blicker_obj_2} is kobar than "
           "{demo_less_blicker_obj_2}. {demo_blicker_obj_3} is kobar than "
           "{demo_less_blicker_obj_3}. Put the less kobar dax into the blicket.",
           0,
           {{"dragged_obj", TemplateRef("dragged_obj")},
            {"base_obj", TemplateRef("base_obj")},
            {"demos", DemosSlot({{"demo_blicker_obj_1", "demo_less_blicker_obj_1"},
                                 {"demo_blicker_obj_2", "demo_less_blicker_obj_2"},
                                 {"demo_blicker_obj_3", "demo_less_blicker_obj_3"}})},
            {"less", "True"}},
           "novel_adj_and_noun"}};
}

}  // namespace

const FamilySpec& NovelAdjFamily() {
  static const FamilySpec spec = {Family::kNovelAdj, "novel_adj", "novel_adj",
                                  "novel_adj.py",    nullptr,     &Examples};
  return spec;
}

}  // namespace i2a::llm::internal
