// The ground-truth backends: masks from the renderer's object ids, matches from object labels.
// They bound what perception can add to an episode, for the paper's ablations.
#include <algorithm>
#include <cctype>

#include <opencv2/core.hpp>

#include "i2a/perception/retriever.h"
#include "i2a/perception/segmenter.h"

namespace i2a::perception {
namespace {

class OracleSegmenter : public Segmenter {
 public:
  std::string name() const override { return "oracle"; }

  std::vector<Mask> Segment(const Frame& frame, const SegmentOptions&) const override {
    std::vector<Mask> masks = TruthMasks(frame);
    std::stable_sort(masks.begin(), masks.end(), [](const Mask& a, const Mask& b) {
      return cv::countNonZero(a) > cv::countNonZero(b);
    });
    return masks;
  }

  std::vector<Mask> SegmentAt(const Frame& frame, const std::vector<Point>& points,
                              const SegmentOptions&) const override {
    std::vector<Mask> masks;
    for (const Point& p : points) {
      bool inside = !frame.truth.empty() && p.row >= 0 && p.col >= 0 &&
                    p.row < frame.truth.rows && p.col < frame.truth.cols;
      int id = inside ? frame.truth.at<uint8_t>(p.row, p.col) : 0;
      masks.push_back(id ? Mask(frame.truth == id) : Mask::zeros(frame.rgb.size(), CV_8UC1));
    }
    return masks;
  }
};

// lower case, letters and digits only, words separated by one space, padded with spaces
std::string Words(const std::string& text) {
  std::string out = " ";
  for (char ch : text) {
    unsigned char c = static_cast<unsigned char>(ch);
    if (std::isalnum(c)) {
      out += static_cast<char>(std::tolower(c));
    } else if (out.back() != ' ') {
      out += ' ';
    }
  }
  if (out.back() != ' ') out += ' ';
  return out;
}

class OracleRetriever : public Retriever {
 public:
  std::string name() const override { return "oracle"; }

  std::vector<double> Scores(const std::vector<Crop>& crops, const Query& q) const override {
    std::vector<double> scores;
    std::string query = q.is_text() ? Words(q.text) : "";
    for (const Crop& c : crops) {
      if (c.truth_label.empty()) {
        scores.push_back(0);
      } else if (!q.is_text()) {
        scores.push_back(c.truth_label == q.image->truth_label ? 1.0 : 0.0);
      } else {
        // the label named in full; a longer label that fits beats a shorter one inside it
        std::string label = Words(c.truth_label);
        bool named = query.find(label) != std::string::npos;
        scores.push_back(named ? static_cast<double>(label.size()) / query.size() : 0.0);
      }
    }
    return scores;
  }
};

}  // namespace

std::unique_ptr<Segmenter> MakeOracleSegmenter() { return std::make_unique<OracleSegmenter>(); }
std::unique_ptr<Retriever> MakeOracleRetriever() { return std::make_unique<OracleRetriever>(); }

}  // namespace i2a::perception
