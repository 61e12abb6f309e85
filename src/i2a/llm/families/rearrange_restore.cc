// rearrange_restore (05): rearrange to a goal scene as rearrange.py does, then look again and
// bring each moved object back to where it stood at the start.
#include <algorithm>

#include "i2a/llm/families/family_specs.h"
#include "i2a/llm/families/frame_parts.h"

namespace i2a::llm::internal {
namespace {

std::vector<Example> Examples(const std::string& modality) {
  if (modality != "multi") return {};
  return {{Family::kRearrangeRestore,
           Naming::kQuery,
           "Rearrange objects to this setup {scene} and then restore.",
           0,
           {{"scene", TemplateRef("scene")}}}};
}

}  // namespace

// ---- the restore frame: its verbs and particles ("put it back"), and a scene with the objects
// at large, then undone, said again as rearrange_restore's sentence ----

namespace {

constexpr const char* kRestoreVerbs[] = {"restore", "return", "reset", "undo", "revert"};
constexpr const char* kRestoreWords[] = {"back",    "original",  "originally",
                                         "initial", "initially", "started",
                                         "start",   "beginning", "reinstate"};
constexpr const char* kRestoreAnchors[] = {"restore", "reinstate"};
constexpr frames::Lexicon kRestoreLexicons[] = {{frames::Frame::kRestore, "restore", kRestoreVerbs,
                                                 kRestoreWords, kRestoreAnchors,
                                                 /*opens_clause=*/true}};

// what says a clause comes first though said later: "..., but first make the table look like"
constexpr const char* kFirstWords[] = {"first", "beforehand", "initially"};

// a scene, and a restore after it (or before it, said to come after: "..., but first ...");
// "rearrange the objects back to how they were in {scene}" names the scene as the goal
bool FrameAsks(const frames::Reader& r) {
  size_t scene = r.ScenePos();
  if (scene == std::string::npos) return false;
  const std::vector<frames::Clause>& clauses = r.clauses();
  const Tokens& t = r.tokens();
  // "return every object to its starting spot, but first make the table look like {scene}"
  size_t from = scene;
  while (from > 0 && !t[from - 1].EndsSentence() && !t[from - 1].IsPunct(',')) --from;
  bool first = FindWordAt(t, kFirstWords, from, scene) != std::string::npos;
  return std::any_of(clauses.begin(), clauses.end(),
                     [&](const frames::Clause& c) {
                       return c.restore && (c.span.from > scene || (first && c.span.to <= from));
                     }) &&
         !std::any_of(clauses.begin(), clauses.end(), [&](const frames::Clause& c) {
           return c.restore && c.span.from <= scene && scene < c.span.to;
         });
}

std::string FrameSays(const frames::Reader& r, Rephrasing& out) {
  out.reading = "rearrange then restore: scene " + r.SceneImage();
  return "rearrange to this " + r.SceneImage() + " and then restore.";
}

constexpr frames::Part kFramePart = {kRestoreLexicons, {}, 31, &FrameAsks, &FrameSays};

}  // namespace

const FamilySpec& RearrangeRestoreFamily() {
  static const FamilySpec spec = {Family::kRearrangeRestore,
                                  "rearrange_restore",
                                  "rearrange_then_restore",
                                  "rearrange_restore.py",
                                  nullptr,
                                  &Examples,
                                  "rearrange then restore",
                                  0,
                                  nullptr,
                                  nullptr,
                                  &kFramePart};
  return spec;
}

}  // namespace i2a::llm::internal
