#include "i2a/perception/frame.h"

#include <opencv2/imgproc.hpp>

namespace i2a::perception {

int MajorityTruth(const Frame& frame, const Mask& mask) {
  if (frame.truth.empty() || mask.empty()) return 0;
  int counts[256] = {0};
  for (int r = 0; r < mask.rows; ++r) {
    const uint8_t* m = mask.ptr<uint8_t>(r);
    const uint8_t* t = frame.truth.ptr<uint8_t>(r);
    for (int c = 0; c < mask.cols; ++c) {
      if (m[c]) counts[t[c]]++;
    }
  }
  int best = 0;
  for (int id = 1; id < 256; ++id) {
    if (counts[id] > counts[best]) best = id;
  }
  return best;
}

std::vector<Crop> MakeCrops(const Frame& frame, const std::vector<Mask>& masks) {
  std::vector<Crop> crops;
  crops.reserve(masks.size());
  for (const Mask& m : masks) {
    Crop c;
    c.frame_size = frame.rgb.size();
    c.box = cv::boundingRect(m);
    if (c.box.area() > 0) {
      c.mask = m(c.box).clone();
      c.image = Image::zeros(c.box.size(), CV_8UC3);
      frame.rgb(c.box).copyTo(c.image, c.mask);
      if (!frame.depth.empty()) c.depth = frame.depth(c.box).clone();
    }
    c.truth_id = MajorityTruth(frame, m);
    if (c.truth_id > 0 && c.truth_id < static_cast<int>(frame.labels.size())) {
      c.truth_label = frame.labels[c.truth_id];
    }
    crops.push_back(std::move(c));
  }
  return crops;
}

std::vector<Mask> TruthMasks(const Frame& frame) {
  std::vector<Mask> masks;
  if (frame.truth.empty()) return masks;
  double max_id = 0;
  cv::minMaxLoc(frame.truth, nullptr, &max_id);
  for (int id = 1; id <= static_cast<int>(max_id); ++id) {
    Mask m = frame.truth == id;
    if (cv::countNonZero(m) > 0) masks.push_back(m);
  }
  return masks;
}

std::string ContentKey(const cv::Mat& image) {
  std::string key = std::to_string(image.rows) + "x" + std::to_string(image.cols) + "x" +
                    std::to_string(image.type()) + ":";
  cv::Mat c = image.isContinuous() ? image : image.clone();
  key.append(reinterpret_cast<const char*>(c.data), c.total() * c.elemSize());
  return key;
}

}  // namespace i2a::perception
