// rearrange (04): the objects to a goal scene seen by the same camera, whose masks mark the
// places; objects not in the scene go out of the way first.
#include "i2a/llm/families/family_specs.h"
#include "i2a/llm/families/readings.h"
#include "i2a/llm/lexicon.h"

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

bool Claims(const Cues& c) { return c.rearrange.has_value(); }

Reading Read(const Cues& c) {
  const Tokens& t = c.t;
  std::optional<std::string> scene = ScenePlaceholder(t);
  if (!scene) CannotRead("rearranging needs the goal scene as an image ({scene})");
  Reading r;
  r.family = HasRestore(t, 0, t.size()) ? Family::kRearrangeRestore : Family::kRearrange;
  r.scene = *scene;
  return r;
}

}  // namespace

const FamilySpec& RearrangeFamily() {
  static const FamilySpec spec = {
      Family::kRearrange, "rearrange", "rearrange", "rearrange.py", nullptr,
      &Examples,          "rearrange", 7,           &Claims,        &Read};
  return spec;
}

}  // namespace i2a::llm::internal
