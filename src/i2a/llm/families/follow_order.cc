// follow_order (11): stack objects as a sequence of frames shows, one move a frame. Between two
// frames one object moved: matched one to one with the frame before, it is the pair of the same
// texture that stands farthest apart (a pair of different textures is an object the move
// covered and one it uncovered).
#include "i2a/llm/families/family_specs.h"
#include "i2a/llm/families/readings.h"

namespace i2a::llm::internal {
namespace {

std::vector<Example> Examples(const std::string& modality) {
  if (modality != "multi") return {};
  return {{Family::kFollowOrder,
           Naming::kQuery,
           "Stack objects in this order {frame_0} {frame_1} {frame_2}.",
           0,
           {{"frames", FramesOf(3)}}}};
}

// "Stack objects in this order {frame_0} {frame_1} {frame_2}.": every frame follows the word
// "order"
Reading ReadFollowOrder(const Tokens& t, size_t order) {
  Reading r;
  r.family = Family::kFollowOrder;
  r.frames = Placeholders(t, order + 1, t.size());
  CheckFrames(r.frames);
  return r;
}

bool Claims(const Cues& c) {
  return c.order && Placeholders(c.t, 0, *c.order).empty() &&
         !Placeholders(c.t, *c.order + 1, c.t.size()).empty();
}

Reading Read(const Cues& c) { return ReadFollowOrder(c.t, *c.order); }

}  // namespace

const FamilySpec& FollowOrderFamily() {
  static const FamilySpec spec = {Family::kFollowOrder,
                                  "follow_order",
                                  "follow_order",
                                  "follow_order.py",
                                  nullptr,
                                  &Examples,
                                  "follow order",
                                  5,
                                  &Claims,
                                  &Read};
  return spec;
}

}  // namespace i2a::llm::internal
