#include "i2a/perception/preprocess.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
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

// what NeutralGrey gives a pixel that is not neutral
constexpr int kNotNeutral = 256;

// the grey level of a neutral pixel, or kNotNeutral
inline int NeutralGrey(const uint8_t* p) {
  int hi = std::max<int>(p[0], std::max(p[1], p[2]));
  int lo = std::min<int>(p[0], std::min(p[1], p[2]));
  return hi - lo <= kNeutralSpread ? hi : kNotNeutral;
}

// IsBackground for the per-pixel loops, where a call per pixel cost more than the test
inline bool NearBackground(const uint8_t* p, const Background& bg) {
  auto near = [](int v, int centre) {
    return static_cast<unsigned>(v - centre + kBackgroundTolerance) <=
           static_cast<unsigned>(2 * kBackgroundTolerance);
  };
  return near(p[0], bg.colour[0]) & near(p[1], bg.colour[1]) & near(p[2], bg.colour[2]);
}

inline bool IsShadowGrey(const uint8_t* p, const Background& bg) {
  int g = NeutralGrey(p);
  return g != kNotNeutral && std::abs(g - bg.shadow) <= kShadowTolerance;
}

// The per-pixel passes walk each row in blocks of kBlock pixels: a block whose bytes are those of
// the block before it gives what that one gave (most of a view is runs of the table's grey, most
// of a prompt asset black), at the cost of comparing three 8-byte words.
constexpr int kBlock = 8;

bool SameAsBlockBefore(const uint8_t* p) {
  uint64_t now[3], before[3];
  static_assert(sizeof now == 3 * kBlock);
  std::memcpy(now, p, sizeof now);
  std::memcpy(before, p - sizeof before, sizeof before);
  return ((now[0] ^ before[0]) | (now[1] ^ before[1]) | (now[2] ^ before[2])) == 0;
}

// a mask of `test` (a pixel's 3 bytes -> a byte) over the image
template <typename Test>
Mask MapPixels(const Image& rgb, Test test) {
  Mask out(rgb.size(), CV_8UC1);
  for (int r = 0; r < rgb.rows; ++r) {
    const uint8_t* p = rgb.ptr<uint8_t>(r);
    uint8_t* o = out.ptr<uint8_t>(r);
    int c = 0;
    for (; c < std::min(kBlock, rgb.cols); ++c) o[c] = test(p + 3 * c);
    for (; c + kBlock <= rgb.cols; c += kBlock) {
      if (SameAsBlockBefore(p + 3 * c)) {
        std::memcpy(o + c, o + c - kBlock, kBlock);
      } else {
        for (int k = c; k < c + kBlock; ++k) o[k] = test(p + 3 * k);
      }
    }
    for (; c < rgb.cols; ++c) o[c] = test(p + 3 * c);
  }
  return out;
}

// what ShadowMask knows of a pixel: bits
constexpr uint8_t kTable = 1, kShadowGrey = 2;

// whether the pixel at (r, c) or a 4-neighbour of it is background
bool TouchesTable(const Mask& kinds, int r, int c) {
  const uint8_t* row = kinds.ptr<uint8_t>(r);
  return (row[c] & kTable) || (c > 0 && (row[c - 1] & kTable)) ||
         (c + 1 < kinds.cols && (row[c + 1] & kTable)) ||
         (r > 0 && (kinds.at<uint8_t>(r - 1, c) & kTable)) ||
         (r + 1 < kinds.rows && (kinds.at<uint8_t>(r + 1, c) & kTable));
}

}  // namespace

Background EstimateBackground(const Image& rgb) {
  std::array<int, kNotNeutral + 1> counts{};  // the last counts the pixels that are not neutral
  for (int r = 0; r < rgb.rows; ++r) {
    const uint8_t* p = rgb.ptr<uint8_t>(r);
    // the grey all pixels of the block walked last share, or -1
    int block_grey = -1;
    for (int c = 0; c < rgb.cols; c += kBlock) {
      int end = std::min(c + kBlock, rgb.cols);
      if (block_grey >= 0 && end - c == kBlock && SameAsBlockBefore(p + 3 * c)) {
        counts[block_grey] += kBlock;
        continue;
      }
      int first = NeutralGrey(p + 3 * c);
      bool shared = end - c == kBlock;
      for (int k = c; k < end; ++k) {
        int g = NeutralGrey(p + 3 * k);
        counts[g]++;
        shared = shared && g == first;
      }
      block_grey = shared ? first : -1;
    }
  }
  Background bg;
  int level = static_cast<int>(std::max_element(counts.begin(), counts.end() - 1) - counts.begin());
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

bool IsBackground(const cv::Vec3b& p, const Background& bg) { return NearBackground(&p[0], bg); }

Mask ShadowMask(const Image& rgb, const Background& bg) {
  Mask shadow = Mask::zeros(rgb.size(), CV_8UC1);
  if (!bg.has_shadow) return shadow;
  Mask kinds = MapPixels(rgb, [&](const uint8_t* p) -> uint8_t {
    return (NearBackground(p, bg) ? kTable : 0) | (IsShadowGrey(p, bg) ? kShadowGrey : 0);
  });
  // the 8-connected shadow-grey regions that touch the table (a pixel of theirs on it or beside
  // it), flooded from the pixels that touch it: a dark speckle inside an object is not a shadow
  std::vector<cv::Point> flood;
  constexpr uint64_t kShadowGreyInAWord = 0x0101010101010101ull * kShadowGrey;
  for (int r = 0; r < rgb.rows; ++r) {
    const uint8_t* k = kinds.ptr<uint8_t>(r);
    for (int c = 0; c < rgb.cols; ++c) {
      if (c + 8 <= rgb.cols) {
        uint64_t eight;  // the next 8 pixels, skipped at once when none is shadow grey
        std::memcpy(&eight, k + c, 8);
        if (!(eight & kShadowGreyInAWord)) {
          c += 7;
          continue;
        }
      }
      if ((k[c] & kShadowGrey) && TouchesTable(kinds, r, c)) {
        shadow.at<uint8_t>(r, c) = 255;
        flood.push_back({c, r});
      }
    }
  }
  while (!flood.empty()) {
    cv::Point p = flood.back();
    flood.pop_back();
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        cv::Point q(p.x + dc, p.y + dr);
        if (q.x < 0 || q.y < 0 || q.x >= rgb.cols || q.y >= rgb.rows) continue;
        if (!(kinds.at<uint8_t>(q) & kShadowGrey) || shadow.at<uint8_t>(q)) continue;
        shadow.at<uint8_t>(q) = 255;
        flood.push_back(q);
      }
    }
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
  return MapPixels(rgb,
                   [&](const uint8_t* p) -> uint8_t { return NearBackground(p, bg) ? 0 : 255; });
}

Mask TableGreyMask(const Image& rgb, const Background& bg) {
  return MapPixels(rgb, [&](const uint8_t* p) -> uint8_t {
    bool shadow = bg.has_shadow && IsShadowGrey(p, bg);
    return NearBackground(p, bg) || shadow ? 255 : 0;
  });
}

}  // namespace i2a::perception
