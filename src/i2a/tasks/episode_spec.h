// What a task samples for one (level, seed): the scene, the multimodal prompt with its
// placeholders, the pure-language prompt, the roles of the objects and the goals that judge
// the end state. Plain data: tasks/ fills it, the episode runtime and the agent read it.
//
//   tasks::EpisodeSpec spec = tasks::FindTask("rotate").Sample(assets::Level::kL1, 7);
//   spec.prompt        // "Rotate the {dragged_obj} 90 degrees."
//   spec.language      // "Rotate the red letter A 90 degrees."
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "i2a/assets/partitions.h"
#include "i2a/world/scene.h"

namespace i2a::tasks {

// one {placeholder} of a prompt
struct Placeholder {
  enum class Type { kObject, kScene };
  std::string name;         // "dragged_obj", "base_obj", "scene", ...
  Type type = Type::kObject;
  world::SceneSpec scene;   // an object alone (no table), or a whole scene to render
  std::string description;  // "the red and blue stripe heart"; for scenes, what they show
};

// one object must rest within `pos_eps` of `target` (xy), and with yaw within 15 degrees of
// `yaw` modulo its symmetry when `check_yaw`
struct Goal {
  int object = 0;  // object id
  Vec3 target;
  double pos_eps = 0.1;
  bool check_yaw = false;
  double yaw = 0;
  double symmetry = 2 * M_PI;
};

// goals that must hold together; stages are met one after the other
struct GoalStage {
  std::string name;  // what the stage asks, for failure reasons: "rearrange", "restore", ...
  std::vector<Goal> goals;
};

// an axis-aligned rectangle of the table, world xy in metres
struct TableArea {
  double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  bool Contains(double x, double y) const {
    return x >= x_min && x <= x_max && y >= y_min && y <= y_max;
  }
};

// The rule of the sweeping tasks (VIMA's 12 and 13) instead of goal stages: a dragged object is
// swept once every corner of its box lies in `zone`; exactly `count` of them must end swept, no
// corner of a distractor may end in the zone, and no corner of a dragged object may enter `line`
// at any moment of any action (checked at every physics step, not only at rest).
struct SweepRule {
  TableArea zone, line;
  int count = 1;
  std::string line_failure;  // the failure reason: "exceeded the line", "touched the line"
  // the layout turned half a turn about the workspace centre (TurnSweepLayout): the zone opens
  // towards -x; for the oracle, whose ways are laid out for the generator's layout
  bool turned = false;
};

struct EpisodeSpec {
  std::string task;
  assets::Level level = assets::Level::kL1;
  uint64_t seed = 0;
  world::SceneSpec scene;
  std::string prompt;    // VIMA's template text with {placeholder} tokens
  std::vector<Placeholder> placeholders;
  std::string language;  // pure-language prompt; empty when the task has none
  // the words the template's word slots were filled with: {"angle": "90"}, {"dragged_texture":
  // "red", "base_texture": "blue"}
  std::vector<std::pair<std::string, std::string>> words;
  int max_steps = 1;
  std::vector<int> dragged, bases, distractors;  // object ids by role
  std::vector<GoalStage> stages;
  // resting on a later stage's target before its turn fails, with this reason
  bool fail_out_of_order = false;
  std::string order_failure = "wrong order";
  // follow_motion, follow_order: an action that meets no new stage fails
  bool fail_without_progress = false;
  double yaw_eps = DegToRad(15);
  // a sweeping task: judged by this rule, with no goal stages
  std::optional<SweepRule> sweep;

  const Placeholder* FindPlaceholder(const std::string& name) const {
    for (const Placeholder& p : placeholders) {
      if (p.name == name) return &p;
    }
    return nullptr;
  }
};

}  // namespace i2a::tasks
