// put (01, and 07's made-up nouns): an object into a base. put.py finds both by queries, the base
// first so that the object to move is another one; put_pointing.py takes them from the clicks.
#include "i2a/llm/families/family_specs.h"

namespace i2a::llm::internal {
namespace {

std::vector<Example> Examples(const std::string& modality) {
  if (modality == "text") {
    return {
        {Family::kPut,
         Naming::kQuery,
         "Put the red and yellow stripe heart into the blue bowl.",
         0,
         {{"dragged_obj", "'the red and yellow stripe heart'"}, {"base_obj", "'the blue bowl'"}}}};
  }
  if (modality == "pointing") {
    return {{Family::kPut,
             Naming::kPointing,
             "Put this object into that one.",
             2,
             {{"dragged_obj", "0"}, {"base_obj", "1"}}}};
  }
  return {
      {Family::kPut,
       Naming::kQuery,
       "Put the {dragged_obj} into the {base_obj}.",
       0,
       {{"dragged_obj", TemplateRef("dragged_obj")}, {"base_obj", TemplateRef("base_obj")}}},
      {Family::kPut,
       Naming::kQuery,
       "This is a dax {dragged_obj_1}. This is a wug {base_obj}. Put a dax into a wug.",
       0,
       {{"dragged_obj", TemplateRef("dragged_obj_1")}, {"base_obj", TemplateRef("base_obj")}},
       "novel_noun"},
  };
}

}  // namespace

const FamilySpec& PutFamily() {
  static const FamilySpec spec = {Family::kPut,      "put",    "visual_manipulation", "put.py",
                                  "put_pointing.py", &Examples};
  return spec;
}

}  // namespace i2a::llm::internal
