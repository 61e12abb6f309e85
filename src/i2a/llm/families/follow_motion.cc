// follow_motion (10): an object through the places a sequence of frames shows. Each frame is
// seen by the workspace camera, so where it shows the object is a table place; the first frame
// shows the object where it stands, and only a change of place is a move.
#include "i2a/llm/families/family_specs.h"
#include "i2a/llm/families/readings.h"

namespace i2a::llm::internal {
namespace {

std::vector<Example> Examples(const std::string& modality) {
  if (modality != "multi") return {};
  return {{Family::kFollowMotion,
           Naming::kQuery,
           "Follow this motion for {dragged_obj}: {frame_0} {frame_1} {frame_2}.",
           0,
           {{"dragged_obj", TemplateRef("dragged_obj")}, {"frames", FramesOf(3)}}}};
}

// "Follow this motion for {dragged_obj}: {frame_0} {frame_1} {frame_2}.": the object is the
// placeholder after "for" (or the first one before the motion word), the frames the others
// after the motion word
Reading ReadFollowMotion(const Tokens& t, size_t motion) {
  Reading r;
  r.family = Family::kFollowMotion;
  std::string object;
  for (size_t i = 0; i + 1 < t.size() && object.empty(); ++i) {
    if ((t[i].Is("for") || t[i].Is("of")) && t[i + 1].kind == Token::Kind::kPlaceholder) {
      object = t[i + 1].text;
    }
  }
  std::vector<std::string> before = Placeholders(t, 0, motion);
  if (object.empty() && !before.empty()) object = before.front();
  for (const std::string& p : Placeholders(t, motion + 1, t.size())) {
    if (p != object) r.frames.push_back(p);
  }
  CheckFrames(r.frames);
  if (object.empty()) CannotRead("it does not say which object follows the motion");
  r.objects["dragged_obj"] = {ObjectRef::Kind::kPlaceholder, object};
  return r;
}

bool Claims(const Cues& c) { return c.motion.has_value(); }

Reading Read(const Cues& c) { return ReadFollowMotion(c.t, *c.motion); }

}  // namespace

const FamilySpec& FollowMotionFamily() {
  static const FamilySpec spec = {Family::kFollowMotion,
                                  "follow_motion",
                                  "follow_motion",
                                  "follow_motion.py",
                                  nullptr,
                                  &Examples,
                                  "follow motion",
                                  4,
                                  &Claims,
                                  &Read};
  return spec;
}

}  // namespace i2a::llm::internal
