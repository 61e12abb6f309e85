#include "i2a/api/action_resolver.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgproc.hpp>
#include <queue>

#include "i2a/api/mask_geometry.h"
#include "i2a/core/pose.h"
#include "i2a/perception/preprocess.h"
#include "i2a/script/error.h"
#include "i2a/world/model_builder.h"
#include "i2a/world/workspace.h"

namespace i2a::api {
namespace {

using script::HostError;

std::array<double, 2> ToTable(const world::CameraModel& cam, PixelXY p) {
  return cam.TablePoint({p.row, p.col});
}

std::array<double, 2> Clamp(const ActionObject::Bounds& b, double x, double y) {
  return {std::clamp(x, b.x_min, b.x_max), std::clamp(y, b.y_min, b.y_max)};
}

// the farthest pixel centre of `mask` from `centre`, in pixels
double MaskRadius(const Mask& mask, PixelXY centre) {
  std::vector<cv::Point> pts;
  cv::findNonZero(mask, pts);
  double radius = 0;
  for (const cv::Point& p : pts) {
    radius = std::max(radius, std::hypot(p.y + 0.5 - centre.row, p.x + 0.5 - centre.col));
  }
  return radius;
}

// ---- planned pushes ----

using Point = std::array<double, 2>;

// the way on the grid keeps this much more than the clearances, so that the straight pushes cut
// from it have room to spare
constexpr double kGridSlack = 0.004;
// this near its start and its place (beyond the object's reach) the way may pass objects to avoid
// closer than the blade's half-width: there the blade comes down behind the object, not beside it
constexpr double kNearEnds = 0.04;

double Dist(Point a, Point b) { return std::hypot(a[0] - b[0], a[1] - b[1]); }

std::string Centimetres(double metres) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f cm", metres * 100);
  return buf;
}

std::string At(Point p) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "(%.3f, %.3f)", p[0], p[1]);
  return buf;
}

