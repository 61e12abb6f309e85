// An image kept as the box of its pixels that are not zero, for caches of pictures that are
// mostly black (a prompt asset's object on black, its masks): a few kilobytes instead of the
// whole image, given back pixel for pixel.
//
//   BoxedImage kept(mask);             // any type and number of channels
//   cv::Mat again = kept.Unboxed();    // the same size, type and pixels as `mask`
//   bool same = kept == BoxedImage(mask);  // true
#pragma once

#include <cstddef>

#include "i2a/core/image.h"

namespace i2a {

class BoxedImage {
 public:
  BoxedImage() = default;
  explicit BoxedImage(const cv::Mat& image);

  // a new image of the kept size and type: the box's pixels, zero elsewhere
  cv::Mat Unboxed() const;
  // whether both keep images of the same size, type and pixels
  bool operator==(const BoxedImage& other) const;
  // the bytes the box's pixels take
  size_t bytes() const { return pixels_.total() * pixels_.elemSize(); }

 private:
  cv::Size size_;
  int type_ = 0;
  cv::Rect box_;  // in pixels
  cv::Mat pixels_;
};

// the smallest box holding every pixel of `image` with a channel that is not zero (empty when
// there is none)
cv::Rect NonZeroBox(const cv::Mat& image);

}  // namespace i2a
