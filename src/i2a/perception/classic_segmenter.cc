#include "i2a/perception/classic_segmenter.h"

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <deque>
#include <list>
#include <map>
#include <mutex>
#include <numeric>
#include <opencv2/imgproc.hpp>
#include <optional>

#include "i2a/core/boxed_image.h"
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

// what FillSpeckles knows of a background pixel
enum Island : uint8_t { kUnseen = 0, kKept, kSpeckle };

// Floods the 4-connected background island of `fg` holding `seed` (an unseen pixel) in `state`:
// kSpeckle when it has at most `limit` pixels and no border pixel (then added to `speckles`),
// else kKept. The flood stops as soon as the island is known to be kept (more than `limit`
// pixels, a border pixel, or a pixel already kept, which lies in the same island), so the table
// is walked about once.
void FloodIsland(const Mask& fg, cv::Mat1b& state, double limit, cv::Point seed,
                 std::vector<cv::Point>& flooded, std::vector<cv::Point>& speckles) {
  flooded.assign(1, seed);
  state(seed) = kSpeckle;  // provisionally: marks the pixel as flooded
  bool kept = limit < 1;
  for (size_t next = 0; next < flooded.size() && !kept; ++next) {
    cv::Point p = flooded[next];
    if (p.x == 0 || p.y == 0 || p.x == fg.cols - 1 || p.y == fg.rows - 1) {
      kept = true;
      break;
    }
    for (cv::Point q :
         {p + cv::Point(-1, 0), p + cv::Point(1, 0), p + cv::Point(0, -1), p + cv::Point(0, 1)}) {
      if (fg.at<uint8_t>(q) != 0 || state(q) == kSpeckle) continue;
      if (state(q) == kKept || static_cast<double>(flooded.size()) + 1 > limit) {
        kept = true;
        break;
      }
      state(q) = kSpeckle;
      flooded.push_back(q);
    }
  }
  if (!kept) {
    speckles.insert(speckles.end(), flooded.begin(), flooded.end());
    return;
  }
  for (cv::Point p : flooded) state(p) = kKept;
}

// the pixels walked at once where a row of the foreground has none (8, one word)
constexpr int kRun = 8;

// fills the small background islands of `fg` that do not touch the image border: those of at
// most kSpeckleArea (scaled) 4-connected pixels. A pixel next to a kept one, before it in
// memory order, is kept without a flood: most of the table costs one look at two neighbours,
// and a run of kRun background pixels after a kept one is kept at once (none of it can be a
// speckle: it lies in the kept pixel's island).
void FillSpeckles(Mask& fg, double scale) {
  const double limit = kSpeckleArea * scale * scale;
  cv::Mat1b state(fg.size(), kUnseen);
  std::vector<cv::Point> flooded, speckles;
  for (int r = 0; r < fg.rows; ++r) {
    const uint8_t* f = fg.ptr<uint8_t>(r);
    uint8_t* s = state[r];
    const uint8_t* above = r > 0 ? state[r - 1] : nullptr;
    for (int c = 0; c < fg.cols; ++c) {
      if (c > 0 && s[c - 1] == kKept && c + kRun <= fg.cols) {
        uint64_t run;
        std::memcpy(&run, f + c, kRun);
        if (run == 0) {
          std::memset(s + c, kKept, kRun);
          c += kRun - 1;
          continue;
        }
      }
      if (f[c] != 0 || s[c] != kUnseen) continue;
      if ((c > 0 && s[c - 1] == kKept) || (above && above[c] == kKept)) {
        s[c] = kKept;
      } else {
        FloodIsland(fg, state, limit, {c, r}, flooded, speckles);
      }
    }
  }
  for (cv::Point p : speckles) fg.at<uint8_t>(p) = 255;
}

// pieces facing each other across a slit this narrow (at scale 1)...
constexpr int kSlitWidth = 1;
// ... along at least this many pixels are one object: a pallet's slats with the table showing
// between them, or an object cut by a line of its own pattern's darkest blend that matches the
// table grey (objects the tasks place apart are at least 2.5 px apart)
constexpr int kSlitLength = 4;

// what one walk over the labels finds: each label's box, and how many background pixels of
// each row and column lie in a slit between two labels
struct LabelWalk {
  std::vector<cv::Rect> box;  // by label
  std::map<std::pair<int, int>, int> slits;
};

// the gap from the label `before` at `from` to the label `after` at `to` along a row or column
// (all zero between): the pixels in it within `width` of both are in a slit between the two
void CountGap(int before, int from, int after, int to, int width, LabelWalk& walk) {
  if (to - from < 2 || before == after) return;
  int first = std::max(from + 1, to - width), last = std::min(to - 1, from + width);
  if (first <= last) {
    walk.slits[{std::min(before, after), std::max(before, after)}] += last - first + 1;
  }
}