// metres from each pixel to the nearest pixel of `mask`, a pixel less for where in their pixels
// the two points lie; far everywhere for an empty mask
cv::Mat ClearanceMap(const Mask& mask, cv::Size size, double metres_per_pixel) {
  if (mask.empty() || cv::countNonZero(mask) == 0) return cv::Mat(size, CV_32F, cv::Scalar(1e3));
  if (mask.size() != size) {
    throw HostError("ValueError", "PlanPush() masks come from images of different sizes");
  }
  cv::Mat dist;
  cv::distanceTransform(mask == 0, dist, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  return (dist - 1) * metres_per_pixel;
}

// what a planned push must keep clear of, as the camera sees it
struct WayMap {
  const world::CameraModel& cam;
  ActionObject::Bounds bounds;
  double reach;         // how far the object reaches from its centre
  cv::Mat line, avoid;  // ClearanceMap of the line's mask, of the objects to avoid

  // metres from table point `p` to the mask of `dist` (beyond the image, as from its nearest
  // pixel: the blade may come down beyond what the camera sees)
  double Clear(const cv::Mat& dist, Point p) const {
    world::PixelPoint px = cam.WorldToPixel(p[0], p[1]);
    int r = std::clamp(static_cast<int>(std::floor(px.row)), 0, dist.rows - 1);
    int c = std::clamp(static_cast<int>(std::floor(px.col)), 0, dist.cols - 1);
    return dist.at<float>(r, c);
  }
  bool Inside(Point p, double inset) const {
    return p[0] >= bounds.x_min + inset && p[0] <= bounds.x_max - inset &&
           p[1] >= bounds.y_min + inset && p[1] <= bounds.y_max - inset;
  }
  // the object centred at `p` keeps `margin` more than the clearances
  bool ObjectClear(Point p, double margin) const {
    return Inside(p, reach) && Clear(line, p) >= reach + kLineClearance + margin &&
           Clear(avoid, p) >= reach + kAvoidClearance + margin;
  }
};

// Whether one straight push from `a` to `b` keeps the object and the blade clear by `margin` more
// than the clearances: the object's way, the band the blade drives through from where it comes
// down behind the object, and both of the push's poses inside the bounds (so that none is
// clamped).
bool StrokeClear(const WayMap& m, Point a, Point b, double margin) {
  double length = Dist(a, b);
  if (length < kMinPush) return false;
  Point d = {(b[0] - a[0]) / length, (b[1] - a[1]) / length}, n = {-d[1], d[0]};
  auto along = [&](Point p, double t, double s) {
    return Point{p[0] + d[0] * t + n[0] * s, p[1] + d[1] * t + n[1] * s};
  };
  double lead = m.reach + kPlannedBladeGap + world::kBladeThickness / 2 - world::kPushLead;
  double short_of = world::kPushShort - world::kBladeThickness / 2 - m.reach;
  if (!m.Inside(along(a, -lead, 0), 0) || !m.Inside(along(b, short_of, 0), 0)) return false;
  int steps = static_cast<int>(std::ceil(length / (m.cam.metres_per_pixel / 2)));
  for (int k = 0; k <= steps; ++k) {
    if (!m.ObjectClear(along(a, length * k / steps, 0), margin)) return false;
  }
  Point down = along(a, -(m.reach + kPlannedBladeGap + world::kBladeThickness), 0);
  constexpr int kAcross = 3;
  for (int k = 0; k <= steps; ++k) {
    for (int s = -kAcross; s <= kAcross; ++s) {
      Point q = along(down, length * k / steps, world::kBladeWidth / 2 * s / kAcross);
      if (m.Clear(m.avoid, q) < kAvoidClearance + margin) return false;
    }
  }
  return true;
}

// The shortest way from `start` to `goal` over the pixel grid, 8-connected, through the pixels
// where the object keeps kGridSlack more than the clearances (and, away from both ends, the
// blade's half-width from objects to avoid); empty when there is none.
std::vector<Point> GridWay(const WayMap& m, Point start, Point goal) {
  int rows = m.line.rows, cols = m.line.cols;
  double blade_reach = std::max(m.reach, world::kBladeWidth / 2);
  auto centre = [&](int i) { return m.cam.TablePoint({i / cols + 0.5, i % cols + 0.5}); };
  auto free = [&](int i) {
    Point p = centre(i);
    bool near_ends = std::min(Dist(p, start), Dist(p, goal)) < m.reach + kNearEnds;
    return m.Inside(p, m.reach) && m.Clear(m.line, p) >= m.reach + kLineClearance + kGridSlack &&
           m.Clear(m.avoid, p) >=
               (near_ends ? m.reach : blade_reach) + kAvoidClearance + kGridSlack;
  };
  auto cell = [&](Point p) {
    world::PixelPoint px = m.cam.WorldToPixel(p[0], p[1]);
    int r = std::clamp(static_cast<int>(std::floor(px.row)), 0, rows - 1);
    int c = std::clamp(static_cast<int>(std::floor(px.col)), 0, cols - 1);
    return r * cols + c;
  };
  int from = cell(start), to = cell(goal);
  std::vector<double> cost(rows * cols, INFINITY);
  std::vector<int> previous(rows * cols, -1);
  using Entry = std::pair<double, int>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  cost[from] = 0;
  open.push({0, from});
  while (!open.empty()) {
    auto [c, i] = open.top();
    open.pop();
    if (i == to) break;
    if (c > cost[i]) continue;
    for (int dr = -1; dr <= 1; ++dr) {
      for (int dc = -1; dc <= 1; ++dc) {
        int r = i / cols + dr, k = i % cols + dc;
        if ((dr == 0 && dc == 0) || r < 0 || k < 0 || r >= rows || k >= cols) continue;
        int j = r * cols + k;
        double next = c + std::hypot(dr, dc);
        if (next >= cost[j] || (j != to && !free(j))) continue;
        cost[j] = next;
        previous[j] = i;
        open.push({next, j});
      }
    }
  }
  if (previous[to] < 0 && to != from) return {};
  std::vector<Point> way = {goal};
  for (int i = previous[to]; i >= 0 && i != from; i = previous[i]) way.push_back(centre(i));
  way.push_back(start);
  std::reverse(way.begin(), way.end());
  return way;
}

// the way cut into straight pushes: from each point, the farthest point of the way that one push
// reaches with room to spare (or else, the next one, with none); empty when a push is not clear
std::vector<Point> CutIntoStrokes(const WayMap& m, const std::vector<Point>& way) {
  std::vector<Point> strokes;
  size_t i = 0;
  while (i + 1 < way.size()) {
    size_t next = 0;
    for (size_t j = way.size() - 1; j > i && next == 0; --j) {
      if (StrokeClear(m, way[i], way[j], kGridSlack / 2)) next = j;
    }
    for (size_t j = i + 1; j < way.size() && next == 0; ++j) {
      if (StrokeClear(m, way[i], way[j], 0)) next = j;
    }
    if (next == 0) return {};
    strokes.push_back(way[next]);
    i = next;
  }
  return strokes;
}

}  // namespace

