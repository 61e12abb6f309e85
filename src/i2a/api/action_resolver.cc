#include "i2a/api/action_resolver.h"

#include <algorithm>
#include <cmath>
#include <opencv2/imgproc.hpp>

#include "i2a/api/mask_geometry.h"
#include "i2a/core/pose.h"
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

world::Action ResolvePickPlace(const Mask& object, std::array<double, 2> target, double turn,
                               const ActionObject::Bounds& bounds, const world::CameraModel& cam) {
  std::array<double, 2> grasp = ToTable(cam, GraspPixel(object));
  std::array<double, 2> centre = ToTable(cam, MaskCentre(object));
  // the cup turns about the grasp point: place it so that the centre lands on the target
  Vec3 offset = Quat::FromYaw(turn).Rotate({grasp[0] - centre[0], grasp[1] - centre[1], 0});
  return world::Action::Simple(Clamp(bounds, grasp[0], grasp[1]), 0,
                               Clamp(bounds, target[0] + offset.x, target[1] + offset.y), turn);
}

world::Action ResolvePush(const Mask& object, std::array<double, 2> place,
                          const ActionObject::Bounds& bounds, const world::CameraModel& cam) {
  std::array<double, 2> centre = ToTable(cam, MaskCentre(object));
  double dx = place[0] - centre[0], dy = place[1] - centre[1];
  double length = std::hypot(dx, dy);
  if (length < kMinPush) {
    throw HostError("ValueError", "Push() place is where the object already is: nothing to push");
  }
  dx /= length;
  dy /= length;
  // how far the object reaches from its centre along the push (half a pixel more)
  std::vector<cv::Point> pts;
  cv::findNonZero(object, pts);
  double reach = 0;
  for (const cv::Point& p : pts) {
    std::array<double, 2> t = ToTable(cam, {p.y + 0.5, p.x + 0.5});
    reach = std::max(reach, (t[0] - centre[0]) * dx + (t[1] - centre[1]) * dy);
  }
  reach += cam.metres_per_pixel / 2;
  double behind = reach + kBladeGap + world::kBladeThickness / 2 - world::kPushLead;
  double ahead = world::kPushShort - world::kBladeThickness / 2 - reach;
  world::Action action;
  action.pose0_position = Clamp(bounds, centre[0] - dx * behind, centre[1] - dy * behind);
  action.pose1_position = Clamp(bounds, place[0] + dx * ahead, place[1] + dy * ahead);
  return action;
}

}  // namespace i2a::api
