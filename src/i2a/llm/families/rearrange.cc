// rearrange (04): the objects to a goal scene seen by the same camera, whose masks mark the
// places; objects not in the scene go out of the way first.
#include <algorithm>

#include "i2a/llm/families/family_specs.h"
#include "i2a/llm/families/frame_parts.h"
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

// ---- the rearrange frame: its verbs, and a scene with the objects at large ("the table",
// "everything", "the objects") said again as rearrange's sentence ----

namespace {

// said by words that mark no clause's verb: the rearrangement is read from its scene
constexpr const char* kRearrangeVerbs[] = {
    "rearrange", "arrange", "reorganize", "reorganise", "reposition", "reproduce", "recreate",
    "replicate", "copy",    "mirror",     "match",      "rebuild",    "organize",  "organise"};
constexpr const char* kRearrangeAnchors[] = {"arrange", "rearrange"};
constexpr frames::Lexicon kRearrangeLexicons[] = {{frames::Frame::kRearrange,
                                                   "rearrange",
                                                   {},
                                                   kRearrangeVerbs,
                                                   kRearrangeAnchors,
                                                   /*opens_clause=*/false}};

// whether a put names one object to move ("put the red object in {scene} behind the wooden
// one"): the scene is then where it is seen, and the rest is no rearrangement
bool MovesOneObject(const frames::Reader& r) {
  static const char* const kMany[] = {"objects", "things", "items", "pieces",
                                      "ones",    "blocks", "shapes"};
  const Tokens& t = r.tokens();
  return std::any_of(r.clauses().begin(), r.clauses().end(), [&t](const frames::Clause& c) {
    bool named = c.object.kind == frames::Phrase::Kind::kWords ||
                 c.object.kind == frames::Phrase::Kind::kImage;
    return c.frame == frames::Frame::kPut && named && !IsWordOf(t[c.object.span.to - 1], kMany);
  });
}

// a scene, and no single object to move (put_from_scene's part and rearrange_restore's are asked
// first)
bool FrameAsks(const frames::Reader& r) {
  return r.ScenePos() != std::string::npos && !MovesOneObject(r);
}

std::string FrameSays(const frames::Reader& r, Rephrasing& out) {
  out.reading = "rearrange: scene " + r.SceneImage();
  return "rearrange to this " + r.SceneImage() + ".";
}

constexpr frames::Part kFramePart = {kRearrangeLexicons, {}, 32, &FrameAsks, &FrameSays};

}  // namespace

const FamilySpec& RearrangeFamily() {
  static const FamilySpec spec = {
      Family::kRearrange, "rearrange", "rearrange", "rearrange.py", nullptr,    &Examples,
      "rearrange",        7,           &Claims,     &Read,          &kFramePart};
  return spec;
}

}  // namespace i2a::llm::internal
