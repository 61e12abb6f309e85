// Tasks 04 rearrange ("Rearrange to this {scene}.") and 05 rearrange_then_restore ("Rearrange
// objects to this setup {scene} and then restore."). One, two or three dragged objects
// (probabilities 0.4, 0.4, 0.2); the scene image shows them at their targets; each starts at
// least half the summed sizes + 0.01 m away from every target. With one dragged object there is
// one distractor, on the target with probability 0.5. Task 05 then asks every dragged object
// back to its start, checked only once the rearrangement was met.
#include "i2a/tasks/sampling.h"
#include "i2a/tasks/task_factories.h"

namespace i2a::tasks::internal {
namespace {

struct Drawn {
  std::string kind, texture;
  world::ObjectSpec target;  // the object at its target pose
};

class Rearrange : public Task {
 public:
  explicit Rearrange(bool restore)
      : restore_(restore),
        info_(restore ? TaskInfo{"rearrange_then_restore", 5,
                                 "Rearrange objects to this setup {scene} and then restore.", 8,
                                 StandardLevels()}
                      : TaskInfo{"rearrange", 4, "Rearrange to this {scene}.", 5,
                                 StandardLevels()}) {}

  const TaskInfo& info() const override { return info_; }

  EpisodeSpec Sample(assets::Level level, uint64_t seed) const override {
    return SampleEpisode(info_, level, seed, [&](Rng& rng, const assets::LevelSets& sets,
                                                 EpisodeSpec& spec, Layout& layout) {
      const std::vector<std::string>& kinds = sets.dragged_objects;
      const std::vector<std::string>& textures = sets.dragged_textures_without_base;
      int n = 1 + static_cast<int>(rng.Weighted({0.4, 0.4, 0.2}));

      // targets first: they make the goal scene
      Layout goal_layout(rng);
      std::vector<Drawn> drawn;
      std::vector<std::pair<std::string, std::string>> used;
      for (int i = 0; i < n; ++i) {
        auto [kind, texture] = DrawDistinct(rng, kinds, textures, used);
        used.push_back({kind, texture});
        world::ObjectSpec t = MakeObject("dragged_obj_" + std::to_string(i), kind, texture, {}, 0,
                                         false);
        t.position = PlaceOrRetry(goal_layout, FootprintRadius(t));
        t.yaw = RandomYaw(rng);
        drawn.push_back({kind, texture, t});
      }

      // starts clear every target circle by 0.01 m, and each other
      for (const Drawn& d : drawn) layout.Occupy(d.target.position, FootprintRadius(d.target));
      for (const Drawn& d : drawn) {
        int id = AddRandomObject(spec, layout, rng, d.target.name, d.kind, d.texture, false);
        spec.dragged.push_back(id);
      }
      if (n == 1) AddDistractor(spec, layout, rng, kinds, textures, used, drawn[0].target);

      spec.placeholders = {GoalScene(drawn)};
      GoalStage arrange{"rearrange", {}};
      GoalStage back{"restore", {}};
      for (size_t i = 0; i < drawn.size(); ++i) {
        int id = spec.dragged[i];
        arrange.goals.push_back({.object = id, .target = drawn[i].target.position});
        back.goals.push_back({.object = id, .target = spec.scene.objects[id - 1].position});
      }
      spec.stages = {arrange};
      if (restore_) spec.stages.push_back(back);
    });
  }

 private:
  // with probability 0.5 the distractor stands on the target and must be moved away
  static void AddDistractor(EpisodeSpec& spec, Layout& layout, Rng& rng,
                            const std::vector<std::string>& kinds,
                            const std::vector<std::string>& textures,
                            const std::vector<std::pair<std::string, std::string>>& used,
                            const world::ObjectSpec& target) {
    auto [kind, texture] = DrawDistinct(rng, kinds, textures, used);
    int id;
    if (rng.Bernoulli(0.5)) {
      world::ObjectSpec o = MakeObject("distractor", kind, texture, target.position,
                                       RandomYaw(rng), false);
      id = AddObject(spec, std::move(o));
    } else {
      id = AddRandomObject(spec, layout, rng, "distractor", kind, texture, false);
    }
    spec.distractors.push_back(id);
  }

  static Placeholder GoalScene(const std::vector<Drawn>& drawn) {
    world::SceneSpec scene;
    std::string description = "a scene with";
    for (size_t i = 0; i < drawn.size(); ++i) {
      world::ObjectSpec o = drawn[i].target;
      o.fixed = true;  // a picture of the goal: nothing moves
      description += std::string(i == 0 ? " " : " and ") + "the " + Describe(o);
      scene.objects.push_back(std::move(o));
    }
    return {"scene", Placeholder::Type::kScene, scene, description + " at their targets"};
  }

  bool restore_;
  TaskInfo info_;
};

}  // namespace

std::unique_ptr<Task> MakeRearrange() { return std::make_unique<Rearrange>(false); }
std::unique_ptr<Task> MakeRearrangeThenRestore() { return std::make_unique<Rearrange>(true); }

}  // namespace i2a::tasks::internal
