// follow_motion (10): an object through the places a sequence of frames shows. Each frame is
// seen by the workspace camera, so where it shows the object is a table place; the first frame
// shows the object where it stands, and only a change of place is a move.
#include "i2a/llm/families/family_specs.h"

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

}  // namespace

const FamilySpec& FollowMotionFamily() {
  static const FamilySpec spec = {Family::kFollowMotion, "follow_motion", "follow_motion",
                                  "follow_motion.py",    nullptr,         &Examples};
  return spec;
}

}  // namespace i2a::llm::internal
