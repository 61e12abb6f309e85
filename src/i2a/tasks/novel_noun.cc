// Task 07 novel_noun: "This is a {novel_name_dragged_obj} {dragged_obj_1}." and "This is a
// {novel_name_base_obj} {base_obj}." in shuffled order, then "Put a {novel_name_dragged_obj}
// into a {novel_name_base_obj}." Two distinct nouns of dax, blicket, wug and zup name the two
// objects, defined only by their neutral-grey images. One base, one dragged object and one
// distractor whose shape differs from both. Success: the dragged object within 0.1 m of the base.
#include "i2a/tasks/novel_words.h"
#include "i2a/tasks/sampling.h"
#include "i2a/tasks/task_factories.h"

namespace i2a::tasks::internal {
namespace {

class NovelNoun : public Task {
 public:
  const TaskInfo& info() const override { return info_; }

  EpisodeSpec Sample(assets::Level level, uint64_t seed) const override {
    return SampleEpisode(
        info_, level, seed,
        [&](Rng& rng, const assets::LevelSets& sets, EpisodeSpec& spec, Layout& layout) {
          auto [dragged_noun, base_noun] = DrawNouns(rng);
          spec.words = {{kDraggedNounSlot, dragged_noun}, {kBaseNounSlot, base_noun}};
          spec.prompt = WithWords(NounDefinitions(rng, "dragged_obj_1") + " Put a {" +
                                      kDraggedNounSlot + "} into a {" + kBaseNounSlot + "}.",
                                  spec.words);
          std::string drag_kind = rng.Choice(sets.dragged_objects);
          int b = AddRandomObject(spec, layout, rng, "base_obj",
                                  rng.Choice(sets.BaseObjectsFor(info_.name)),
                                  rng.Choice(sets.base_textures), true);
          int d = AddRandomObject(spec, layout, rng, "dragged_obj", drag_kind,
                                  rng.Choice(sets.dragged_textures), false);
          // base shapes are no dragged shapes, so another dragged shape differs from both
          int x = AddRandomObject(spec, layout, rng, "distractor",
                                  DrawOther(rng, sets.dragged_objects, drag_kind),
                                  rng.Choice(sets.dragged_textures), false);
          spec.bases = {b};
          spec.dragged = {d};
          spec.distractors = {x};
          const world::ObjectSpec& base = spec.scene.objects[b - 1];
          spec.placeholders = {NeutralPlaceholder("dragged_obj_1", spec.scene.objects[d - 1]),
                               NeutralPlaceholder("base_obj", base)};
          // the images name shapes after a noun ("a dax letter A"): no article to add
          spec.language = spec.prompt;
          for (const Placeholder& p : spec.placeholders) {
            spec.language = ReplaceToken(spec.language, "{" + p.name + "}", p.description);
          }
          Goal into{.object = d, .target = base.position, .pos_eps = 0.1};
          spec.stages = {{"put the dragged object into the base", {into}}};
        });
  }

 private:
  TaskInfo info_{"novel_noun", 7,
                 "This is a {novel_name_dragged_obj} {dragged_obj_1}. This is a "
                 "{novel_name_base_obj} {base_obj}. Put a {novel_name_dragged_obj} into a "
                 "{novel_name_base_obj}.",
                 3, StandardLevels()};
};

}  // namespace

std::unique_ptr<Task> MakeNovelNoun() { return std::make_unique<NovelNoun>(); }

}  // namespace i2a::tasks::internal
