// Task 01 visual_manipulation: "Put the {dragged_obj} into the {base_obj}." One base, one
// dragged object, one distractor whose (shape, texture) differs from both.
#include "i2a/tasks/sampling.h"
#include "i2a/tasks/task_factories.h"

namespace i2a::tasks::internal {
namespace {

class VisualManipulation : public Task {
 public:
  const TaskInfo& info() const override { return info_; }

  EpisodeSpec Sample(assets::Level level, uint64_t seed) const override {
    return SampleEpisode(info_, level, seed, [&](Rng& rng, const assets::LevelSets& sets,
                                                 EpisodeSpec& spec, Layout& layout) {
      std::pair<std::string, std::string> base{rng.Choice(sets.BaseObjectsFor(info_.name)),
                                               rng.Choice(sets.base_textures)};
      std::pair<std::string, std::string> dragged{rng.Choice(sets.dragged_objects),
                                                  rng.Choice(sets.dragged_textures)};
      auto distractor =
          DrawDistinct(rng, sets.dragged_objects, sets.dragged_textures, {base, dragged});
      int b = AddRandomObject(spec, layout, rng, "base_obj", base.first, base.second, true);
      int d = AddRandomObject(spec, layout, rng, "dragged_obj", dragged.first, dragged.second,
                              false);
      int x = AddRandomObject(spec, layout, rng, "distractor", distractor.first,
                              distractor.second, false);
      spec.bases = {b};
      spec.dragged = {d};
      spec.distractors = {x};
      spec.placeholders = {ObjectPlaceholder("dragged_obj", spec.scene.objects[d - 1]),
                           ObjectPlaceholder("base_obj", spec.scene.objects[b - 1])};
      spec.language = FillTemplate(spec.prompt, spec.placeholders);
      Goal into{.object = d, .target = spec.scene.objects[b - 1].position, .pos_eps = 0.1};
      spec.stages = {{"put the dragged object into the base", {into}}};
    });
  }

 private:
  TaskInfo info_{"visual_manipulation", 1, "Put the {dragged_obj} into the {base_obj}.", 3,
                 StandardLevels()};
};

}  // namespace

std::unique_ptr<Task> MakeVisualManipulation() { return std::make_unique<VisualManipulation>(); }

}  // namespace i2a::tasks::internal
