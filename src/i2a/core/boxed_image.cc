#include "i2a/core/boxed_image.h"

#include <cstring>
#include <opencv2/imgproc.hpp>

namespace i2a {

cv::Rect NonZeroBox(const cv::Mat& image) {
  if (image.empty()) return {};
  // one channel per column: the box of the channels, widened to whole pixels
  const int channels = image.channels();
  cv::Rect r = cv::boundingRect(image.reshape(1) != 0);
  if (r.empty()) return {};
  int left = r.x / channels, right = (r.x + r.width + channels - 1) / channels;
  return {left, r.y, right - left, r.height};
}

BoxedImage::BoxedImage(const cv::Mat& image)
    : size_(image.size()), type_(image.type()), box_(NonZeroBox(image)) {
  if (!box_.empty()) pixels_ = image(box_).clone();
}

cv::Mat BoxedImage::Unboxed() const {
  cv::Mat out = cv::Mat::zeros(size_, type_);
  if (!box_.empty()) pixels_.copyTo(out(box_));
  return out;
}

bool BoxedImage::operator==(const BoxedImage& other) const {
  if (size_ != other.size_ || type_ != other.type_ || box_ != other.box_) return false;
  const size_t row_bytes = static_cast<size_t>(box_.width) * pixels_.elemSize();
  for (int r = 0; r < box_.height; ++r) {
    if (std::memcmp(pixels_.ptr(r), other.pixels_.ptr(r), row_bytes) != 0) return false;
  }
  return true;
}

}  // namespace i2a