Mask PickMaskNow(const Mask& picked, const Image* picked_view, const std::vector<Mask>& now,
                 const Image& view) {
  Mask region = FilledMask(picked);
  int region_area = cv::countNonZero(region);
  const Mask* inner = nullptr;
  const Mask* same = nullptr;
  double best_iou = kCloseIoU;
  for (const Mask& m : now) {
    int area = cv::countNonZero(m);
    int overlap = cv::countNonZero(m & region);
    double iou = MaskIoU(m, picked);
    // the picked object itself is not inside itself (a frame's thin outline covers a small
    // part of its filled region)
    bool itself = iou >= kSameObjectIoU;
    if (!itself && area > 0 && overlap >= kInsideFraction * area &&
        area < kSmallerFraction * region_area && (!inner || area > cv::countNonZero(*inner))) {
      inner = &m;
    }
    if (iou > best_iou) {
      best_iou = iou;
      same = &m;
    }
  }
  if (inner) return *inner;
  if (same && best_iou >= kSameObjectIoU && picked_view) {
    if (std::optional<Mask> put = ContentPutSince(region, *picked_view, view)) return *put;
  }
  return same ? *same : picked;
}

std::optional<Mask> ContentPutSince(const Mask& region, const Image& before, const Image& view) {
  if (before.size() != view.size()) return std::nullopt;
  Mask blob = ChangedBlob(before, view, region, kChangeLevel);
  int area = cv::countNonZero(blob);
  double scale = view.rows / 128.0;
  if (area < kMinObjectPixels * scale * scale ||
      area >= kSmallerFraction * cv::countNonZero(region)) {
    return std::nullopt;
  }
  return blob;
}

std::array<double, 2> FreeSpot(const Mask& mask, const std::vector<Mask>& now,
                               const std::vector<std::array<double, 2>>& keep_clear,
                               const world::CameraModel& cam) {
  Mask obstacles = Mask::zeros(mask.size(), CV_8UC1);
  for (const Mask& m : now) {
    if (MaskIoU(m, mask) < kSameObjectIoU) obstacles |= FilledMask(m);
  }
  double clear_px = kTargetClearance / cam.metres_per_pixel;
  for (const auto& t : keep_clear) {
    world::PixelPoint p = cam.WorldToPixel(t[0], t[1]);
    cv::circle(obstacles, cv::Point(static_cast<int>(p.col), static_cast<int>(p.row)),
               static_cast<int>(clear_px), 255, -1);
  }
  // the object needs room for itself: its farthest pixel from its centre
  std::optional<PixelXY> spot = FreestPixel(obstacles, MaskRadius(mask, MaskCentre(mask)) + 2);
  if (!spot) {
    throw HostError("RuntimeError", "no free table space to move an object out of the way");
  }
  return ToTable(cam, *spot);
}

Mask MaterialSeen(const Mask& object, const Image& view) {
  Mask material = object.clone();
  // the grey of the object and its patches lie in the object's box: looked for there only
  cv::Rect box = MaskBox(object);
  if (box.empty()) return material;
  perception::Background bg = perception::EstimateBackground(view);
  Mask grey = object(box) & perception::TableGreyMask(view(box), bg);
  // a few grey pixels are the object's own texture (a checkerboard's dark squares blend into the
  // shadow grey), a larger patch is a hole the table shows through
  cv::Mat labels, stats, centroids;
  int n = cv::connectedComponentsWithStats(grey, labels, stats, centroids, 8, CV_32S);
  double scale = view.rows / 128.0;
  Mask material_in_box = material(box);
  for (int i = 1; i < n; ++i) {
    if (stats.at<int>(i, cv::CC_STAT_AREA) > kTexturePatchPixels * scale * scale) {
      material_in_box.setTo(0, labels == i);
    }
  }
  // an object mostly of the table's own grey is no hole: it keeps its whole mask
  bool enough = cv::countNonZero(material) >= kMaterialFraction * cv::countNonZero(object);
  return enough ? material : object;
}

world::Action ResolvePickPlace(const Mask& object, const Mask& material,
                               std::array<double, 2> target, double turn,
                               const ActionObject::Bounds& bounds, const world::CameraModel& cam,
                               const std::vector<std::array<double, 2>>& missed) {
  std::vector<PixelXY> avoid;
  for (const auto& m : missed) {
    world::PixelPoint p = cam.WorldToPixel(m[0], m[1]);
    avoid.push_back({p.row, p.col});
  }
  PixelXY pixel = GraspPixel(material, avoid, kMissClearance / cam.metres_per_pixel);
  std::array<double, 2> grasp = ToTable(cam, pixel);
  std::array<double, 2> centre = ToTable(cam, MaskCentre(object));
  // the cup turns about the grasp point: place it so that the centre lands on the target
  Vec3 offset = Quat::FromYaw(turn).Rotate({grasp[0] - centre[0], grasp[1] - centre[1], 0});
  return world::Action::Simple(Clamp(bounds, grasp[0], grasp[1]), 0,
                               Clamp(bounds, target[0] + offset.x, target[1] + offset.y), turn);
}

