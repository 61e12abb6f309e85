// A bounded cache of prompt pictures: the view of a placeholder's scene, keyed by everything
// that determines its pixels (every field of the scene and of the world options that the model
// is built from, and the view: not an object's name, kind or catalogue scale).
// Prompts show the same catalogue object with the same texture over and over, and drawing one
// means building and settling a world of its own; a hit gives back the very pixels that drawing
// it again would. A picture is kept as the box of its pixels that are not zero (an object on
// black is a small part of the image: core/boxed_image.h), the least recently used going first
// past kBytes.
//
//   tasks::PictureCache cache;
//   std::string key = tasks::PictureKey(placeholder.scene, options, world::ViewName::kTop);
//   std::optional<world::View> v = cache.Find(key);
//   if (!v) cache.Insert(key, drawn);
#pragma once

#include <cstddef>
#include <cstdint>
#include <list>
#include <mutex>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>

#include "i2a/core/boxed_image.h"
#include "i2a/world/world.h"

namespace i2a::tasks {

// the bytes of every field of `scene` and `options` that the model is built from, of `view`, and
// whether the picture has its segmentation (a picture drawn without one is another entry)
std::string PictureKey(const world::SceneSpec& scene, const world::WorldOptions& options,
                       world::ViewName view, bool segmented = true);

class PictureCache {
 public:
  static constexpr size_t kBytes = 8 << 20;

  explicit PictureCache(size_t bytes = kBytes) : capacity_(bytes) {}

  // a copy of the picture stored under `key`, if there is one
  std::optional<world::View> Find(const std::string& key);
  // stores `view` under `key` (unless it alone is larger than the cache)
  void Insert(const std::string& key, const world::View& view);

  size_t bytes() const;
  int hits() const;

 private:
  struct Entry {
    std::string key;
    BoxedImage rgb, segmentation;
    size_t bytes = 0;
  };

  void EvictPast(size_t capacity);

  size_t capacity_;
  mutable std::mutex mutex_;
  std::list<Entry> entries_;  // most recently used first
  std::unordered_map<std::string_view, std::list<Entry>::iterator> index_;  // by Entry::key
  size_t bytes_ = 0;
  int hits_ = 0;
};

}  // namespace i2a::tasks
