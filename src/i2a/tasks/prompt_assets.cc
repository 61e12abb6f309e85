#include "i2a/tasks/prompt_assets.h"

#include <functional>
#include <list>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string_view>
#include <unordered_map>

#include "i2a/world/model_builder.h"

namespace i2a::tasks {
namespace {

// A placeholder's picture is a function of its model alone (the world is deterministic bit for
// bit, and a picture's scene has nothing that moves), and episodes draw the same ones again and
// again: the same object and texture alone on black recur across seeds (300 visual_manipulation
// episodes draw 249 different pictures of 600), and a task's scenes repeat their frames. So
// pictures are kept by what is drawn: the model's MJCF text and the bytes of every file it names
// (meshes, textures), hashed, and the views asked for. Building the files is a tenth of a
// picture's cost (compiling the model, uploading and drawing it is the rest). A picture is kept
// as the rectangle around everything that is not black and empty, so an object alone on black
// costs a few kilobytes; up to kBytes are kept, the least recently used going first.
class PictureCache {
 public:
  static constexpr size_t kBytes = 8 << 20;

  static std::string Key(const world::SceneSpec& scene, const world::WorldOptions& options,
                         PromptViews views) {
    world::ModelFiles files = world::BuildModelFiles(scene, options);
    std::string key = files.xml;
    key += views == PromptViews::kTop ? "\ntop" : "\ntop+front";
    for (const auto& [name, bytes] : files.files) {
      std::string_view data(reinterpret_cast<const char*>(bytes.data()), bytes.size());
      key += "\n" + name + " " + std::to_string(bytes.size()) + " " +
             std::to_string(std::hash<std::string_view>{}(data));
    }
    return key;
  }

  std::optional<PromptImage> Find(const std::string& key) {
    std::lock_guard lock(mutex_);
    auto it = index_.find(key);
    if (it == index_.end()) return std::nullopt;
    order_.splice(order_.begin(), order_, it->second);  // the most recently used first
    const Picture& p = it->second->second;
    return PromptImage{{}, {}, p.top.Unpack(), p.front.Unpack()};
  }

  void Keep(const std::string& key, const PromptImage& image) {
    std::lock_guard lock(mutex_);
    if (index_.count(key)) return;
    Picture p{Packed(image.top), Packed(image.front)};
    bytes_ += p.bytes();
    order_.emplace_front(key, std::move(p));
    index_[key] = order_.begin();
    while (bytes_ > kBytes && order_.size() > 1) {
      bytes_ -= order_.back().second.bytes();
      index_.erase(order_.back().first);
      order_.pop_back();
    }
  }

 private:
  // a view as the rectangle around its pixels that are not zero in the RGB image or the ids
  // (outside it both are zero)
  struct Packed {
    cv::Size size;
    cv::Rect box;
    cv::Mat rgb, segmentation;  // the rectangle's pixels

    explicit Packed(const world::View& v) : size(v.rgb.size()) {
      if (v.rgb.empty()) return;
      cv::Mat lit;
      cv::cvtColor(v.rgb, lit, cv::COLOR_RGB2GRAY);  // zero only where R, G and B are
      lit = (lit != 0) | (v.segmentation != 0);
      box = cv::boundingRect(lit);
      rgb = v.rgb(box).clone();
      segmentation = v.segmentation(box).clone();
    }

    world::View Unpack() const {
      world::View v;
      if (size.empty()) return v;
      v.rgb = Image::zeros(size, CV_8UC3);
      v.segmentation = cv::Mat::zeros(size, CV_8UC1);
      rgb.copyTo(v.rgb(box));
      segmentation.copyTo(v.segmentation(box));
      return v;
    }

    size_t bytes() const { return rgb.total() * 3 + segmentation.total(); }
  };

  struct Picture {
    Packed top, front;
    size_t bytes() const { return top.bytes() + front.bytes() + 256; }
  };

  using Entry = std::pair<std::string, Picture>;
  std::mutex mutex_;
  std::list<Entry> order_;
  std::unordered_map<std::string, std::list<Entry>::iterator> index_;
  size_t bytes_ = 0;
};

PictureCache& Pictures() {
  static PictureCache* cache = new PictureCache;  // never destroyed: threads may still draw
  return *cache;
}

PromptImage Render(const Placeholder& p, const world::WorldOptions& options, PromptViews views) {
  world::World w(p.scene, options);
  PromptImage image{p.name, p.type, w.Observe(world::ViewName::kTop), {}};
  if (views == PromptViews::kTopAndFront) image.front = w.Observe(world::ViewName::kFront);
  return image;
}

}  // namespace

std::vector<PromptImage> RenderPlaceholders(const EpisodeSpec& spec,
                                            const world::WorldOptions& options, PromptViews views) {
  std::vector<PromptImage> images;
  for (const Placeholder& p : spec.placeholders) {
    std::string key = PictureCache::Key(p.scene, options, views);
    std::optional<PromptImage> kept = Pictures().Find(key);  // pixels of its own
    if (!kept) {
      kept = Render(p, options, views);
      Pictures().Keep(key, *kept);
    }
    PromptImage image = std::move(*kept);
    image.name = p.name;
    image.type = p.type;
    images.push_back(std::move(image));
  }
  return images;
}

}  // namespace i2a::tasks
