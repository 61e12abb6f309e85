// Task 09 twist: "\"Twist\" is defined as rotating object a specific angle. For examples: From
// {before_twist_1} to {after_twist_1}. ... Now twist all {twist_obj_texture} objects." The angle,
// one of {30, 60, 90, 120, 150} degrees clockwise, is shown only by three before/after scenes of
// one object of a target's shape in another texture. One or two targets share texture T; the
// other objects of the three are distractors in other textures. Every target must stay within
// 0.05 m of its start with its yaw within 15 degrees of start - angle.
#include "i2a/tasks/sampling.h"
#include "i2a/tasks/task_factories.h"

namespace i2a::tasks::internal {
namespace {

constexpr int kObjects = 3, kDemos = 3;

class Twist : public Task {
 public:
  const TaskInfo& info() const override { return info_; }

  EpisodeSpec Sample(assets::Level level, uint64_t seed) const override {
    return SampleEpisode(info_, level, seed, [&](Rng& rng, const assets::LevelSets& sets,
                                                 EpisodeSpec& spec, Layout& layout) {
      const std::vector<std::string>& kinds = sets.asymmetric_dragged_objects;
      const std::vector<std::string>& textures = sets.dragged_textures_without_base;
      std::string texture = rng.Choice(textures);
      int targets = static_cast<int>(rng.UniformInt(1, 2));
      int angle = rng.Choice(kRotationAngles);
      for (int i = 0; i < kObjects; ++i) {
        bool target = i < targets;
        std::string name = target ? "dragged_obj_" + std::to_string(i)
                                  : "distractor_" + std::to_string(i - targets);
        int id = AddRandomObject(spec, layout, rng, name, rng.Choice(kinds),
                                 target ? texture : DrawOther(rng, textures, texture), false);
        (target ? spec.dragged : spec.distractors).push_back(id);
      }
      for (int k = 1; k <= kDemos; ++k) {
        const world::ObjectSpec& shown = spec.scene.objects[rng.Choice(spec.dragged) - 1];
        world::ObjectSpec o = MakeObject("demo_obj", shown.kind, DrawOther(rng, textures, texture),
                                         {rng.Uniform(0.4375, 0.5625), rng.Uniform(-0.375, 0.375), 0},
                                         RandomYaw(rng), true);
        std::string what = "the " + Describe(o);
        spec.placeholders.push_back(
            ScenePlaceholder("before_twist_" + std::to_string(k), {o}, what + " before"));
        o.yaw -= DegToRad(angle);
        spec.placeholders.push_back(
            ScenePlaceholder("after_twist_" + std::to_string(k), {o}, what + " twisted"));
      }
      spec.prompt = ReplaceToken(spec.prompt, "{twist_obj_texture}", texture);
      spec.words = {{"twist_obj_texture", texture}};
      GoalStage twisted{"twist every target", {}};
      for (int id : spec.dragged) {
        twisted.goals.push_back(TurnedGoal(id, spec.scene.objects[id - 1], angle, 0.05));
      }
      spec.stages = {twisted};
    });
  }

 private:
  TaskInfo info_{"twist", 9,
                 "\"Twist\" is defined as rotating object a specific angle. For examples: From "
                 "{before_twist_1} to {after_twist_1}. From {before_twist_2} to {after_twist_2}. "
                 "From {before_twist_3} to {after_twist_3}. Now twist all {twist_obj_texture} "
                 "objects.",
                 5, StandardLevels()};
};

}  // namespace

std::unique_ptr<Task> MakeTwist() { return std::make_unique<Twist>(); }

}  // namespace i2a::tasks::internal