// one walk over the labels in memory order; a column's last label so far is remembered per
// column, so the columns' gaps are found without walking down them
LabelWalk WalkLabels(const cv::Mat1i& labels, int n, int width) {
  LabelWalk walk;
  walk.box.assign(n, cv::Rect());
  std::vector<int> column_label(labels.cols, 0), column_row(labels.cols, -1);
  for (int r = 0; r < labels.rows; ++r) {
    const int* row = labels[r];
    int row_label = 0, row_col = -1;
    for (int c = 0; c < labels.cols; ++c) {
      int l = row[c];
      if (!l) continue;
      cv::Rect& box = walk.box[l];
      box = box.empty() ? cv::Rect(c, r, 1, 1) : box | cv::Rect(c, r, 1, 1);
      if (row_col >= 0) CountGap(row_label, row_col, l, c, width, walk);
      if (column_row[c] >= 0) CountGap(column_label[c], column_row[c], l, r, width, walk);
      row_label = column_label[c] = l;
      row_col = c;
      column_row[c] = r;
    }
  }
  return walk;
}

// one mask per 8-connected piece of the foreground, pieces across a slit joined, with its box
std::vector<Component> Components(const Mask& fg, double scale) {
  cv::Mat1i labels;
  int n = cv::connectedComponents(fg, labels, 8, CV_32S);
  int width = std::max(1, static_cast<int>(std::lround(kSlitWidth * scale)));
  LabelWalk walk = WalkLabels(labels, n, width);
  std::vector<int> root(n);
  std::iota(root.begin(), root.end(), 0);
  auto find = [&](int x) {
    while (root[x] != x) x = root[x];
    return x;
  };
  for (const auto& [pair, count] : walk.slits) {
    if (count >= kSlitLength * scale) root[find(pair.first)] = find(pair.second);
  }
  // one mask per joined label, filled within its box
  std::vector<int> piece_of(n, -1);
  std::vector<Component> pieces;
  for (int i = 1; i < n; ++i) {
    int r = find(i);
    if (piece_of[r] < 0) {
      piece_of[r] = static_cast<int>(pieces.size());
      pieces.push_back({Mask::zeros(fg.size(), CV_8UC1), walk.box[i]});
    }
    piece_of[i] = piece_of[r];
    pieces[piece_of[i]].box |= walk.box[i];
  }
  for (size_t k = 0; k < pieces.size(); ++k) {
    const cv::Rect& box = pieces[k].box;
    for (int r = box.y; r < box.br().y; ++r) {
      const int* l = labels[r];
      uint8_t* m = pieces[k].mask.ptr<uint8_t>(r);
      for (int c = box.x; c < box.br().x; ++c) {
        if (l[c] && piece_of[l[c]] == static_cast<int>(k)) m[c] = 255;
      }
    }
  }
  return pieces;
}

// deep copies, so that a caller changing its masks in place leaves the remembered ones alone
std::vector<Mask> Cloned(const std::vector<Mask>& masks) {
  std::vector<Mask> out;
  out.reserve(masks.size());
  for (const Mask& m : masks) out.push_back(m.clone());
  return out;
}

bool SamePixels(const cv::Mat& a, const cv::Mat& b) {
  if (a.size() != b.size() || a.type() != b.type()) return false;
  for (int r = 0; r < a.rows; ++r) {
    if (std::memcmp(a.ptr(r), b.ptr(r), a.cols * a.elemSize()) != 0) return false;
  }
  return true;
}

// The last few segmentations a segmenter made, by image and options. An episode segments the
// same pictures again and again (a template for each query about it, the workspace for the
// program's SAM call and again for each pick before anything moved), and a segmentation is a
// function of the pixels (colour and depth) and the options alone, so a remembered one is the same
// answer. Kept small (one segmenter lives for one episode), compared pixel for pixel.
class RecentSegmentations {
 public:
  static constexpr size_t kCapacity = 6;

  std::optional<std::vector<Mask>> Find(const Frame& f, const SegmentOptions& o) const {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const Entry& e : entries_) {
      if (e.preprocess == o.preprocess && e.postprocess == o.postprocess &&
          SamePixels(e.rgb, f.rgb) && SamePixels(e.depth, f.depth)) {
        return Cloned(e.masks);
      }
    }
    return std::nullopt;
  }

  void Add(const Frame& f, const SegmentOptions& o, const std::vector<Mask>& masks) {
    std::lock_guard<std::mutex> lock(mutex_);
    if (entries_.size() == kCapacity) entries_.pop_front();
    entries_.push_back(
        {f.rgb.clone(), f.depth.clone(), o.preprocess, o.postprocess, Cloned(masks)});
  }

 private:
  struct Entry {
    Image rgb;
    cv::Mat depth;
    bool preprocess, postprocess;
    std::vector<Mask> masks;
  };
  mutable std::mutex mutex_;
  std::deque<Entry> entries_;
};

