#include "i2a/tasks/picture_cache.h"

#include <gtest/gtest.h>

#include "i2a/tasks/prompt_assets.h"
#include "i2a/tasks/task.h"

namespace i2a::tasks {
namespace {

using assets::Level;

bool SamePixels(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::norm(a, b, cv::NORM_INF) == 0;
}

world::View Drawn(const world::SceneSpec& scene, world::ViewName view) {
  world::World w(scene, {});
  return w.Observe(view);
}

// a task's prompt with an object alone on black and one with a whole scene
std::vector<Placeholder> SomePlaceholders() {
  std::vector<Placeholder> out = FindTask("visual_manipulation").Sample(Level::kL1, 3).placeholders;
  for (const Placeholder& p : FindTask("rearrange").Sample(Level::kL1, 4).placeholders) {
    if (p.type == Placeholder::Type::kScene) out.push_back(p);
  }
  return out;
}

TEST(PictureCache, GivesBackTheVeryPixelsOfADrawing) {
  PictureCache cache;
  std::vector<Placeholder> placeholders = SomePlaceholders();
  ASSERT_GE(placeholders.size(), 3u);
  for (const Placeholder& p : placeholders) {
    for (world::ViewName view : {world::ViewName::kTop, world::ViewName::kFront}) {
      world::View drawn = Drawn(p.scene, view);
      std::string key = PictureKey(p.scene, {}, view);
      EXPECT_FALSE(cache.Find(key));
      cache.Insert(key, drawn);
      std::optional<world::View> kept = cache.Find(key);
      ASSERT_TRUE(kept) << p.name;
      EXPECT_TRUE(SamePixels(kept->rgb, drawn.rgb)) << p.name;
      EXPECT_TRUE(SamePixels(kept->segmentation, drawn.segmentation)) << p.name;
      // a copy: the caller may write into it
      kept->rgb.setTo(cv::Scalar(255, 255, 255));
      EXPECT_TRUE(SamePixels(cache.Find(key)->rgb, drawn.rgb)) << p.name;
    }
  }
  // two finds of each of two views of every placeholder
  EXPECT_EQ(cache.hits(), 2 * 2 * static_cast<int>(placeholders.size()));
}

TEST(PictureCache, PromptImagesFromTheCacheEqualFreshDrawings) {
  EpisodeSpec spec = FindTask("visual_manipulation").Sample(Level::kL2, 11);
  for (int round = 0; round < 2; ++round) {  // the second round comes from the cache
    std::vector<PromptImage> images = RenderPlaceholders(spec, {});
    ASSERT_EQ(images.size(), spec.placeholders.size());
    for (size_t i = 0; i < images.size(); ++i) {
      const world::SceneSpec& scene = spec.placeholders[i].scene;
      EXPECT_TRUE(SamePixels(images[i].top.rgb, Drawn(scene, world::ViewName::kTop).rgb));
      EXPECT_TRUE(SamePixels(images[i].front.segmentation,
                             Drawn(scene, world::ViewName::kFront).segmentation));
    }
  }
}

TEST(PictureCache, EveryFieldThatChangesPixelsChangesTheKey) {
  world::SceneSpec scene = SomePlaceholders()[0].scene;
  std::string key = PictureKey(scene, {}, world::ViewName::kTop);
  EXPECT_EQ(PictureKey(scene, {}, world::ViewName::kTop), key);
  EXPECT_NE(PictureKey(scene, {}, world::ViewName::kFront), key);
  EXPECT_NE(PictureKey(scene, {.shadows = false}, world::ViewName::kTop), key);
  EXPECT_NE(PictureKey(scene, {.scale = 2}, world::ViewName::kTop), key);
  EXPECT_NE(PictureKey(scene, {}, world::ViewName::kTop, /*segmented=*/false), key);
  auto changed = [&](auto change) {
    world::SceneSpec s = scene;
    change(s.objects[0]);
    return PictureKey(s, {}, world::ViewName::kTop);
  };
  EXPECT_NE(changed([](world::ObjectSpec& o) { o.texture += "x"; }), key);
  EXPECT_NE(changed([](world::ObjectSpec& o) { o.yaw += 1e-9; }), key);
  EXPECT_NE(changed([](world::ObjectSpec& o) { o.position.z += 1e-9; }), key);
  EXPECT_NE(changed([](world::ObjectSpec& o) { o.shape.parts[0].position.x += 1e-9; }), key);
  EXPECT_NE(changed([](world::ObjectSpec& o) { o.fixed = !o.fixed; }), key);
  world::SceneSpec on_table = scene;
  on_table.table = !on_table.table;
  EXPECT_NE(PictureKey(on_table, {}, world::ViewName::kTop), key);
}

// the same object shown for another role (its name), under another catalogue name or scale: the
// model is built from the shape, texture and pose alone, so the pixels and the key are the same
TEST(PictureCache, FieldsTheModelNeverReadsShareTheKey) {
  world::SceneSpec scene = SomePlaceholders()[0].scene;
  world::SceneSpec renamed = scene;
  renamed.objects[0].name = "base_obj";
  renamed.objects[0].kind = "another kind";
  renamed.objects[0].scale *= 2;
  for (world::ViewName view : {world::ViewName::kTop, world::ViewName::kFront}) {
    EXPECT_EQ(PictureKey(renamed, {}, view), PictureKey(scene, {}, view));
    world::View a = Drawn(scene, view), b = Drawn(renamed, view);
    EXPECT_TRUE(SamePixels(a.rgb, b.rgb));
    EXPECT_TRUE(SamePixels(a.segmentation, b.segmentation));
  }
}

TEST(PictureCache, KeepsWithinItsBytesDroppingTheLeastRecentlyUsed) {
  world::View a = Drawn(SomePlaceholders()[0].scene, world::ViewName::kTop);
  PictureCache probe;
  probe.Insert("a", a);
  size_t one = probe.bytes();
  ASSERT_GT(one, 0u);
  // an object on black is kept as its box, far smaller than the whole picture
  EXPECT_LT(one, a.rgb.total() * a.rgb.elemSize() / 4);
  PictureCache cache(2 * one + 1);
  cache.Insert("a", a);
  cache.Insert("b", a);
  EXPECT_TRUE(cache.Find("a"));  // a is now the most recently used
  cache.Insert("c", a);
  EXPECT_TRUE(cache.Find("a"));
  EXPECT_FALSE(cache.Find("b"));
  EXPECT_TRUE(cache.Find("c"));
  EXPECT_LE(cache.bytes(), 2 * one + 1);
}

}  // namespace
}  // namespace i2a::tasks
