// Task 17 pick_in_order_then_restore: "Put {dragged_obj} into {base_obj_1} then {base_obj_2}.
// Finally restore it into its original container." Six bases of one shape with distinct
// textures on a 2 x 3 grid; the dragged object starts in base 0; it must visit base 1, then
// base 2, then base 0 again, each within 0.05 m; resting on a later target first fails.
#include "i2a/assets/catalogue.h"
#include "i2a/tasks/sampling.h"
#include "i2a/tasks/task_factories.h"

namespace i2a::tasks::internal {
namespace {

const double kGridX[] = {0.375, 0.625};
const double kGridY[] = {-0.25, 0.0, 0.25};
constexpr double kPosEps = 0.05;

class PickInOrderThenRestore : public Task {
 public:
  const TaskInfo& info() const override { return info_; }

  EpisodeSpec Sample(assets::Level level, uint64_t seed) const override {
    return SampleEpisode(info_, level, seed, [&](Rng& rng, const assets::LevelSets& sets,
                                                 EpisodeSpec& spec, Layout&) {
      std::string base_kind = rng.Choice(sets.BaseObjectsFor(info_.name));
      std::vector<std::string> textures = sets.base_textures;
      rng.Shuffle(textures);
      std::vector<Vec3> slots;
      for (double x : kGridX) {
        for (double y : kGridY) slots.push_back({x, y, 0});
      }
      rng.Shuffle(slots);
      // bases 0, 1, 2 are the start and the two targets; the rest stand in the other slots
      for (int i = 0; i < 6; ++i) {
        std::string name = i == 0 ? "base_obj_0" : "base_obj_" + std::to_string(i);
        world::ObjectSpec b = MakeObject(name, base_kind, textures[i], slots[i], 0, true);
        spec.bases.push_back(AddObject(spec, std::move(b)));
      }
      std::string drag_kind = rng.Choice(sets.dragged_objects);
      std::string drag_tex = rng.Choice(sets.dragged_textures);
      const assets::ObjectKind& base = assets::FindKind(base_kind);
      Vec3 start = slots[0];
      start.z = assets::TopSurfaceHeight(base, 1.0, 0, 0).value_or(0.0);
      int d = AddObject(spec, MakeObject("dragged_obj", drag_kind, drag_tex, start,
                                         RandomYaw(rng), false));
      spec.dragged = {d};
      spec.placeholders = {ObjectPlaceholder("dragged_obj", spec.scene.objects[d - 1]),
                           ObjectPlaceholder("base_obj_1", spec.scene.objects[1]),
                           ObjectPlaceholder("base_obj_2", spec.scene.objects[2])};
      spec.language = FillTemplate(spec.prompt, spec.placeholders);
      auto visit = [&](int slot) {
        return Goal{.object = d, .target = slots[slot], .pos_eps = kPosEps};
      };
      spec.stages = {{"put it into base_obj_1", {visit(1)}},
                     {"then into base_obj_2", {visit(2)}},
                     {"restore", {visit(0)}}};
      spec.fail_out_of_order = true;
    });
  }

 private:
  TaskInfo info_{"pick_in_order_then_restore", 17,
                 "Put {dragged_obj} into {base_obj_1} then {base_obj_2}. Finally restore it into "
                 "its original container.",
                 4, StandardLevels()};
};

}  // namespace

std::unique_ptr<Task> MakePickInOrderThenRestore() {
  return std::make_unique<PickInOrderThenRestore>();
}

}  // namespace i2a::tasks::internal