// The process's segmentations of mostly black pictures: prompt assets (an object on black)
// recur from episode to episode with the same object and texture, so the same pixels are
// segmented again and again across episodes. Kept as boxes of their non-zero pixels
// (core/boxed_image.h), compared pixel for pixel; a segmentation whose pictures and masks take
// more than kEntryBytes (a workspace view: its table is not black) is not kept, and past kBytes
// the least recently used goes first.
class PictureSegmentations {
 public:
  static constexpr size_t kBytes = 4 << 20, kEntryBytes = 64 << 10;

  // whether `frame` may be kept: a picture without a depth image (a workspace view has one, and
  // its grey table fills the box) whose non-zero box fits in an entry
  static bool MayKeep(const Frame& frame) {
    return frame.depth.empty() &&
           NonZeroBox(frame.rgb).area() * frame.rgb.elemSize() <= kEntryBytes;
  }

  struct Picture {
    explicit Picture(const Frame& f, const SegmentOptions& o)
        : rgb(f.rgb), depth(f.depth), preprocess(o.preprocess), postprocess(o.postprocess) {}
    bool operator==(const Picture& p) const {
      return preprocess == p.preprocess && postprocess == p.postprocess && rgb == p.rgb &&
             depth == p.depth;
    }
    size_t bytes() const { return rgb.bytes() + depth.bytes(); }

    BoxedImage rgb, depth;
    bool preprocess, postprocess;
  };

  std::optional<std::vector<Mask>> Find(const Picture& picture) {
    std::lock_guard<std::mutex> lock(mutex_);
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if (it->picture == picture) {
        entries_.splice(entries_.begin(), entries_, it);
        std::vector<Mask> masks;
        for (const BoxedImage& m : entries_.front().masks) masks.push_back(m.Unboxed());
        return masks;
      }
    }
    return std::nullopt;
  }

  void Add(Picture picture, const std::vector<Mask>& masks) {
    Entry e{std::move(picture), {}, 0};
    e.bytes = e.picture.bytes();
    for (const Mask& m : masks) {
      e.masks.emplace_back(m);
      e.bytes += e.masks.back().bytes();
    }
    if (e.bytes > kEntryBytes) return;
    std::lock_guard<std::mutex> lock(mutex_);
    while (bytes_ + e.bytes > kBytes) {
      bytes_ -= entries_.back().bytes;
      entries_.pop_back();
    }
    bytes_ += e.bytes;
    entries_.push_front(std::move(e));
  }

 private:
  struct Entry {
    Picture picture;
    std::vector<BoxedImage> masks;
    size_t bytes;
  };
  std::mutex mutex_;
  std::list<Entry> entries_;  // most recently used first
  size_t bytes_ = 0;
};

PictureSegmentations& KeptPictureSegmentations() {
  static auto* kept = new PictureSegmentations;  // never destroyed: threads may still segment
  return *kept;
}

std::vector<Mask> SegmentClassic(const Frame& frame, const SegmentOptions& options) {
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
  for (const Component& piece : Components(fg, scale)) {
    for (Mask& object : SplitComponent(image, piece, shadows, frame.depth)) {
      masks.push_back(std::move(object));
    }
  }
  if (options.postprocess) return Postprocess(std::move(masks));
  std::stable_sort(masks.begin(), masks.end(), [](const Mask& a, const Mask& b) {
    return cv::countNonZero(a) > cv::countNonZero(b);
  });
  return masks;
}

// the process's segmentation of `frame` where it keeps one, else a new one (kept if it may be)
std::vector<Mask> KeptOrSegmented(const Frame& frame, const SegmentOptions& options) {
  if (!PictureSegmentations::MayKeep(frame)) return SegmentClassic(frame, options);
  PictureSegmentations::Picture picture(frame, options);
  if (auto kept = KeptPictureSegmentations().Find(picture)) return std::move(*kept);
  std::vector<Mask> masks = SegmentClassic(frame, options);
  KeptPictureSegmentations().Add(std::move(picture), masks);
  return masks;
}

class ClassicSegmenter : public Segmenter {
 public:
  std::string name() const override { return "classic"; }
  bool reads_truth() const override { return false; }

  std::vector<Mask> Segment(const Frame& frame, const SegmentOptions& options) const override {
    if (auto seen = recent_.Find(frame, options)) return std::move(*seen);
    std::vector<Mask> masks = KeptOrSegmented(frame, options);
    recent_.Add(frame, options, masks);
    return masks;
  }

 private:
  mutable RecentSegmentations recent_;
};

}  // namespace

std::unique_ptr<Segmenter> MakeClassicSegmenter() { return std::make_unique<ClassicSegmenter>(); }

}  // namespace i2a::perception