world::Action ResolvePush(const Mask& object, std::array<double, 2> place,
                          const ActionObject::Bounds& bounds, const world::CameraModel& cam,
                          double gap) {
  std::array<double, 2> centre = ToTable(cam, MaskCentre(object));
  double dx = place[0] - centre[0], dy = place[1] - centre[1];
  double length = std::hypot(dx, dy);
  if (length < kMinPush) {
    throw HostError("ValueError", "Push() place is where the object already is: nothing to push");
  }
  dx /= length;
  dy /= length;
  // how far the object reaches from its centre along the push
  std::vector<cv::Point> pts;
  cv::findNonZero(object, pts);
  double reach = 0;
  for (const cv::Point& p : pts) {
    std::array<double, 2> t = ToTable(cam, {p.y + 0.5, p.x + 0.5});
    reach = std::max(reach, (t[0] - centre[0]) * dx + (t[1] - centre[1]) * dy);
  }
  // the pixel's far corner along the push, not its centre
  reach += cam.metres_per_pixel / 2 * (std::abs(dx) + std::abs(dy));
  double behind = reach + gap + world::kBladeThickness / 2 - world::kPushLead;
  double ahead = world::kPushShort - world::kBladeThickness / 2 - reach;
  world::Action action;
  action.pose0_position = Clamp(bounds, centre[0] - dx * behind, centre[1] - dy * behind);
  action.pose1_position = Clamp(bounds, place[0] + dx * ahead, place[1] + dy * ahead);
  return action;
}

Mask MaskMovedTo(const Mask& mask, std::array<double, 2> to, const world::CameraModel& cam) {
  PixelXY from = MaskCentre(mask);
  world::PixelPoint there = cam.WorldToPixel(to[0], to[1]);
  cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, std::round(there.col - from.col), 0, 1,
                   std::round(there.row - from.row));
  Mask moved;
  cv::warpAffine(mask, moved, shift, mask.size(), cv::INTER_NEAREST);
  return moved;
}

std::vector<std::array<double, 2>> PlanPushWay(const Mask& object, std::array<double, 2> place,
                                               const Mask& line, const Mask& avoid,
                                               const ActionObject::Bounds& bounds,
                                               const world::CameraModel& cam) {
  PixelXY middle = MaskCentre(object);
  Point start = ToTable(cam, middle);
  double reach = (MaskRadius(object, middle) + 0.5) * cam.metres_per_pixel;
  WayMap m{cam, bounds, reach, ClearanceMap(line, object.size(), cam.metres_per_pixel),
           ClearanceMap(avoid, object.size(), cam.metres_per_pixel)};
  if (Dist(start, place) < kMinPush) {
    throw HostError("ValueError",
                    "PlanPush() place is where the object already is: nothing to push");
  }
  // what the ends must keep: the object reaches `reach` from its centre
  std::string keeps = "; the object reaches " + Centimetres(reach) + " from its centre and keeps ";
  auto check_end = [&](Point p, const std::string& what) {
    if (!m.Inside(p, reach)) {
      throw HostError("ValueError",
                      "PlanPush() " + what + " " + At(p) + " leaves the object outside the bounds");
    }
    if (double c = std::max(0.0, m.Clear(m.line, p)); c < reach + kLineClearance) {
      throw HostError("ValueError", "PlanPush() " + what + " " + At(p) + " is " + Centimetres(c) +
                                        " from the line's mask" + keeps +
                                        Centimetres(kLineClearance) + " from it");
    }
    if (double c = std::max(0.0, m.Clear(m.avoid, p)); c < reach + kAvoidClearance) {
      throw HostError("ValueError", "PlanPush() " + what + " " + At(p) + " is " + Centimetres(c) +
                                        " from an object to avoid" + keeps +
                                        Centimetres(kAvoidClearance) + " from them");
    }
  };
  check_end(start, "object at");
  check_end(place, "place");
  std::vector<Point> strokes = CutIntoStrokes(m, GridWay(m, start, place));
  if (strokes.empty()) {
    throw HostError("RuntimeError",
                    "PlanPush() found no way from " + At(start) + " to " + At(place) +
                        " that keeps the object " + Centimetres(kLineClearance) +
                        " from the line's mask and the object and the blade " +
                        Centimetres(kAvoidClearance) + " from the objects to avoid");
  }
  if (strokes.size() > static_cast<size_t>(kMaxStrokes)) {
    throw HostError("RuntimeError", "PlanPush() way from " + At(start) + " to " + At(place) +
                                        " takes " + std::to_string(strokes.size()) +
                                        " pushes, more than " + std::to_string(kMaxStrokes));
  }
  return strokes;
}

}  // namespace i2a::api
