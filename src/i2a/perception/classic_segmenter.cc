#include "i2a/perception/classic_segmenter.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <opencv2/imgproc.hpp>

#include "i2a/perception/postprocess.h"
#include "i2a/perception/preprocess.h"
#include "i2a/perception/split.h"

namespace i2a::perception {
namespace {

// views are 128 rows at scale 1
constexpr double kBaseRows = 128;
// background islands up to this many pixels (at scale 1) inside the foreground are filled:
// table-grey speckles of granite, not holes (the smallest real hole, in a letter A, is larger)
constexpr int kSpeckleArea = 4;

// fills the small background islands of `fg` that do not touch the image border
void FillSpeckles(Mask& fg, double scale) {
  Mask bg = fg == 0;
  cv::Mat labels, stats, centroids;
  int n = cv::connectedComponentsWithStats(bg, labels, stats, centroids, 4, CV_32S);
  double limit = kSpeckleArea * scale * scale;
  std::vector<uint8_t> fill(n, 0);
  for (int i = 1; i < n; ++i) {
    int x = stats.at<int>(i, cv::CC_STAT_LEFT), y = stats.at<int>(i, cv::CC_STAT_TOP);
    int w = stats.at<int>(i, cv::CC_STAT_WIDTH), h = stats.at<int>(i, cv::CC_STAT_HEIGHT);
    bool border = x == 0 || y == 0 || x + w == fg.cols || y + h == fg.rows;
    fill[i] = !border && stats.at<int>(i, cv::CC_STAT_AREA) <= limit;
  }
  for (int r = 0; r < fg.rows; ++r) {
    const int* l = labels.ptr<int>(r);
    uint8_t* f = fg.ptr<uint8_t>(r);
    for (int c = 0; c < fg.cols; ++c) {
      if (fill[l[c]]) f[c] = 255;
    }
  }
}

// pieces facing each other across a slit this narrow (at scale 1)...
constexpr int kSlitWidth = 1;
// ... along at least this many pixels are one object: a pallet's slats with the table showing
// between them, or an object cut by a line of its own pattern's darkest blend that matches the
// table grey (objects the tasks place apart are at least 2.5 px apart)
constexpr int kSlitLength = 4;

// how many background pixels of each row (or column) lie in a slit between two labels
void CountSlits(const cv::Mat1i& labels, int width, bool along_rows,
                std::map<std::pair<int, int>, int>& slits) {
  int lines = along_rows ? labels.rows : labels.cols;
  int length = along_rows ? labels.cols : labels.rows;
  auto at = [&](int line, int i) { return along_rows ? labels(line, i) : labels(i, line); };
  for (int line = 0; line < lines; ++line) {
    for (int i = 1; i + 1 < length; ++i) {
      if (at(line, i) != 0) continue;
      int before = 0, after = 0;
      for (int k = 1; k <= width && !before && i - k >= 0; ++k) before = at(line, i - k);
      for (int k = 1; k <= width && !after && i + k < length; ++k) after = at(line, i + k);
      if (before && after && before != after) {
        slits[{std::min(before, after), std::max(before, after)}]++;
      }
    }
  }
}

// one mask per 8-connected piece of the foreground, pieces across a slit joined
std::vector<Mask> Components(const Mask& fg, double scale) {
  cv::Mat1i labels;
  int n = cv::connectedComponents(fg, labels, 8, CV_32S);
  std::map<std::pair<int, int>, int> slits;
  int width = std::max(1, static_cast<int>(std::lround(kSlitWidth * scale)));
  CountSlits(labels, width, true, slits);
  CountSlits(labels, width, false, slits);
  std::vector<int> root(n);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int x) {
    while (root[x] != x) x = root[x];
    return x;
  };
  for (const auto& [pair, count] : slits) {
    if (count >= kSlitLength * scale) root[find(pair.first)] = find(pair.second);
  }
  // one mask per joined label, filled in one pass
  std::vector<int> piece_of(n, -1);
  std::vector<Mask> pieces;
  for (int i = 1; i < n; ++i) {
    int r = find(i);
    if (piece_of[r] < 0) {
      piece_of[r] = static_cast<int>(pieces.size());
      pieces.push_back(Mask::zeros(fg.size(), CV_8UC1));
    }
    piece_of[i] = piece_of[r];
  }
  for (int r = 0; r < labels.rows; ++r) {
    const int* l = labels[r];
    for (int c = 0; c < labels.cols; ++c) {
      if (l[c]) pieces[piece_of[l[c]]].at<uint8_t>(r, c) = 255;
    }
  }
  return pieces;
}

class ClassicSegmenter : public Segmenter {
 public:
  std::string name() const override { return "classic"; }

  std::vector<Mask> Segment(const Frame& frame, const SegmentOptions& options) const override {
    double scale = frame.rgb.rows / kBaseRows;
    Background bg = EstimateBackground(frame.rgb);
    Mask shadows;
    Image image = frame.rgb;
    if (options.preprocess) {
      shadows = ShadowMask(frame.rgb, bg);
      image = PaintShadows(frame.rgb, bg, shadows);
    }
    Mask fg = ForegroundMask(image, bg);
    FillSpeckles(fg, scale);
    std::vector<Mask> masks;
    for (const Mask& piece : Components(fg, scale)) {
      for (Mask& object : SplitComponent(image, piece, shadows)) masks.push_back(std::move(object));
    }
    if (options.postprocess) return Postprocess(std::move(masks));
    std::stable_sort(masks.begin(), masks.end(), [](const Mask& a, const Mask& b) {
      return cv::countNonZero(a) > cv::countNonZero(b);
    });
    return masks;
  }
};

}  // namespace

std::unique_ptr<Segmenter> MakeClassicSegmenter() { return std::make_unique<ClassicSegmenter>(); }

}  // namespace i2a::perception
