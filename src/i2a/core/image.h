// Images and masks: thin conventions over OpenCV's cv::Mat, shared by every module.
//
// An `Image` is CV_8UC3 in RGB order (not OpenCV's usual BGR), row 0 at the top. A `Mask` is
// CV_8UC1 with 0 outside and 255 inside. A segmentation image is CV_8UC1 of object ids
// (0 = no object). PNG files are read and written with libpng.
//
//   i2a::WritePng("top.png", image);
//   std::vector<uint8_t> bytes = i2a::EncodePng(image);
#pragma once

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <vector>

namespace i2a {

using Image = cv::Mat;  // CV_8UC3, RGB
using Mask = cv::Mat;   // CV_8UC1, 0 or 255

// writes an RGB (or single-channel) image as PNG; throws Error naming the path on failure
void WritePng(const std::string& path, const cv::Mat& image);
// reads a PNG (any colour type or depth) as 8-bit RGB; throws InputError naming the path if not
Image ReadImage(const std::string& path);
// PNG bytes of an RGB (or single-channel) image
std::vector<uint8_t> EncodePng(const cv::Mat& image);

// the smallest box holding every pixel of the mask that is not zero (empty for an empty mask):
// cv::boundingRect's box, found eight pixels at a time
cv::Rect MaskBox(const Mask& mask);

// how many pixels two masks share over how many either covers (0 when both are empty)
double MaskIoU(const Mask& a, const Mask& b);

// images side by side (same height), with a gap of `gap` black pixels between them
Image HConcat(const std::vector<Image>& images, int gap = 0);
// images stacked top to bottom (same width)
Image VConcat(const std::vector<Image>& images, int gap = 0);

}  // namespace i2a
