// The two cameras of the tabletop and the exact mapping between top-view pixels and table xy.
//
// Both cameras sit 1 km away with a tiny field of view, as in VIMA-Bench, so they are
// orthographic for all practical purposes (a 7 cm tall point moves 0.007 px). The top view's
// row r and column c see the table point
//   x = 0.25 + (r + 0.5) * 0.5 / H,   y = -0.5 + (c + 0.5) * 1.0 / W
// for an H x W image (128 x 256 times `scale`).
//
//   world::CameraModel top = world::TopCamera(1);
//   auto [row, col] = top.WorldToPixel(0.5, 0.0);   // (64, 128) pixel corner at the centre
//   world::PixelPoint p = world::FrontCamera(1).Project({0.41, 0.0, 0.0});   // (64, 128) too
#pragma once

#include <array>
#include <string>

#include "i2a/core/pose.h"

namespace i2a::world {

enum class ViewName { kTop, kFront };
const char* ViewLabel(ViewName view);  // "top", "front"

struct PixelPoint {
  double row = 0, col = 0;  // continuous coordinates: pixel (r, c) spans [r, r+1) x [c, c+1)
};

struct CameraModel {
  std::string name;
  Vec3 position;
  Vec3 right;  // image +col direction in the world
  Vec3 up;     // image -row direction in the world
  double fovy_deg = 0;
  int width = 0, height = 0;
  double metres_per_pixel = 0;  // at the point the principal ray hits the table

  // top view only: where table point (x, y) appears; the centre of pixel (r, c) is (r+.5, c+.5)
  PixelPoint WorldToPixel(double x, double y) const;
  // top view only: the table point seen at the centre of pixel (row, col)
  std::array<double, 2> PixelToWorld(int row, int col) const;
  // top view only: the table point at continuous pixel coordinates (the inverse of WorldToPixel)
  std::array<double, 2> TablePoint(PixelPoint p) const;
  // either view: where world point `p` appears, in continuous pixel coordinates (orthographic:
  // the camera's position is on its principal ray, which hits the image's centre)
  PixelPoint Project(const Vec3& p) const;
};

// distance of both cameras from what they look at, metres
inline constexpr double kCameraDistance = 1000.0;
// the cameras' near and far planes, metres: what depth images span
inline constexpr double kDepthNear = kCameraDistance - 2;
inline constexpr double kDepthFar = kCameraDistance + 2;
// the VIMA image size at scale 1
inline constexpr int kImageHeight = 128;
inline constexpr int kImageWidth = 256;

CameraModel TopCamera(int scale);
CameraModel FrontCamera(int scale);

}  // namespace i2a::world
