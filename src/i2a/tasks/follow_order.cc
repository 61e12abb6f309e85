// Task 11 follow_order: "Stack objects in this order {frame_0} {frame_1} {frame_2}." Three
// objects of one shape in distinct textures stand at the sites x = 0.5, y in {-0.25, 0, 0.25};
// a distractor of another shape stands elsewhere. Two moves, uniform over the 24 legal ones,
// each carry the top object of a site onto another site; the frames show the sites before and
// after each move. Each move's object must reach its site (0.1 m, xy), in order; an action that
// meets no new goal fails.
#include "i2a/tasks/sampling.h"
#include "i2a/tasks/task_factories.h"

namespace i2a::tasks::internal {
namespace {

const double kSiteY[] = {-0.25, 0.0, 0.25};
constexpr int kSites = 3, kMoves = 2;

class FollowOrder : public Task {
 public:
  const TaskInfo& info() const override { return info_; }

  EpisodeSpec Sample(assets::Level level, uint64_t seed) const override {
    return SampleEpisode(info_, level, seed, [&](Rng& rng, const assets::LevelSets& sets,
                                                 EpisodeSpec& spec, Layout& layout) {
      std::string kind = rng.Choice(sets.dragged_objects);
      std::vector<std::string> textures = sets.dragged_textures_without_base;
      rng.Shuffle(textures);
      std::vector<std::vector<int>> stacks(kSites);  // object ids per site, bottom first
      for (int s = 0; s < kSites; ++s) {
        world::ObjectSpec o = MakeObject("dragged_obj_" + std::to_string(s), kind, textures[s],
                                         {0.5, kSiteY[s], 0}, 0, false);
        layout.Occupy(o.position, FootprintRadius(o));
        stacks[s].push_back(AddObject(spec, std::move(o)));
        spec.dragged.push_back(stacks[s].back());
      }
      spec.distractors = {AddRandomObject(spec, layout, rng, "distractor",
                                          DrawOther(rng, sets.dragged_objects, kind),
                                          rng.Choice(textures), false)};
      spec.placeholders = {Frame(spec, stacks, 0)};
      for (int m = 0; m < kMoves; ++m) {
        auto [from, to] = DrawMove(rng, stacks);
        int id = stacks[from].back();
        stacks[from].pop_back();
        stacks[to].push_back(id);
        Goal moved{.object = id, .target = {0.5, kSiteY[to], 0}, .pos_eps = 0.1};
        spec.stages.push_back({"move " + std::to_string(m + 1), {moved}});
        spec.placeholders.push_back(Frame(spec, stacks, m + 1));
      }
      spec.scene.stacked = true;  // onto each other, or into one base
      spec.fail_without_progress = true;
    });
  }

 private:
  // a uniform legal move: from a site with objects onto another site
  static std::pair<int, int> DrawMove(Rng& rng, const std::vector<std::vector<int>>& stacks) {
    std::vector<std::pair<int, int>> moves;
    for (int from = 0; from < kSites; ++from) {
      if (stacks[from].empty()) continue;
      for (int to = 0; to < kSites; ++to) {
        if (to != from) moves.push_back({from, to});
      }
    }
    return rng.Choice(moves);
  }

  // the sites' objects as stacked after `k` moves, without the distractor
  static Placeholder Frame(const EpisodeSpec& spec, const std::vector<std::vector<int>>& stacks,
                           int k) {
    std::vector<world::ObjectSpec> shown;
    std::string description = "the objects stacked as";
    for (int s = 0; s < kSites; ++s) {
      for (size_t level = 0; level < stacks[s].size(); ++level) {
        world::ObjectSpec o = spec.scene.objects[stacks[s][level] - 1];
        o.position = {0.5, kSiteY[s], level * o.shape.size.z};
        description += (level == 0 ? " | " : " under ") + Describe(o);
        shown.push_back(std::move(o));
      }
    }
    return ScenePlaceholder("frame_" + std::to_string(k), std::move(shown), description);
  }

  TaskInfo info_{"follow_order", 11, "Stack objects in this order {frame_0} {frame_1} {frame_2}.",
                 4, StandardLevels()};
};

}  // namespace

std::unique_ptr<Task> MakeFollowOrder() { return std::make_unique<FollowOrder>(); }

}  // namespace i2a::tasks::internal
