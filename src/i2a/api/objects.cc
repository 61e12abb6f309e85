#include "i2a/api/objects.h"

#include <cstdio>
#include <opencv2/imgproc.hpp>

#include "i2a/api/mask_geometry.h"
#include "i2a/script/error.h"

namespace i2a::api {
namespace {

std::string Fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", v);
  return buf;
}

}  // namespace

std::string ImageObject::Repr() const {
  const Image& rgb = frame_->rgb;
  return "<Image " + name_ + " " + std::to_string(rgb.rows) + "x" + std::to_string(rgb.cols) + ">";
}

std::optional<script::Value> ImageObject::GetAttr(std::string_view name) const {
  if (name == "shape") {
    return script::Value::NewTuple({script::Value::Int(frame_->rgb.rows),
                                    script::Value::Int(frame_->rgb.cols), script::Value::Int(3)});
  }
  return std::nullopt;
}

std::shared_ptr<const perception::Frame> ImageObject::Front() const {
  if (!front_ && front_source_) front_ = front_source_();
  return front_;
}

std::string MaskObject::Repr() const {
  if (!repr_.empty()) return repr_;
  cv::Rect box = MaskBox(mask_);
  return repr_ = "<Mask " + std::to_string(cv::countNonZero(mask_)) + " px at rows " +
                 std::to_string(box.y) + "-" + std::to_string(box.y + box.height - 1) + ", cols " +
                 std::to_string(box.x) + "-" + std::to_string(box.x + box.width - 1) + ">";
}

std::optional<script::Value> MaskObject::GetAttr(std::string_view name) const {
  if (name == "area") return script::Value::Int(cv::countNonZero(mask_));
  if (name == "shape") {
    return script::Value::NewTuple(
        {script::Value::Int(mask_.rows), script::Value::Int(mask_.cols)});
  }
  return std::nullopt;
}

std::string CropObject::Repr() const {
  return "<Crop " + std::to_string(crop_.box.height) + "x" + std::to_string(crop_.box.width) + ">";
}

std::string LocationObject::Repr() const {
  return "Location(x=" + Fixed(x_) + ", y=" + Fixed(y_) + ")";
}

std::optional<script::Value> LocationObject::GetAttr(std::string_view name) const {
  if (name == "x") return script::Value::Float(x_);
  if (name == "y") return script::Value::Float(y_);
  return std::nullopt;
}

std::optional<script::Value> LocationObject::GetItem(const script::Value& key) const {
  if (!key.is_integer()) return std::nullopt;
  int64_t i = key.AsInt();
  if (i == 0 || i == -2) return script::Value::Float(x_);
  if (i == 1 || i == -1) return script::Value::Float(y_);
  throw script::HostError("IndexError", "Location index out of range");
}

std::string ActionObject::Repr() const {
  if (push_) return "<Action push " + pick_->Repr() + " -> " + place_->Repr() + ">";
  std::string place = place_ ? place_->Repr() : std::string("a free spot");
  std::string turn = turn_ == 0 ? "" : ", turn " + Fixed(turn_ * 180 / M_PI) + " deg";
  return "<Action pick " + pick_->Repr() + " -> place " + place + turn + ">";
}

}  // namespace i2a::api
