#include "i2a/perception/preprocess.h"

#include <algorithm>
#include <array>
#include <cstdlib>
#include <opencv2/imgproc.hpp>

namespace i2a::perception {
namespace {

// a pixel is neutral grey when its channels differ by at most this
constexpr int kNeutralSpread = 3;
// a background pixel is within this many levels of the background colour in every channel
constexpr int kBackgroundTolerance = 2;
// a shadow pixel is within this many levels of the shadow grey
constexpr int kShadowTolerance = 2;
// shadows are this much darker than the lit table (renders give 41 / 50)
constexpr double kShadowMin = 0.6, kShadowMax = 0.92;
// a grey level must cover this share of the image to count as the shadow grey
constexpr double kShadowShare = 0.001;
// below this grey the background is black (a prompt asset): nothing casts a visible shadow
constexpr int kBlackLevel = 20;

// the grey level of a neutral pixel, or -1
int NeutralGrey(const cv::Vec3b& p) {
  int hi = std::max({p[0], p[1], p[2]}), lo = std::min({p[0], p[1], p[2]});
  return hi - lo <= kNeutralSpread ? hi : -1;
}

// IsBackground for the per-pixel loops, where a call per pixel cost more than the test
inline bool NearBackground(const cv::Vec3b& p, const Background& bg) {
  auto near = [](int v, int centre) {
    return static_cast<unsigned>(v - centre + kBackgroundTolerance) <=
           static_cast<unsigned>(2 * kBackgroundTolerance);
  };
  return near(p[0], bg.colour[0]) && near(p[1], bg.colour[1]) && near(p[2], bg.colour[2]);
}

bool IsShadowGrey(const cv::Vec3b& p, const Background& bg) {
  int g = NeutralGrey(p);
  return g >= 0 && std::abs(g - bg.shadow) <= kShadowTolerance;
}

}  // namespace

Background EstimateBackground(const Image& rgb) {
  std::array<int, 256> counts{};
  for (int r = 0; r < rgb.rows; ++r) {
    const cv::Vec3b* row = rgb.ptr<cv::Vec3b>(r);
    for (int c = 0; c < rgb.cols; ++c) {
      int g = NeutralGrey(row[c]);
      if (g >= 0) counts[g]++;
    }
  }
  Background bg;
  int level = static_cast<int>(std::max_element(counts.begin(), counts.end()) - counts.begin());
  bg.colour = cv::Vec3b(level, level, level);
  if (level < kBlackLevel) return bg;
  // the shadow grey: the most common neutral grey a little darker than the table
  int lo = static_cast<int>(kShadowMin * level), hi = static_cast<int>(kShadowMax * level);
  int best = lo;
  for (int g = lo; g <= hi; ++g) {
    if (counts[g] > counts[best]) best = g;
  }
  if (counts[best] >= kShadowShare * rgb.total()) {
    bg.has_shadow = true;
    bg.shadow = static_cast<uint8_t>(best);
  }
  return bg;
}

bool IsBackground(const cv::Vec3b& p, const Background& bg) { return NearBackground(p, bg); }

Mask ShadowMask(const Image& rgb, const Background& bg) {
  Mask shadow = Mask::zeros(rgb.size(), CV_8UC1);
  if (!bg.has_shadow) return shadow;
  Mask table = Mask::zeros(rgb.size(), CV_8UC1);
  for (int r = 0; r < rgb.rows; ++r) {
    const cv::Vec3b* row = rgb.ptr<cv::Vec3b>(r);
    uint8_t* s = shadow.ptr<uint8_t>(r);
    uint8_t* t = table.ptr<uint8_t>(r);
    for (int c = 0; c < rgb.cols; ++c) {
      s[c] = IsShadowGrey(row[c], bg) ? 255 : 0;
      t[c] = NearBackground(row[c], bg) ? 255 : 0;
    }
  }
  // keep the shadow-grey regions that touch the table: a dark speckle inside an object is not
  // a shadow
  cv::Mat labels;
  int n = cv::connectedComponents(shadow, labels, 8, CV_32S);
  cv::dilate(table, table, cv::getStructuringElement(cv::MORPH_CROSS, {3, 3}));
  std::vector<uint8_t> touches(n, 0);
  for (int r = 0; r < rgb.rows; ++r) {
    const int* l = labels.ptr<int>(r);
    const uint8_t* t = table.ptr<uint8_t>(r);
    for (int c = 0; c < rgb.cols; ++c) {
      if (l[c] && t[c]) touches[l[c]] = 1;
    }
  }
  for (int r = 0; r < rgb.rows; ++r) {
    const int* l = labels.ptr<int>(r);
    uint8_t* s = shadow.ptr<uint8_t>(r);
    for (int c = 0; c < rgb.cols; ++c) s[c] = touches[l[c]] ? 255 : 0;
  }
  return shadow;
}

Image RemoveShadows(const Image& rgb, const Background& bg) {
  return PaintShadows(rgb, bg, ShadowMask(rgb, bg));
}

Image PaintShadows(const Image& rgb, const Background& bg, const Mask& shadows) {
  if (!bg.has_shadow) return rgb;
  Image out = rgb.clone();
  out.setTo(cv::Scalar(bg.colour[0], bg.colour[1], bg.colour[2]), shadows);
  return out;
}

Mask ForegroundMask(const Image& rgb, const Background& bg) {
  Mask fg(rgb.size(), CV_8UC1);
  for (int r = 0; r < rgb.rows; ++r) {
    const cv::Vec3b* row = rgb.ptr<cv::Vec3b>(r);
    uint8_t* f = fg.ptr<uint8_t>(r);
    for (int c = 0; c < rgb.cols; ++c) f[c] = NearBackground(row[c], bg) ? 0 : 255;
  }
  return fg;
}

Mask TableGreyMask(const Image& rgb, const Background& bg) {
  Mask grey(rgb.size(), CV_8UC1);
  for (int r = 0; r < rgb.rows; ++r) {
    const cv::Vec3b* row = rgb.ptr<cv::Vec3b>(r);
    uint8_t* g = grey.ptr<uint8_t>(r);
    for (int c = 0; c < rgb.cols; ++c) {
      bool shadow = bg.has_shadow && IsShadowGrey(row[c], bg);
      g[c] = NearBackground(row[c], bg) || shadow ? 255 : 0;
    }
  }
  return grey;
}

}  // namespace i2a::perception
