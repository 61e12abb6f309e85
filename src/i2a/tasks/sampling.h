// Shared pieces of task sampling: catalogue objects as scene objects, free table space without
// overlap, descriptions for pure-language prompts, and prompt-asset scenes.
//
//   tasks::Layout layout(rng);
//   std::optional<Vec3> p = layout.Place(radius);       // a free spot, now taken
//   world::ObjectSpec o = tasks::MakeObject("dragged_obj", "heart", "red", *p, yaw, false);
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "i2a/core/rng.h"
#include "i2a/tasks/episode_spec.h"
#include "i2a/tasks/task.h"
#include "i2a/world/scene.h"

namespace i2a::tasks {

// a catalogue object at scale 1 with its footprint centre at `position` (z = its bottom)
world::ObjectSpec MakeObject(const std::string& name, const std::string& kind,
                             const std::string& texture, const Vec3& position, double yaw,
                             bool fixed);
// the radius of the circle around the footprint centre that holds the whole footprint
double FootprintRadius(const world::ObjectSpec& object);
// "red and blue stripe heart" (prompts add the article)
std::string Describe(const world::ObjectSpec& object);
// the prompt image scene of one object: alone, no table, at (0.5, 0) with yaw pi/2
world::SceneSpec ObjectAssetScene(const world::ObjectSpec& object);
// VIMA's default object lists, for tasks (L4) whose partition gives none: the 19 dragged kinds
// (OBJ19: L1's and L3's) and the 6 bases (BASE6)
const std::vector<std::string>& DefaultDraggedObjects();
const std::vector<std::string>& DefaultBaseObjects();
// `kinds` with the block replaced by the shorter block, as the same-attribute tasks draw
std::vector<std::string> WithShorterBlock(const std::vector<std::string>& kinds);

// Free-space bookkeeping: circles on the workspace that sampled objects may not overlap.
class Layout {
 public:
  explicit Layout(Rng& rng) : rng_(rng) {}
  // a random spot whose circle of `radius` lies in the workspace and clears every occupied
  // circle by `gap`; the circle is then occupied. Nothing after many failed draws.
  std::optional<Vec3> Place(double radius, double gap = 0.01);
  // whether that circle is free
  bool IsFree(const Vec3& centre, double radius, double gap) const;
  void Occupy(const Vec3& centre, double radius) { circles_.push_back({centre, radius}); }

 private:
  struct Circle {
    Vec3 centre;
    double radius;
  };
  Rng& rng_;
  std::vector<Circle> circles_;
};

// a yaw uniform in [0, 2 pi)
double RandomYaw(Rng& rng);
// VIMA's rotation angles in degrees (rotate, twist); positive turns clockwise seen from above
inline const std::vector<int> kRotationAngles = {30, 60, 90, 120, 150};
// the goal that object `id`, sampled as `object`, stays within `pos_eps` of its start turned
// `angle` degrees clockwise (target yaw = start yaw - angle), modulo its symmetry
Goal TurnedGoal(int id, const world::ObjectSpec& object, int angle, double pos_eps);

// a new spec with the task's fixed fields filled in
EpisodeSpec NewSpec(const TaskInfo& info, assets::Level level, uint64_t seed);

// Thrown inside a sampler when a draw cannot be completed (no free space); the sampler retries
// with the next attempt's stream, so the result still depends only on (level, seed).
struct ResampleNeeded {};

// runs `draw(rng)` with streams forked from the seed for attempt 0, 1, ... until one completes
template <typename F>
auto SampleWithRetries(uint64_t seed, F draw) {
  Rng base(seed);
  for (int attempt = 0;; ++attempt) {
    Rng rng = base.Fork("attempt " + std::to_string(attempt));
    try {
      return draw(rng);
    } catch (const ResampleNeeded&) {
      if (attempt >= 100) throw;
    }
  }
}

// The sampling every task shares: the level checked, then, on the streams of SampleWithRetries,
// a new spec for (level, seed) that `fill(rng, sets, spec, layout)` completes with the level's
// sets and a free workspace.
template <typename F>
EpisodeSpec SampleEpisode(const TaskInfo& info, assets::Level level, uint64_t seed, F fill) {
  CheckLevel(info, level);
  const assets::LevelSets& sets = assets::LevelPartition(level);
  return SampleWithRetries(seed, [&](Rng& rng) {
    EpisodeSpec spec = NewSpec(info, level, seed);
    Layout layout(rng);
    fill(rng, sets, spec, layout);
    return spec;
  });
}

// the spot or ResampleNeeded
Vec3 PlaceOrRetry(Layout& layout, double radius, double gap = 0.01);

// adds a catalogue object at a free random spot with a random yaw; returns its id
int AddRandomObject(EpisodeSpec& spec, Layout& layout, Rng& rng, const std::string& name,
                    const std::string& kind, const std::string& texture, bool fixed);
// adds an object exactly as given; returns its id
int AddObject(EpisodeSpec& spec, world::ObjectSpec object);
// the placeholder showing object `id` alone
Placeholder ObjectPlaceholder(const std::string& name, const world::ObjectSpec& object);
// a scene placeholder: the objects as a picture on the table (nothing in it moves)
Placeholder ScenePlaceholder(const std::string& name, std::vector<world::ObjectSpec> objects,
                             const std::string& description);
// every {token} of `text` replaced by `with` (for word slots: "{angle}" -> "90"; a novel word may
// appear several times)
std::string ReplaceToken(std::string text, const std::string& token, const std::string& with);
// `text` with every {slot} of `words` replaced by its word
std::string WithWords(std::string text,
                      const std::vector<std::pair<std::string, std::string>>& words);
// the template with each {name} replaced by its description: "the " is added unless the
// template already says it or "same" ("Put the {dragged_obj}" -> "Put the red heart")
std::string FillTemplate(const std::string& templ, const std::vector<Placeholder>& placeholders);
// an item of `list` other than `not_this` (ResampleNeeded when there is none)
std::string DrawOther(Rng& rng, const std::vector<std::string>& list, const std::string& not_this);
// a (kind, texture) pair from the lists that differs from every pair in `avoid`
std::pair<std::string, std::string> DrawDistinct(
    Rng& rng, const std::vector<std::string>& kinds, const std::vector<std::string>& textures,
    const std::vector<std::pair<std::string, std::string>>& avoid);

}  // namespace i2a::tasks
