// Task 03 rotate: "Rotate the {dragged_obj} {angle} degrees." One asymmetric dragged object and
// one distractor of the same shape pool with another texture. Positive angles turn clockwise
// seen from above, so the target yaw is the start yaw minus the angle.
#include "i2a/tasks/sampling.h"
#include "i2a/tasks/task_factories.h"

namespace i2a::tasks::internal {
namespace {

class Rotate : public Task {
 public:
  const TaskInfo& info() const override { return info_; }

  EpisodeSpec Sample(assets::Level level, uint64_t seed) const override {
    return SampleEpisode(info_, level, seed, [&](Rng& rng, const assets::LevelSets& sets,
                                                 EpisodeSpec& spec, Layout& layout) {
      const std::vector<std::string>& kinds = sets.asymmetric_dragged_objects;
      const std::vector<std::string>& textures = sets.dragged_textures_without_base;
      std::pair<std::string, std::string> dragged{rng.Choice(kinds), rng.Choice(textures)};
      std::string distractor_tex = DrawOther(rng, textures, dragged.second);
      std::string distractor_kind = rng.Choice(kinds);
      int angle = rng.Choice(kRotationAngles);
      int d = AddRandomObject(spec, layout, rng, "dragged_obj", dragged.first, dragged.second,
                              false);
      int x = AddRandomObject(spec, layout, rng, "distractor", distractor_kind, distractor_tex,
                              false);
      spec.dragged = {d};
      spec.distractors = {x};
      spec.prompt = "Rotate the {dragged_obj} " + std::to_string(angle) + " degrees.";
      spec.words = {{"angle", std::to_string(angle)}};
      spec.placeholders = {ObjectPlaceholder("dragged_obj", spec.scene.objects[d - 1])};
      spec.language = FillTemplate(spec.prompt, spec.placeholders);
      spec.stages = {
          {"rotate the dragged object", {TurnedGoal(d, spec.scene.objects[d - 1], angle, 0.1)}}};
    });
  }

 private:
  TaskInfo info_{"rotate", 3, "Rotate the {dragged_obj} {angle} degrees.", 3, StandardLevels()};
};

}  // namespace

std::unique_ptr<Task> MakeRotate() { return std::make_unique<Rotate>(); }

}  // namespace i2a::tasks::internal
