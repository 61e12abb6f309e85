#include "i2a/tasks/sampling.h"

#include <algorithm>
#include <cmath>

#include "i2a/assets/catalogue.h"
#include "i2a/assets/partitions.h"
#include "i2a/world/workspace.h"

namespace i2a::tasks {
namespace {

constexpr int kPlaceTries = 200;

}  // namespace

world::ObjectSpec MakeObject(const std::string& name, const std::string& kind,
                             const std::string& texture, const Vec3& position, double yaw,
                             bool fixed) {
  const assets::ObjectKind& k = assets::FindKind(kind);
  world::ObjectSpec o;
  o.name = name;
  o.kind = kind;
  o.shape = assets::KindShape(k, 1.0);
  o.scale = 1.0;
  o.texture = texture;
  o.position = position;
  o.yaw = yaw;
  o.fixed = fixed;
  o.collides = k.collides;
  return o;
}

double FootprintRadius(const world::ObjectSpec& object) {
  return assets::FindKind(object.kind).radius * object.scale;
}

std::string Describe(const world::ObjectSpec& object) {
  return object.texture + " " + object.kind;
}

world::SceneSpec ObjectAssetScene(const world::ObjectSpec& object) {
  world::SceneSpec s;
  s.table = false;
  world::ObjectSpec o = object;
  o.position = {0.5, 0, 0};
  o.yaw = M_PI / 2;
  o.fixed = true;  // a picture, not a simulation: nothing should tip over
  s.objects.push_back(o);
  return s;
}

namespace {

std::vector<std::string> Concatenated(const std::vector<std::string>& a,
                                      const std::vector<std::string>& b) {
  std::vector<std::string> out = a;
  out.insert(out.end(), b.begin(), b.end());
  return out;
}

}  // namespace

const std::vector<std::string>& DefaultDraggedObjects() {
  static const std::vector<std::string> kinds =
      Concatenated(assets::LevelPartition(assets::Level::kL1).dragged_objects,
                   assets::LevelPartition(assets::Level::kL3).dragged_objects);
  return kinds;
}

const std::vector<std::string>& DefaultBaseObjects() {
  static const std::vector<std::string> kinds =
      Concatenated(assets::LevelPartition(assets::Level::kL1).base_objects,
                   assets::LevelPartition(assets::Level::kL3).base_objects);
  return kinds;
}

std::vector<std::string> WithShorterBlock(const std::vector<std::string>& kinds) {
  std::vector<std::string> out = {"shorter block"};
  for (const std::string& k : kinds) {
    if (k != "block") out.push_back(k);
  }
  return out;
}

bool Layout::IsFree(const Vec3& c, double radius, double gap) const {
  const world::Bounds& b = world::kBounds;
  if (c.x - radius < b.x_min || c.x + radius > b.x_max || c.y - radius < b.y_min ||
      c.y + radius > b.y_max) {
    return false;
  }
  for (const Circle& o : circles_) {
    if (std::hypot(c.x - o.centre.x, c.y - o.centre.y) < radius + o.radius + gap) return false;
  }
  return true;
}

std::optional<Vec3> Layout::Place(double radius, double gap) {
  const world::Bounds& b = world::kBounds;
  for (int i = 0; i < kPlaceTries; ++i) {
    Vec3 c{rng_.Uniform(b.x_min + radius, b.x_max - radius),
           rng_.Uniform(b.y_min + radius, b.y_max - radius), 0};
    if (IsFree(c, radius, gap)) {
      Occupy(c, radius);
      return c;
    }
  }
  return std::nullopt;
}

double RandomYaw(Rng& rng) { return rng.Uniform(0, 2 * M_PI); }

Goal TurnedGoal(int id, const world::ObjectSpec& object, int angle, double pos_eps) {
  return {.object = id,
          .target = object.position,
          .pos_eps = pos_eps,
          .check_yaw = true,
          .yaw = object.yaw - DegToRad(angle),
          .symmetry = assets::FindKind(object.kind).symmetry};
}

Vec3 PlaceOrRetry(Layout& layout, double radius, double gap) {
  std::optional<Vec3> p = layout.Place(radius, gap);
  if (!p) throw ResampleNeeded{};
  return *p;
}

EpisodeSpec NewSpec(const TaskInfo& info, assets::Level level, uint64_t seed) {
  EpisodeSpec spec;
  spec.task = info.name;
  spec.level = level;
  spec.seed = seed;
  spec.prompt = info.templ;
  spec.max_steps = info.max_steps;
  return spec;
}

int AddObject(EpisodeSpec& spec, world::ObjectSpec object) {
  spec.scene.objects.push_back(std::move(object));
  return world::ObjectId(spec.scene.objects.size() - 1);
}

int AddRandomObject(EpisodeSpec& spec, Layout& layout, Rng& rng, const std::string& name,
                    const std::string& kind, const std::string& texture, bool fixed) {
  world::ObjectSpec o = MakeObject(name, kind, texture, {}, 0, fixed);
  o.position = PlaceOrRetry(layout, FootprintRadius(o));
  o.yaw = RandomYaw(rng);
  return AddObject(spec, std::move(o));
}

Placeholder ObjectPlaceholder(const std::string& name, const world::ObjectSpec& object) {
  return {name, Placeholder::Type::kObject, ObjectAssetScene(object), Describe(object)};
}

Placeholder ScenePlaceholder(const std::string& name, std::vector<world::ObjectSpec> objects,
                             const std::string& description) {
  world::SceneSpec scene;
  for (world::ObjectSpec& o : objects) o.fixed = true;
  scene.objects = std::move(objects);
  return {name, Placeholder::Type::kScene, std::move(scene), description};
}

std::string ReplaceToken(std::string text, const std::string& token, const std::string& with) {
  for (size_t at = text.find(token); at != std::string::npos;
       at = text.find(token, at + with.size())) {
    text.replace(at, token.size(), with);
  }
  return text;
}

std::string WithWords(std::string text,
                      const std::vector<std::pair<std::string, std::string>>& words) {
  for (const auto& [slot, word] : words)
    text = ReplaceToken(std::move(text), "{" + slot + "}", word);
  return text;
}

std::string FillTemplate(const std::string& templ, const std::vector<Placeholder>& placeholders) {
  std::string out = templ;
  for (const Placeholder& p : placeholders) {
    std::string token = "{" + p.name + "}";
    for (size_t at = out.find(token); at != std::string::npos; at = out.find(token)) {
      bool has_article = (at >= 4 && out.compare(at - 4, 4, "the ") == 0) ||
                         (at >= 5 && out.compare(at - 5, 5, "same ") == 0);
      out.replace(at, token.size(), (has_article ? "" : "the ") + p.description);
    }
  }
  return out;
}

std::string DrawOther(Rng& rng, const std::vector<std::string>& list, const std::string& not_this) {
  for (int i = 0; i < 1000; ++i) {
    const std::string& pick = rng.Choice(list);
    if (pick != not_this) return pick;
  }
  throw ResampleNeeded{};
}

std::pair<std::string, std::string> DrawDistinct(
    Rng& rng, const std::vector<std::string>& kinds, const std::vector<std::string>& textures,
    const std::vector<std::pair<std::string, std::string>>& avoid) {
  for (int i = 0; i < 1000; ++i) {
    std::pair<std::string, std::string> pick{rng.Choice(kinds), rng.Choice(textures)};
    if (std::find(avoid.begin(), avoid.end(), pick) == avoid.end()) return pick;
  }
  throw ResampleNeeded{};
}

}  // namespace i2a::tasks
