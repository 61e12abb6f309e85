// The values Instruct2Act programs hold, as the interpreter's opaque host objects: images,
// masks, crops, locations and actions. A program cannot look inside them (no ground truth leaks
// to it); the API's functions can.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "i2a/perception/frame.h"
#include "i2a/script/value.h"

namespace i2a::api {

// where an image comes from: the workspace camera, a prompt asset, or the front camera (of the
// workspace or of an asset), which shows heights but no table places; kPlanned marks a mask a
// planned push moved to where one of its pushes is to leave the object (on a workspace view)
enum class Source { kWorkspace, kTemplateObject, kTemplateScene, kFront, kPlanned };

// gives the front view of what an image shows (observed or rendered when first asked for), or
// throws HostError when it can no longer be had
using FrontSource = std::function<std::shared_ptr<const perception::Frame>()>;

class ImageObject : public script::HostObject {
 public:
  static constexpr const char* kTypeName = "Image";
  ImageObject(std::shared_ptr<const perception::Frame> frame, Source source, std::string name,
              FrontSource front = {})
      : frame_(std::move(frame)),
        source_(source),
        name_(std::move(name)),
        front_source_(std::move(front)) {}
  const perception::Frame& frame() const { return *frame_; }
  const std::shared_ptr<const perception::Frame>& frame_ptr() const { return frame_; }
  Source source() const { return source_; }
  const std::string& name() const { return name_; }
  // the front view of what this image shows, made once on first use; null when this image has
  // none (it is a front view itself)
  std::shared_ptr<const perception::Frame> Front() const;
  std::string TypeName() const override { return kTypeName; }
  std::string Repr() const override;
  std::optional<script::Value> GetAttr(std::string_view name) const override;

 private:
  std::shared_ptr<const perception::Frame> frame_;
  Source source_;
  std::string name_;  // "top view", "template 'dragged_obj'"
  FrontSource front_source_;
  mutable std::shared_ptr<const perception::Frame> front_;
};

class MaskObject : public script::HostObject {
 public:
  static constexpr const char* kTypeName = "Mask";
  MaskObject(Mask mask, std::shared_ptr<const ImageObject> image)
      : mask_(std::move(mask)), image_(std::move(image)) {}
  const Mask& mask() const { return mask_; }
  const ImageObject& image() const { return *image_; }
  const std::shared_ptr<const ImageObject>& image_ptr() const { return image_; }
  std::string TypeName() const override { return kTypeName; }
  // made once, when first asked for: a program's trace shows the mask at every call it is
  // passed to
  std::string Repr() const override;
  std::optional<script::Value> GetAttr(std::string_view name) const override;

 private:
  Mask mask_;
  std::shared_ptr<const ImageObject> image_;
  mutable std::string repr_;
};

class CropObject : public script::HostObject {
 public:
  static constexpr const char* kTypeName = "Crop";
  explicit CropObject(perception::Crop crop) : crop_(std::move(crop)) {}
  const perception::Crop& crop() const { return crop_; }
  std::string TypeName() const override { return kTypeName; }
  std::string Repr() const override;

 private:
  perception::Crop crop_;
};

// a table point in robot coordinates that remembers the mask it came from
class LocationObject : public script::HostObject {
 public:
  static constexpr const char* kTypeName = "Location";
  LocationObject(double x, double y, std::shared_ptr<const MaskObject> mask)
      : x_(x), y_(y), mask_(std::move(mask)) {}
  double x() const { return x_; }
  double y() const { return y_; }
  // null for a location written as numbers
  const MaskObject* mask() const { return mask_.get(); }
  const std::shared_ptr<const MaskObject>& mask_ptr() const { return mask_; }
  std::string TypeName() const override { return kTypeName; }
  std::string Repr() const override;
  std::optional<script::Value> GetAttr(std::string_view name) const override;
  std::optional<int64_t> Len() const override { return 2; }
  std::optional<script::Value> GetItem(const script::Value& key) const override;
  bool Iterable() const override { return true; }

 private:
  double x_, y_;
  std::shared_ptr<const MaskObject> mask_;
};

// one pick-and-place (or, with `push`, one push of the spatula), resolved against the scene
// when it is executed
class ActionObject : public script::HostObject {
 public:
  static constexpr const char* kTypeName = "Action";
  struct Bounds {
    double x_min, x_max, y_min, y_max;
  };
  ActionObject(std::shared_ptr<const LocationObject> pick,
               std::shared_ptr<const LocationObject> place, double turn, Bounds bounds,
               bool push = false)
      : pick_(std::move(pick)),
        place_(std::move(place)),
        turn_(turn),
        bounds_(bounds),
        push_(push) {}
  // a push: the object at pick() is pushed so that its centre ends on place()
  bool push() const { return push_; }
  const LocationObject& pick() const { return *pick_; }
  // null: "out of the way", a free spot chosen when the action runs
  const LocationObject* place() const { return place_.get(); }
  // world yaw change, radians, counter-clockwise seen from above
  double turn() const { return turn_; }
  const Bounds& bounds() const { return bounds_; }
  std::string TypeName() const override { return kTypeName; }
  std::string Repr() const override;

 private:
  std::shared_ptr<const LocationObject> pick_, place_;
  double turn_;
  Bounds bounds_;
  bool push_;
};

}  // namespace i2a::api
