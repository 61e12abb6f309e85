#include "i2a/perception/resample.h"

#include <cmath>
#include <vector>

namespace i2a::perception {
namespace {

// Pillow's fixed-point precision for 8-bit images
constexpr int kPrecisionBits = 32 - 8 - 2;

double Bilinear(double x) {
  x = std::abs(x);
  return x < 1 ? 1 - x : 0;
}

double Bicubic(double x) {
  constexpr double a = -0.5;
  x = std::abs(x);
  if (x < 1) return ((a + 2) * x - (a + 3)) * x * x + 1;
  if (x < 2) return (((x - 5) * x + 8) * x - 4) * a;
  return 0;
}

// for each output pixel along one axis: the first source pixel and the fixed-point weights
struct Taps {
  std::vector<int> first;
  std::vector<std::vector<int>> weights;
};

Taps ComputeTaps(int in_size, int out_size, PillowFilter filter) {
  double support = filter == PillowFilter::kBicubic ? 2 : 1;
  double scale = static_cast<double>(in_size) / out_size;
  double filter_scale = std::max(scale, 1.0);
  support *= filter_scale;
  Taps taps;
  for (int xx = 0; xx < out_size; ++xx) {
    double center = (xx + 0.5) * scale;
    int xmin = std::max(0, static_cast<int>(center - support + 0.5));
    int xmax = std::min(in_size, static_cast<int>(center + support + 0.5)) - xmin;
    std::vector<double> w(std::max(0, xmax));
    double sum = 0;
    for (int x = 0; x < xmax; ++x) {
      double d = (x + xmin - center + 0.5) / filter_scale;
      w[x] = filter == PillowFilter::kBicubic ? Bicubic(d) : Bilinear(d);
      sum += w[x];
    }
    std::vector<int> fixed(w.size());
    for (size_t x = 0; x < w.size(); ++x) {
      double k = sum != 0 ? w[x] / sum : w[x];
      fixed[x] = static_cast<int>(k < 0 ? -0.5 + k * (1 << kPrecisionBits)
                                        : 0.5 + k * (1 << kPrecisionBits));
    }
    taps.first.push_back(xmin);
    taps.weights.push_back(std::move(fixed));
  }
  return taps;
}

uint8_t Clip8(int64_t v) {
  v >>= kPrecisionBits;
  return static_cast<uint8_t>(std::clamp<int64_t>(v, 0, 255));
}

// one pass along columns (horizontal) or rows (vertical)
Image Pass(const Image& in, int out_size, bool horizontal, PillowFilter filter) {
  Taps taps = ComputeTaps(horizontal ? in.cols : in.rows, out_size, filter);
  Image out(horizontal ? in.rows : out_size, horizontal ? out_size : in.cols, CV_8UC3);
  for (int r = 0; r < out.rows; ++r) {
    for (int c = 0; c < out.cols; ++c) {
      int o = horizontal ? c : r;
      const std::vector<int>& w = taps.weights[o];
      int64_t acc[3] = {1 << (kPrecisionBits - 1), 1 << (kPrecisionBits - 1),
                        1 << (kPrecisionBits - 1)};
      for (size_t k = 0; k < w.size(); ++k) {
        int s = taps.first[o] + static_cast<int>(k);
        const cv::Vec3b& p = horizontal ? in.at<cv::Vec3b>(r, s) : in.at<cv::Vec3b>(s, c);
        for (int ch = 0; ch < 3; ++ch) acc[ch] += static_cast<int64_t>(p[ch]) * w[k];
      }
      out.at<cv::Vec3b>(r, c) = {Clip8(acc[0]), Clip8(acc[1]), Clip8(acc[2])};
    }
  }
  return out;
}

}  // namespace

Image ResizeLikePillow(const Image& rgb, cv::Size size, PillowFilter filter) {
  Image out = rgb;
  if (size.width != out.cols) out = Pass(out, size.width, true, filter);
  if (size.height != out.rows) out = Pass(out, size.height, false, filter);
  return out.data == rgb.data ? rgb.clone() : out;
}

}  // namespace i2a::perception
