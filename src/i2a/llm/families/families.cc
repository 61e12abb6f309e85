#include "i2a/llm/families/families.h"

#include <algorithm>
#include <map>

#include "i2a/core/error.h"
#include "i2a/llm/families/family_specs.h"
#include "i2a/llm/families/readings.h"

namespace i2a::llm {

// generated from families/*.py (cmake/embed_templates.cmake): file name -> text
const std::map<std::string_view, std::string_view>& EmbeddedTemplates();

const std::vector<FamilySpec>& FamilyTable() {
  using namespace internal;
  static const std::vector<FamilySpec> table = {
      PutFamily(),          PutFromSceneFamily(),     RotateFamily(),
      RearrangeFamily(),    RearrangeRestoreFamily(), PutInOrderFamily(),
      FollowMotionFamily(), FollowOrderFamily(),      OldNeighbourFamily(),
      TwistFamily(),        SameTextureFamily(),      SameProfileFamily(),
      SweepFamily(),        NovelAdjFamily(),
  };
  return table;
}

const FamilySpec& FamilyOf(Family family) {
  for (const FamilySpec& spec : FamilyTable()) {
    if (spec.family == family) return spec;
  }
  throw Error("task family " + std::to_string(static_cast<int>(family)) + " is not in the table");
}

const std::vector<const FamilySpec*>& FamilyReaders() {
  static const std::vector<const FamilySpec*> readers = [] {
    std::vector<const FamilySpec*> out;
    for (const FamilySpec& spec : FamilyTable()) {
      if (spec.read) out.push_back(&spec);
    }
    std::stable_sort(out.begin(), out.end(), [](const FamilySpec* a, const FamilySpec* b) {
      return a->claim_order < b->claim_order;
    });
    return out;
  }();
  return readers;
}

std::string_view ProgramTemplate(std::string_view file) {
  auto it = EmbeddedTemplates().find(file);
  if (it == EmbeddedTemplates().end()) {
    throw Error("no program template " + std::string(file) + " in llm/families");
  }
  return it->second;
}

std::vector<std::string> TemplateFiles() {
  std::vector<std::string> files;
  for (const auto& [file, text] : EmbeddedTemplates()) files.emplace_back(file);
  return files;
}

namespace internal {

std::string TemplateRef(const std::string& placeholder) {
  return "templates['" + placeholder + "']";
}

std::string FramesOf(int n) {
  std::vector<std::string> names;
  for (int k = 0; k < n; ++k) names.push_back("frame_" + std::to_string(k));
  return FramesSlot(names);
}

void CheckFrames(const std::vector<std::string>& frames) {
  if (frames.size() < 2) {
    CannotRead("following a sequence needs at least two frames as images ({frame_0} {frame_1})");
  }
}

}  // namespace internal
}  // namespace i2a::llm
