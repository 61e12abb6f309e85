#include "i2a/core/image.h"

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "i2a/core/error.h"

namespace i2a {
namespace {

cv::Mat ToBgr(const cv::Mat& image) {
  if (image.channels() != 3) return image;
  cv::Mat bgr;
  cv::cvtColor(image, bgr, cv::COLOR_RGB2BGR);
  return bgr;
}

}  // namespace

void WritePng(const std::string& path, const cv::Mat& image) {
  bool ok = false;
  try {
    ok = cv::imwrite(path, ToBgr(image));
  } catch (const cv::Exception& e) {
    throw Error("cannot write image '" + path + "': " + e.what());
  }
  if (!ok) throw Error("cannot write image '" + path + "'");
}

Image ReadImage(const std::string& path) {
  cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty()) throw InputError("cannot read image '" + path + "' (expected a PNG or JPEG)");
  Image rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

std::vector<uint8_t> EncodePng(const cv::Mat& image) {
  std::vector<uint8_t> bytes;
  if (!cv::imencode(".png", ToBgr(image), bytes)) throw Error("cannot encode PNG");
  return bytes;
}

double MaskIoU(const Mask& a, const Mask& b) {
  int inter = cv::countNonZero(a & b);
  int uni = cv::countNonZero(a | b);
  return uni == 0 ? 0.0 : static_cast<double>(inter) / uni;
}

Image HConcat(const std::vector<Image>& images, int gap) {
  std::vector<cv::Mat> parts;
  for (size_t i = 0; i < images.size(); ++i) {
    if (i > 0 && gap > 0) parts.push_back(cv::Mat::zeros(images[i].rows, gap, images[i].type()));
    parts.push_back(images[i]);
  }
  cv::Mat out;
  cv::hconcat(parts, out);
  return out;
}

Image VConcat(const std::vector<Image>& images, int gap) {
  std::vector<cv::Mat> parts;
  for (size_t i = 0; i < images.size(); ++i) {
    if (i > 0 && gap > 0) parts.push_back(cv::Mat::zeros(gap, images[i].cols, images[i].type()));
    parts.push_back(images[i]);
  }
  cv::Mat out;
  cv::vconcat(parts, out);
  return out;
}

}  // namespace i2a
