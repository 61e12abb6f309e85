// put_in_order (17): an object into one base then another, then (maybe) back into the one it
// started in; picking at a base's location takes the object lying in it. Its verify() looks
// again for the object inside the base it should end in (for a restore, the one it started in,
// or the place it lay when main() saw no base holding it), and says not done when a pick held
// nothing (for a restore, an object that never moved lies in its last base).
#include "i2a/llm/families/family_specs.h"

namespace i2a::llm {

// back to the centre of the base it started in, not to where the object lay (one leaning on a
// bowl's wall lay off the centre); to where it lay when no base was seen holding it
std::string RestoreSlot(bool restore) {
  return restore ? "    # back into its start base\n"
                   "    home = Pixel2Loc(obj=seen.setdefault('start', masks[dragged_obj]), "
                   "masks=masks)\n"
                   "    actions.append(PickPlace(pick=loc2, place=home, bounds=BOUNDS))"
                 : "";
}

std::string LastBaseSlot(bool restore) {
  return restore ? "    last = seen['start']" : "    last = seen['last']";
}

namespace internal {
namespace {

std::vector<Example> Examples(const std::string& modality) {
  if (modality == "text") {
    return {{Family::kPutInOrder,
             Naming::kQuery,
             "Put the polka dot block into the cyan bowl then the wooden bowl. Finally restore "
             "it into its original container.",
             0,
             {{"dragged_obj", "'the polka dot block'"},
              {"base_obj_1", "'the cyan bowl'"},
              {"base_obj_2", "'the wooden bowl'"},
              {"restore", RestoreSlot(true)},
              {"last_base", LastBaseSlot(true)}}}};
  }
  if (modality == "pointing") {
    return {{Family::kPutInOrder,
             Naming::kPointing,
             "Put this object into this one then that one. Finally restore it into its original "
             "container.",
             3,
             {{"dragged_obj", "0"},
              {"base_obj_1", "1"},
              {"base_obj_2", "2"},
              {"restore", RestoreSlot(true)},
              {"last_base", LastBaseSlot(true)}}}};
  }
  return {{Family::kPutInOrder,
           Naming::kQuery,
           "Put {dragged_obj} into {base_obj_1} then {base_obj_2}. Finally restore it into its "
           "original container.",
           0,
           {{"dragged_obj", TemplateRef("dragged_obj")},
            {"base_obj_1", TemplateRef("base_obj_1")},
            {"base_obj_2", TemplateRef("base_obj_2")},
            {"restore", RestoreSlot(true)},
            {"last_base", LastBaseSlot(true)}}}};
}

}  // namespace

const FamilySpec& PutInOrderFamily() {
  static const FamilySpec spec = {Family::kPutInOrder,
                                  "put_in_order",
                                  "pick_in_order_then_restore",
                                  "put_in_order.py",
                                  "put_in_order_pointing.py",
                                  &Examples,
                                  "put in order",
                                  0,
                                  nullptr,
                                  nullptr};
  return spec;
}

}  // namespace internal
}  // namespace i2a::llm
