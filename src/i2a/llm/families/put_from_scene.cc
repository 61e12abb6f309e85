// put_from_scene (02): the object of a texture seen in a scene image into a base; the program
// finds the object in the scene first, then the same object in the workspace.
#include <string>
#include <utility>

#include "i2a/llm/families/family_specs.h"
#include "i2a/llm/families/frame_parts.h"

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

// ---- the put-from-scene frame: a scene and a put of objects named by texture, said again as
// put_from_scene's sentence ----

namespace {

// the textures of the object to move and of its base, from the first put whose object and
// target are words ("in {scene} there is a red object; put it into the green one"), or ""
std::pair<std::string, std::string> SceneObjects(const frames::Reader& r) {
  using frames::Phrase;
  const Tokens& t = r.tokens();
  Phrase mention, place;
  for (const frames::Clause& c : r.clauses()) {
    Phrase object = c.object;
    bool put = c.frame == frames::Frame::kPut || c.frame == frames::Frame::kLocate ||
               c.verb == std::string::npos;
    // "..., please pick it and put inside the red object": the object of a put said alone
    bool unsaid = object.empty() && c.frame == frames::Frame::kPut;
    if ((object.kind == Phrase::Kind::kPronoun || unsaid) && !mention.empty()) object = mention;
    // "Into the green object, put the red object in {scene}": the place said first, alone
    Phrase target = c.target.empty() ? place : c.target;
    if (put && !target.empty() && object.kind == Phrase::Kind::kWords &&
        target.kind == Phrase::Kind::kWords) {
      return {frames::CatalogueText(t, object), frames::CatalogueText(t, target)};
    }
    if (object.kind == Phrase::Kind::kWords) mention = object;
    if (c.verb == std::string::npos && c.object.empty()) place = c.target;
  }
  return {};
}

bool FrameAsks(const frames::Reader& r) {
  if (r.ScenePos() == std::string::npos) return false;
  auto [dragged, base] = SceneObjects(r);
  return !dragged.empty() && !base.empty();
}

std::string FrameSays(const frames::Reader& r, Rephrasing& out) {
  std::string scene = r.SceneImage();
  auto [dragged, base] = SceneObjects(r);
  out.reading =
      "put from scene: object '" + dragged + "' seen in " + scene + ", target '" + base + "'";
  return "put the " + dragged + " object in " + scene + " into the " + base + " object.";
}

constexpr frames::Part kFramePart = {{}, {}, 30, &FrameAsks, &FrameSays};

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
                                  nullptr,
                                  &kFramePart};
  return spec;
}

}  // namespace i2a::llm::internal
