#include "i2a/perception/overlay.h"

#include <algorithm>
#include <array>
#include <opencv2/imgproc.hpp>
#include <string>

namespace i2a::perception {
namespace {

// twelve colours far apart from each other (RGB)
constexpr std::array<std::array<uint8_t, 3>, 12> kPalette{{{230, 25, 75},
                                                           {60, 180, 75},
                                                           {255, 225, 25},
                                                           {0, 130, 200},
                                                           {245, 130, 48},
                                                           {145, 30, 180},
                                                           {70, 240, 240},
                                                           {240, 50, 230},
                                                           {210, 245, 60},
                                                           {250, 190, 212},
                                                           {0, 128, 128},
                                                           {170, 110, 40}}};

void Tint(Image& out, const Mask& mask, const std::array<uint8_t, 3>& colour) {
  cv::Mat layer(out.size(), CV_8UC3, cv::Scalar(colour[0], colour[1], colour[2]));
  cv::Mat blended;
  cv::addWeighted(out, 0.45, layer, 0.55, 0, blended);
  blended.copyTo(out, mask);
}

void Outline(Image& out, const Mask& mask) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(mask.clone(), contours, cv::RETR_LIST, cv::CHAIN_APPROX_NONE);
  cv::drawContours(out, contours, -1, cv::Scalar(255, 255, 255), 1);
}

void Number(Image& out, const Mask& mask, int index) {
  cv::Moments m = cv::moments(mask, true);
  if (m.m00 <= 0) return;
  cv::Point at(static_cast<int>(m.m10 / m.m00) - 3, static_cast<int>(m.m01 / m.m00) + 3);
  double size = std::max(0.3, out.rows / 800.0);
  cv::putText(out, std::to_string(index), at, cv::FONT_HERSHEY_SIMPLEX, size, cv::Scalar(0, 0, 0),
              2, cv::LINE_AA);
  cv::putText(out, std::to_string(index), at, cv::FONT_HERSHEY_SIMPLEX, size,
              cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
}

}  // namespace

Image PaintMasks(const Image& rgb, const std::vector<Mask>& masks, int zoom) {
  auto enlarge = [zoom](const cv::Mat& m) {
    cv::Mat big;
    cv::resize(m, big, {}, zoom, zoom, cv::INTER_NEAREST);
    return big;
  };
  Image out = enlarge(rgb) * 0.6;
  std::vector<Mask> big;
  for (const Mask& m : masks) big.push_back(m.empty() ? Mask() : enlarge(m));
  for (size_t i = 0; i < big.size(); ++i) {
    if (big[i].empty()) continue;
    Tint(out, big[i], kPalette[i % kPalette.size()]);
    Outline(out, big[i]);
  }
  for (size_t i = 0; i < big.size(); ++i) {
    if (!big[i].empty()) Number(out, big[i], static_cast<int>(i));
  }
  return out;
}

}  // namespace i2a::perception
