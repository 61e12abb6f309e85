#include "i2a/tasks/prompt_assets.h"

#include <sys/mman.h>

#include <cstring>
#include <functional>
#include <list>
#include <map>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <optional>
#include <string_view>

#include "i2a/core/error.h"
#include "i2a/world/model_builder.h"

namespace i2a::tasks {
namespace {

// Pixels kept in memory of their own (an anonymous mapping), outside malloc's heap: long-lived
// blocks scattered among the megabytes each world allocates and frees kept the heap from
// reusing them, and 8 MB of kept pictures grew a bench worker's heap by 70 MB over 180 episodes.
class Pixels {
 public:
  explicit Pixels(size_t bytes) : bytes_(bytes) {
    if (bytes_ == 0) return;
    void* p = mmap(nullptr, bytes_, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    if (p == MAP_FAILED) throw Error("prompt pictures: cannot map memory for a kept picture");
    data_ = static_cast<uint8_t*>(p);
  }
  ~Pixels() {
    if (data_) munmap(data_, bytes_);
  }
  Pixels(const Pixels&) = delete;
  Pixels& operator=(const Pixels&) = delete;

  uint8_t* data() const { return data_; }
  size_t size() const { return bytes_; }
  // what the mapping takes: whole pages
  size_t mapped() const { return (bytes_ + 4095) / 4096 * 4096; }

 private:
  size_t bytes_;
  uint8_t* data_ = nullptr;
};

// a view as the rectangle around its pixels that are not zero in the RGB image or the ids
// (outside it both are zero): an object alone on black costs a few kilobytes
class PackedView {
 public:
  explicit PackedView(const world::View& v)
      : size_(v.rgb.size()), box_(Box(v)), pixels_(box_.area() * 4) {
    if (pixels_.size() == 0) return;
    cv::Mat rgb(box_.size(), CV_8UC3, pixels_.data());
    cv::Mat ids(box_.size(), CV_8UC1, pixels_.data() + box_.area() * 3);
    v.rgb(box_).copyTo(rgb);
    v.segmentation(box_).copyTo(ids);
  }

  world::View Unpack() const {
    world::View v;
    if (size_.empty()) return v;
    v.rgb = Image::zeros(size_, CV_8UC3);
    v.segmentation = cv::Mat::zeros(size_, CV_8UC1);
    if (pixels_.size() == 0) return v;
    cv::Mat(box_.size(), CV_8UC3, pixels_.data()).copyTo(v.rgb(box_));
    cv::Mat(box_.size(), CV_8UC1, pixels_.data() + box_.area() * 3).copyTo(v.segmentation(box_));
    return v;
  }

  size_t bytes() const { return pixels_.mapped(); }

 private:
  static cv::Rect Box(const world::View& v) {
    if (v.rgb.empty()) return {};
    cv::Mat lit;
    cv::cvtColor(v.rgb, lit, cv::COLOR_RGB2GRAY);  // zero only where R, G and B are
    return cv::boundingRect((lit != 0) | (v.segmentation != 0));
  }

  cv::Size size_;
  cv::Rect box_;
  Pixels pixels_;
};

// A placeholder's picture is a function of its model alone (the world is deterministic bit for
// bit, and a picture's scene has nothing that moves), and episodes draw the same ones again and
// again: the same object and texture alone on black recur across seeds (300 visual_manipulation
// episodes draw 249 different pictures of 600), and a task's scenes repeat their frames. So
// pictures are kept by what is drawn: the model's MJCF text and the bytes of every file it names
// (meshes, textures), and the views asked for, hashed twice over with two different 64-bit
// hashes (a collision of both is as likely as guessing a 128-bit number). Building the files is
// a tenth of a picture's cost (compiling the model, uploading and drawing it is the rest). Up to
// kBytes of mapped pixels are kept (about 500 object pictures), the least recently used going
// first.
class PictureCache {
 public:
  static constexpr size_t kBytes = 4 << 20;
  using Key = std::pair<uint64_t, uint64_t>;

  static Key KeyOf(const world::SceneSpec& scene, const world::WorldOptions& options,
                   PromptViews views) {
    world::ModelFiles files = world::BuildModelFiles(scene, options);
    std::string text = files.xml;
    text += views == PromptViews::kTop ? "\ntop" : "\ntop+front";
    for (const auto& [name, bytes] : files.files) {
      text += "\n" + name + " " + std::to_string(bytes.size()) + "\n";
      text.append(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    }
    return {std::hash<std::string>{}(text), Fnv1a(text)};
  }

  // the picture kept for `key`, in pixels of the caller's own
  std::optional<PromptImage> Find(const Key& key) {
    std::lock_guard lock(mutex_);
    auto it = index_.find(key);
    if (it == index_.end()) return std::nullopt;
    order_.splice(order_.begin(), order_, it->second);  // the most recently used first
    const Picture& p = *it->second;
    return PromptImage{{}, {}, p.top.Unpack(), p.front.Unpack()};
  }

  void Keep(const Key& key, const PromptImage& image) {
    std::lock_guard lock(mutex_);
    if (index_.count(key)) return;
    order_.emplace_front(key, image);
    index_[key] = order_.begin();
    bytes_ += order_.front().bytes();
    while (bytes_ > kBytes && order_.size() > 1) {
      bytes_ -= order_.back().bytes();
      index_.erase(order_.back().key);
      order_.pop_back();
    }
  }

 private:
  struct Picture {
    Picture(const Key& k, const PromptImage& image) : key(k), top(image.top), front(image.front) {}
    size_t bytes() const { return top.bytes() + front.bytes(); }
    Key key;
    PackedView top, front;
  };

  static uint64_t Fnv1a(std::string_view text) {
    uint64_t h = 14695981039346656037ull;
    for (unsigned char c : text) h = (h ^ c) * 1099511628211ull;
    return h;
  }

  std::mutex mutex_;
  std::list<Picture> order_;
  std::map<Key, std::list<Picture>::iterator> index_;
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
    PictureCache::Key key = PictureCache::KeyOf(p.scene, options, views);
    std::optional<PromptImage> kept = Pictures().Find(key);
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
