#include "i2a/tasks/picture_cache.h"

#include <type_traits>

namespace i2a::tasks {
namespace {

// appends the bytes of fields to a key (a field added to the scene, its objects or shapes, or the
// world options that reaches the model must be added here too, or two pictures could share a key);
// strings and lists carry their lengths, so that no two different scenes give the same bytes
class KeyWriter {
 public:
  template <typename T>
  void Put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    key_.append(reinterpret_cast<const char*>(&value), sizeof value);
  }
  void Put(const std::string& s) {
    Put(s.size());
    key_ += s;
  }
  template <typename T>
  void PutAll(const std::vector<T>& values) {
    static_assert(std::is_trivially_copyable_v<T>);
    Put(values.size());
    key_.append(reinterpret_cast<const char*>(values.data()), values.size() * sizeof(T));
  }
  void Put(const Vec3& v) {
    Put(v.x);
    Put(v.y);
    Put(v.z);
  }
  void Put(const assets::Part& part) {
    Put(part.type);
    Put(part.position);
    Put(part.yaw);
    Put(part.half_size);
    Put(part.mesh.vertices.size());
    for (const Vec3& v : part.mesh.vertices) Put(v);
    PutAll(part.mesh.uv);
    PutAll(part.mesh.triangles);
  }
  // the object's name, kind and catalogue scale are left out: the model is built from its shape,
  // texture and pose alone (bodies are named by index), so the same object drawn for another
  // role or task is the same picture
  void Put(const world::ObjectSpec& o) {
    Put(o.shape.parts.size());
    for (const assets::Part& part : o.shape.parts) Put(part);
    Put(o.shape.size);
    Put(o.texture);
    Put(o.position);
    Put(o.yaw);
    Put(o.fixed);
    Put(o.collides);
  }

  std::string Take() { return std::move(key_); }

 private:
  std::string key_;
};

}  // namespace

std::string PictureKey(const world::SceneSpec& scene, const world::WorldOptions& options,
                       world::ViewName view, bool segmented) {
  KeyWriter key;
  key.Put(scene.objects.size());
  for (const world::ObjectSpec& o : scene.objects) key.Put(o);
  key.Put(scene.end_effector);
  key.Put(scene.table);
  key.Put(scene.stacked);
  key.Put(options.scale);
  key.Put(options.timestep);
  key.Put(options.shadows);
  key.Put(view);
  key.Put(segmented);
  return key.Take();
}

std::optional<world::View> PictureCache::Find(const std::string& key) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = index_.find(key);
  if (it == index_.end()) return std::nullopt;
  entries_.splice(entries_.begin(), entries_, it->second);
  const Entry& e = *it->second;
  ++hits_;
  return world::View{e.rgb.Unboxed(), e.segmentation.Unboxed()};
}

void PictureCache::Insert(const std::string& key, const world::View& view) {
  Entry e;
  e.key = key;
  e.rgb = BoxedImage(view.rgb);
  e.segmentation = BoxedImage(view.segmentation);
  e.bytes = key.size() + e.rgb.bytes() + e.segmentation.bytes();
  if (e.bytes > capacity_) return;
  std::lock_guard<std::mutex> lock(mutex_);
  if (index_.count(key)) return;
  EvictPast(capacity_ - e.bytes);
  bytes_ += e.bytes;
  entries_.push_front(std::move(e));
  index_.emplace(entries_.front().key, entries_.begin());
}

void PictureCache::EvictPast(size_t capacity) {
  while (bytes_ > capacity) {
    const Entry& oldest = entries_.back();
    bytes_ -= oldest.bytes;
    index_.erase(oldest.key);
    entries_.pop_back();
  }
}

size_t PictureCache::bytes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return bytes_;
}

int PictureCache::hits() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return hits_;
}

}  // namespace i2a::tasks
