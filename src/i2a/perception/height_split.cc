// How height tells an object from its base.
//
// The piece's pixels are grouped into surfaces: 4-neighbours whose heights differ by less than
// kStep lie on one surface (a bowl's wall slopes gently from pixel to pixel; an object's top
// stands a few centimetres above what it rests on, a sheer step). A surface is an object on the
// base when it is object-sized; lies mostly within the piece or over a wide hole of it (a
// pallet's boards, split by gaps that show the table, lie along the piece's outline; an object
// over a frame's hole borders the table the frame encloses, a hole wider than a pallet's gaps);
// stands above its neighbours in the piece (or the table in that hole) along most of its outline
// (a container's floor lies below its walls; a bowl's wall, cut into rings where it is steep,
// rises on one side and falls on the other); is not a ring round most of its own area (a
// container's rim, above the floor it encloses); and does not draw most of the piece's outer
// outline (a bowl's wall, cut from its floor where the two meet at a step). The base keeps the
// rest.
#include "i2a/perception/height_split.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <vector>

namespace i2a::perception {
namespace {

// views are 128 rows at scale 1; areas below are at scale 1
constexpr double kBaseRows = 128;
// neighbours nearer in height than this (metres) lie on one surface: a bowl's wall rises a few
// millimetres from one pixel to the next at scale 1, and the flattest object stands 10 mm tall
constexpr float kStep = 0.006f;
// an object covers at least kMinArea pixels and at most kMaxShare of the piece
constexpr double kMinArea = 60, kMaxShare = 0.6;
// at least kMinInside of its outline lies within the piece or borders a wide hole of it (the
// rest borders the table round the piece), and along kMinRaised of that it stands above its
// neighbour
constexpr double kMinInside = 0.3, kMinRaised = 0.6;
// the holes it encloses cover at most kMaxHole of its outline's area (a letter's hole is a
// quarter of it; a rim's hole, the floor, most)
constexpr double kMaxHole = 0.45;
// an object resting in or on a base draws at most kMaxRimShare of the piece's outer outline
// (one leaning out over a bowl's rim a little); the base's own outermost surface draws most of
// it (a bowl's wall, cut from its floor where the two meet at a step)
constexpr double kMaxRimShare = 0.5;
// a hole of the piece this far (pixels at scale 1) from its edge somewhere is a frame's hole
constexpr double kMinHoleInset = 2.5;

const cv::Point kFour[] = {{1, 0}, {-1, 0}, {0, 1}, {0, -1}};

bool Within(const cv::Mat& m, cv::Point q) {
  return q.x >= 0 && q.y >= 0 && q.x < m.cols && q.y < m.rows;
}

// 4-connected surfaces of the piece, labelled from 1 (0 off the piece): neighbours nearer than
// kStep in height; returns their count
int LabelSurfaces(const cv::Mat1b& piece, const cv::Mat1f& depth, cv::Mat1i& label) {
  label = cv::Mat1i::zeros(piece.size());
  int count = 0;
  std::vector<cv::Point> stack;
  for (int r = 0; r < piece.rows; ++r) {
    for (int c = 0; c < piece.cols; ++c) {
      if (!piece(r, c) || label(r, c)) continue;
      label(r, c) = ++count;
      stack.push_back({c, r});
      while (!stack.empty()) {
        cv::Point p = stack.back();
        stack.pop_back();
        for (cv::Point d : kFour) {
          cv::Point q = p + d;
          if (!Within(piece, q) || !piece(q) || label(q)) continue;
          if (std::abs(depth(q) - depth(p)) >= kStep) continue;
          label(q) = count;
          stack.push_back(q);
        }
      }
    }
  }
  return count;
}

// The table the piece encloses where it is wide enough to be a frame's hole (a pallet's gaps,
// closed at their ends by its blocks, are a slit too narrow): an object lying over a frame's
// hole borders it along most of its outline, and stands above it as above the frame.
cv::Mat1b WideHoles(const cv::Mat1b& piece, double scale) {
  cv::Mat1i labels;
  int n = cv::connectedComponents(piece == 0, labels, 4, CV_32S);
  cv::Mat1f inset;
  cv::distanceTransform(piece == 0, inset, cv::DIST_L2, 3);
  // regions touching the box's border are the table round the piece; the rest are its holes
  std::vector<bool> open(n, false), wide(n, false);
  for (int r = 0; r < piece.rows; ++r) {
    for (int c = 0; c < piece.cols; ++c) {
      int l = labels(r, c);
      if (r == 0 || c == 0 || r == piece.rows - 1 || c == piece.cols - 1) open[l] = true;
      if (inset(r, c) >= kMinHoleInset * scale) wide[l] = true;
    }
  }
  cv::Mat1b holes = cv::Mat1b::zeros(piece.size());
  for (int r = 0; r < piece.rows; ++r) {
    for (int c = 0; c < piece.cols; ++c) {
      int l = labels(r, c);
      if (!piece(r, c) && !open[l] && wide[l]) holes(r, c) = 255;
    }
  }
  return holes;
}

// what each surface's outline borders: pixels off the piece, pixels of the piece (or of a wide
// hole in it), and those of them it stands above
struct Outline {
  int area = 0, outside = 0, inside = 0, raised = 0;
};

std::vector<Outline> MeasureOutlines(const cv::Mat1b& piece, const cv::Mat1b& holes,
                                     const cv::Mat1f& depth, const cv::Mat1i& label, int count) {
  std::vector<Outline> out(count + 1);
  for (int r = 0; r < piece.rows; ++r) {
    for (int c = 0; c < piece.cols; ++c) {
      int l = label(r, c);
      if (!l) continue;
      Outline& o = out[l];
      o.area++;
      for (cv::Point d : kFour) {
        cv::Point q(c + d.x, r + d.y);
        bool off = !Within(piece, q) || !piece(q);
        if (off && Within(piece, q) && holes(q)) {
          o.inside++;
          o.raised += depth(q) - depth(r, c) >= kStep;
        } else if (off) {
          o.outside++;
        } else if (label(q) != l) {
          o.inside++;
          // nearer the camera is higher
          o.raised += depth(q) - depth(r, c) >= kStep;
        }
      }
    }
  }
  return out;
}

// whether the surface's holes cover more than kMaxHole of its outline's area
bool IsRing(const Mask& surface, int area) {
  std::vector<std::vector<cv::Point>> contours;
  cv::findContours(surface.clone(), contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_NONE);
  Mask filled = Mask::zeros(surface.size(), CV_8UC1);
  cv::drawContours(filled, contours, -1, 255, cv::FILLED);
  double whole = cv::countNonZero(filled);
  return whole - area > kMaxHole * whole;
}

}  // namespace

std::vector<Mask> SplitByHeight(const Mask& component, const cv::Mat& depth) {
  double scale = component.rows / kBaseRows;
  cv::Rect box = cv::boundingRect(component);
  cv::Mat1b piece = component(box);
  cv::Mat1f d = depth(box);
  cv::Mat1i label;
  int count = LabelSurfaces(piece, d, label);
  if (count < 2) return {};
  std::vector<Outline> outlines = MeasureOutlines(piece, WideHoles(piece, scale), d, label, count);
  double area = cv::countNonZero(piece);
  int rim = 0;  // the piece's outer outline: every surface's border with the table round it
  for (const Outline& o : outlines) rim += o.outside;
  Mask base = component.clone();
  std::vector<Mask> parts;
  for (int l = 1; l <= count; ++l) {
    const Outline& o = outlines[l];
    if (o.area < kMinArea * scale * scale || o.area > kMaxShare * area) continue;
    if (o.outside > kMaxRimShare * rim) continue;
    if (o.inside < kMinInside * (o.inside + o.outside)) continue;
    if (o.raised < kMinRaised * o.inside) continue;
    Mask surface = label == l;
    if (IsRing(surface, o.area)) continue;
    Mask object = Mask::zeros(component.size(), CV_8UC1);
    surface.copyTo(object(box));
    base.setTo(0, object);
    parts.push_back(object);
  }
  if (parts.empty()) return {};
  parts.insert(parts.begin(), base);
  return parts;
}

}  // namespace i2a::perception
