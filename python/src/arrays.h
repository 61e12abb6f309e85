// numpy arrays over the library's OpenCV images, without copying: each array keeps a reference
// to its image's buffer (cv::Mat counts them), so it stays valid after the world renders
// again. The arrays are read-only: a world keeps its last views to answer the next look
// without drawing, and a write through an array would change what it answers.
//
//   py::array rgb = ChannelsFirst(view.rgb);   // (3, H, W) uint8, strides (1, W * 3, 3)
//   py::array segm = Plain(view.segmentation);   // (H, W) uint8
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "i2a/core/image.h"

namespace i2a::python {

namespace py = pybind11;

// an 8-bit 3-channel image as (3, H, W), VIMA's layout, over the (H, W, 3) buffer
py::array ChannelsFirst(const cv::Mat& image);
// a one-channel image (uint8 or float32) as (H, W), or (1, H, W) when `leading_one`
py::array Plain(const cv::Mat& image, bool leading_one = false);
// an 8-bit 3-channel image as (H, W, 3)
py::array ChannelsLast(const cv::Mat& image);

// an (H, W, 3) uint8 RGB array as an image; the image shares the array's memory when it is
// C-contiguous (the caller keeps the array alive while the image is used), else it is a copy.
// Throws InputError naming the shape or dtype it got.
cv::Mat ImageFromArray(const py::array& array, const std::string& what);

}  // namespace i2a::python
