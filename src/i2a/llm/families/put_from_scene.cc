// put_from_scene (02): the object of a texture seen in a scene image into a base; the program
// finds the object in the scene first, then the same object in the workspace.
#include "i2a/llm/families/family_specs.h"

namespace i2a::llm::internal {
namespace {

std::vector<Example> Examples(const std::string& modality) {
  if (modality != "multi") return {};
  return {{Family::kPutFromScene,
           Naming::kQuery,
           "Put the red swirl object in {scene} into the purple object.",
           0,
           {{"scene", TemplateRef("scene")},
            {"dragged_texture", "'red swirl object'"},
            {"base_texture", "'purple object'"}}}};
}

}  // namespace

const FamilySpec& PutFromSceneFamily() {
  static const FamilySpec spec = {Family::kPutFromScene,
                                  "put_from_scene",
                                  "scene_understanding",
                                  "put_from_scene.py",
                                  nullptr,
                                  &Examples,
                                  "put from scene",
                                  0,
                                  nullptr,
                                  nullptr};
  return spec;
}

}  // namespace i2a::llm::internal
