// Tasks 14 same_texture ("Put all objects with the same texture as {base_obj} into it.", L4) and
// 15 same_shape ("Put all objects with the same profile as {base_obj} into it."). One base, two
// targets that share its texture (14) or its profile (15), one distractor that shares neither.
// Both targets must rest within 0.125 m of the base, 0.0875 m for a bowl.
#include "i2a/assets/catalogue.h"
#include "i2a/tasks/sampling.h"
#include "i2a/tasks/task_factories.h"

namespace i2a::tasks::internal {
namespace {

using Look = std::pair<std::string, std::string>;  // (kind, texture)

// VIMA's pos_eps of these tasks; it is smaller for a bowl, whose wall is nearer its centre
double PosEpsFor(const std::string& base_kind) { return base_kind == "bowl" ? 0.0875 : 0.125; }

std::vector<std::string> WithProfile(const std::vector<std::string>& kinds,
                                     assets::Profile profile, bool same) {
  std::vector<std::string> out;
  for (const std::string& k : kinds) {
    if ((assets::FindKind(k).profile == profile) == same) out.push_back(k);
  }
  if (out.empty()) throw ResampleNeeded{};
  return out;
}

class SameAttribute : public Task {
 public:
  explicit SameAttribute(bool texture)
      : texture_(texture),
        info_(texture
                  ? TaskInfo{"same_texture", 14,
                             "Put all objects with the same texture as {base_obj} into it.", 4,
                             {assets::Level::kL4}}
                  : TaskInfo{"same_shape", 15,
                             "Put all objects with the same profile as {base_obj} into it.", 4,
                             StandardLevels()}) {}

  const TaskInfo& info() const override { return info_; }

  EpisodeSpec Sample(assets::Level level, uint64_t seed) const override {
    return SampleEpisode(info_, level, seed, [&](Rng& rng, const assets::LevelSets& sets,
                                                 EpisodeSpec& spec, Layout& layout) {
      Look base{rng.Choice(texture_ ? DefaultBaseObjects() : sets.BaseObjectsFor(info_.name)),
                rng.Choice(sets.base_textures)};
      std::vector<Look> targets;
      Look distractor;
      if (texture_) {
        std::vector<std::string> kinds = WithShorterBlock(DefaultDraggedObjects());
        for (int i = 0; i < 2; ++i) targets.push_back({rng.Choice(kinds), base.second});
        distractor = {rng.Choice(kinds), rng.Choice(sets.dragged_textures)};
      } else {
        std::vector<std::string> kinds = WithShorterBlock(sets.dragged_objects);
        assets::Profile profile = assets::FindKind(base.first).profile;
        std::vector<std::string> same = WithProfile(kinds, profile, true);
        for (int i = 0; i < 2; ++i) {
          targets.push_back({rng.Choice(same), rng.Choice(sets.dragged_textures)});
        }
        std::string other = rng.Choice(WithProfile(kinds, profile, false));
        std::string tex = DrawOther(rng, sets.dragged_textures, targets[0].second);
        if (tex == targets[1].second) throw ResampleNeeded{};
        distractor = {other, tex};
      }
      int b = AddRandomObject(spec, layout, rng, "base_obj", base.first, base.second, true);
      spec.bases = {b};
      for (size_t i = 0; i < targets.size(); ++i) {
        spec.dragged.push_back(AddRandomObject(spec, layout, rng,
                                               "dragged_obj_" + std::to_string(i),
                                               targets[i].first, targets[i].second, false));
      }
      spec.distractors = {AddRandomObject(spec, layout, rng, "distractor", distractor.first,
                                          distractor.second, false)};
      const world::ObjectSpec& base_obj = spec.scene.objects[b - 1];
      spec.placeholders = {ObjectPlaceholder("base_obj", base_obj)};
      spec.language = FillTemplate(spec.prompt, spec.placeholders);
      GoalStage all{"put every matching object into the base", {}};
      for (int id : spec.dragged) {
        all.goals.push_back(
            {.object = id, .target = base_obj.position, .pos_eps = PosEpsFor(base.first)});
      }
      spec.stages = {all};
    });
  }

 private:
  bool texture_;
  TaskInfo info_;
};

}  // namespace

std::unique_ptr<Task> MakeSameTexture() { return std::make_unique<SameAttribute>(true); }
std::unique_ptr<Task> MakeSameShape() { return std::make_unique<SameAttribute>(false); }

}  // namespace i2a::tasks::internal
