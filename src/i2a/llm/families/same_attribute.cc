// same_texture (14) and same_profile (15): every object that shares one attribute with a base,
// whatever else it looks like, into the base; one template, same_attribute.py, whose
// <<attribute>> slot says which (VIMA's same_shape means the outline's family, square or round).
#include "i2a/llm/families/family_specs.h"

namespace i2a::llm {

std::string AttributeSlot(Family family) {
  if (family == Family::kSameTexture) return "'texture'";
  if (family == Family::kSameProfile) return "'profile'";
  return "";
}

namespace internal {
namespace {

std::vector<Example> TextureExamples(const std::string& modality) {
  if (modality != "multi") return {};
  return {{Family::kSameTexture,
           Naming::kQuery,
           "Put all objects with the same texture as {base_obj} into it.",
           0,
           {{"base_obj", TemplateRef("base_obj")},
            {"attribute", AttributeSlot(Family::kSameTexture)}}}};
}

std::vector<Example> ProfileExamples(const std::string& modality) {
  if (modality == "pointing") return {};
  bool text = modality == "text";
  return {{Family::kSameProfile,
           Naming::kQuery,
           text ? "Put all objects with the same profile as the yellow pan into it."
                : "Put all objects with the same profile as {base_obj} into it.",
           0,
           {{"base_obj", text ? "'the yellow pan'" : TemplateRef("base_obj")},
            {"attribute", AttributeSlot(Family::kSameProfile)}}}};
}

}  // namespace

const FamilySpec& SameTextureFamily() {
  static const FamilySpec spec = {Family::kSameTexture, "same_texture", "same_texture",
                                  "same_attribute.py",  nullptr,        &TextureExamples};
  return spec;
}

const FamilySpec& SameProfileFamily() {
  static const FamilySpec spec = {Family::kSameProfile, "same_profile", "same_shape",
                                  "same_attribute.py",  nullptr,        &ProfileExamples};
  return spec;
}

}  // namespace internal
}  // namespace i2a::llm
