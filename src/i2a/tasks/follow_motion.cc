// Task 10 follow_motion (L4): "Follow this motion for {dragged_obj}: {frame_0} {frame_1}
// {frame_2}." Five points on a circle of radius 0.19 m around (0.5, 0), at multiples of 72
// degrees; the object starts on one and each of two moves goes one point either way. Frame k
// shows the object at point k with a distractor at the centre. The object must reach point 1,
// then point 2 (0.1 m); an action that meets neither fails. The distractor is not checked.
#include <cmath>

#include "i2a/tasks/sampling.h"
#include "i2a/tasks/task_factories.h"

namespace i2a::tasks::internal {
namespace {

constexpr int kPoints = 5, kMoves = 2;
constexpr double kRadius = 0.19;
const Vec3 kCentre{0.5, 0, 0};

Vec3 Point(int k) {
  double a = 2 * M_PI * k / kPoints;
  return {kCentre.x + kRadius * std::cos(a), kCentre.y + kRadius * std::sin(a), 0};
}

class FollowMotion : public Task {
 public:
  const TaskInfo& info() const override { return info_; }

  EpisodeSpec Sample(assets::Level level, uint64_t seed) const override {
    return SampleEpisode(info_, level, seed, [&](Rng& rng, const assets::LevelSets& sets,
                                                 EpisodeSpec& spec, Layout&) {
      const std::vector<std::string>& kinds = DefaultDraggedObjects();
      const std::vector<std::string>& textures = sets.dragged_textures_without_base;
      std::vector<int> path = {static_cast<int>(rng.UniformInt(0, kPoints - 1))};
      for (int m = 0; m < kMoves; ++m) {
        path.push_back((path.back() + (rng.Bernoulli(0.5) ? 1 : kPoints - 1)) % kPoints);
      }
      std::pair<std::string, std::string> look{rng.Choice(kinds), rng.Choice(textures)};
      int d = AddObject(spec, MakeObject("dragged_obj", look.first, look.second,
                                         Point(path[0]), 0, false));
      auto other = DrawDistinct(rng, kinds, textures, {look});
      // in the scene only: VIMA does not check it, so it is no distractor for the judge
      AddObject(spec, MakeObject("centre_obj", other.first, other.second, kCentre, 0, false));
      spec.dragged = {d};
      spec.placeholders = {ObjectPlaceholder("dragged_obj", spec.scene.objects[d - 1])};
      for (int k = 0; k <= kMoves; ++k) {
        world::ObjectSpec o = spec.scene.objects[d - 1];
        o.position = Point(path[k]);
        auto shown = DrawDistinct(rng, kinds, textures, {look});
        world::ObjectSpec centre = MakeObject("centre_obj", shown.first, shown.second, kCentre,
                                              0, true);
        spec.placeholders.push_back(ScenePlaceholder(
            "frame_" + std::to_string(k), {o, centre},
            "the " + Describe(o) + " at point " + std::to_string(path[k]) + " of the circle"));
        if (k > 0) {
          Goal reach{.object = d, .target = o.position, .pos_eps = 0.1};
          spec.stages.push_back({"reach frame " + std::to_string(k), {reach}});
        }
      }
      spec.fail_without_progress = true;
    });
  }

 private:
  // VIMA's reset overwrites the step budget its difficulty sets (4) with 2
  TaskInfo info_{"follow_motion", 10,
                 "Follow this motion for {dragged_obj}: {frame_0} {frame_1} {frame_2}.", 2,
                 {assets::Level::kL4}};
};

}  // namespace

std::unique_ptr<Task> MakeFollowMotion() { return std::make_unique<FollowMotion>(); }

}  // namespace i2a::tasks::internal
