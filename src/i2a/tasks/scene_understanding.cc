// Task 02 scene_understanding: "Put the {dragged_texture} object in {scene} into the
// {base_texture} object." The texture words are written into the prompt; {scene} is a separate
// scene holding the dragged object and a scene distractor of another texture. The workspace
// holds the base, the dragged object and a distractor: with probability 0.5 another dragged
// shape with the dragged object's texture, else the base's shape with another texture.
#include "i2a/tasks/sampling.h"
#include "i2a/tasks/task_factories.h"

namespace i2a::tasks::internal {
namespace {

class SceneUnderstanding : public Task {
 public:
  const TaskInfo& info() const override { return info_; }

  EpisodeSpec Sample(assets::Level level, uint64_t seed) const override {
    return SampleEpisode(info_, level, seed, [&](Rng& rng, const assets::LevelSets& sets,
                                                 EpisodeSpec& spec, Layout& layout) {
      std::string base_kind = rng.Choice(sets.BaseObjectsFor(info_.name));
      std::string base_tex = rng.Choice(sets.base_textures);
      std::string drag_kind = rng.Choice(sets.dragged_objects);
      std::string drag_tex = rng.Choice(sets.dragged_textures);
      int b = AddRandomObject(spec, layout, rng, "base_obj", base_kind, base_tex, true);
      int d = AddRandomObject(spec, layout, rng, "dragged_obj", drag_kind, drag_tex, false);
      int x = rng.Bernoulli(0.5)
                  ? AddRandomObject(spec, layout, rng, "distractor",
                                    DrawOther(rng, sets.dragged_objects, drag_kind), drag_tex,
                                    false)
                  : AddRandomObject(spec, layout, rng, "distractor", base_kind,
                                    DrawOther(rng, sets.base_textures, base_tex), true);
      spec.bases = {b};
      spec.dragged = {d};
      spec.distractors = {x};
      spec.placeholders = {SceneOfTheDraggedObject(rng, sets, spec.scene.objects[d - 1])};
      spec.prompt = ReplaceToken(ReplaceToken(spec.prompt, "{dragged_texture}", drag_tex),
                                 "{base_texture}", base_tex);
      spec.words = {{"dragged_texture", drag_tex}, {"base_texture", base_tex}};
      Goal into{.object = d, .target = spec.scene.objects[b - 1].position, .pos_eps = 0.1};
      spec.stages = {{"put the dragged object into the base", {into}}};
    });
  }

 private:
  // the {scene} image: the dragged object and a scene distractor of another texture
  static Placeholder SceneOfTheDraggedObject(Rng& rng, const assets::LevelSets& sets,
                                             const world::ObjectSpec& dragged) {
    EpisodeSpec scene;
    Layout layout(rng);
    AddRandomObject(scene, layout, rng, "dragged_obj", dragged.kind, dragged.texture, true);
    std::string other_kind = rng.Choice(sets.dragged_objects);
    std::string other_tex = DrawOther(rng, sets.dragged_textures, dragged.texture);
    AddRandomObject(scene, layout, rng, "scene_distractor", other_kind, other_tex, true);
    const world::ObjectSpec& o = scene.scene.objects[1];
    return {"scene", Placeholder::Type::kScene, scene.scene,
            "a scene with the " + Describe(dragged) + " and the " + Describe(o)};
  }

  TaskInfo info_{"scene_understanding", 2,
                 "Put the {dragged_texture} object in {scene} into the {base_texture} object.", 3,
                 StandardLevels()};
};

}  // namespace

std::unique_ptr<Task> MakeSceneUnderstanding() { return std::make_unique<SceneUnderstanding>(); }

}  // namespace i2a::tasks::internal
