#include "i2a/world/camera.h"

#include <cmath>

#include "i2a/world/workspace.h"

namespace i2a::world {
namespace {

// the table point the front camera's principal ray hits (VIMA.md: about x = 0.41)
constexpr double kFrontTargetX = 0.41;

double FovyFor(double half_height_m) {
  return RadToDeg(2 * std::atan(half_height_m / kCameraDistance));
}

}  // namespace

const char* ViewLabel(ViewName view) { return view == ViewName::kTop ? "top" : "front"; }

PixelPoint CameraModel::WorldToPixel(double x, double y) const {
  return {(x - kBounds.x_min) / metres_per_pixel, (y - kBounds.y_min) / metres_per_pixel};
}

std::array<double, 2> CameraModel::PixelToWorld(int row, int col) const {
  return {kBounds.x_min + (row + 0.5) * metres_per_pixel,
          kBounds.y_min + (col + 0.5) * metres_per_pixel};
}

std::array<double, 2> CameraModel::TablePoint(PixelPoint p) const {
  return {kBounds.x_min + p.row * metres_per_pixel, kBounds.y_min + p.col * metres_per_pixel};
}

PixelPoint CameraModel::Project(const Vec3& p) const {
  Vec3 d = p - position;
  auto dot = [](const Vec3& a, const Vec3& b) { return a.x * b.x + a.y * b.y + a.z * b.z; };
  return {height / 2.0 - dot(d, up) / metres_per_pixel,
          width / 2.0 + dot(d, right) / metres_per_pixel};
}

CameraModel TopCamera(int scale) {
  CameraModel c;
  c.name = "top";
  c.height = kImageHeight * scale;
  c.width = kImageWidth * scale;
  double span_x = kBounds.x_max - kBounds.x_min;  // 0.5 m over the rows
  c.metres_per_pixel = span_x / c.height;
  c.position = {(kBounds.x_min + kBounds.x_max) / 2, (kBounds.y_min + kBounds.y_max) / 2,
                kCameraDistance};
  c.right = {0, 1, 0};
  c.up = {-1, 0, 0};
  c.fovy_deg = FovyFor(span_x / 2);
  return c;
}

CameraModel FrontCamera(int scale) {
  CameraModel c;
  c.name = "front";
  c.height = kImageHeight * scale;
  c.width = kImageWidth * scale;
  double span_y = kBounds.y_max - kBounds.y_min;  // the width sees the full workspace width
  c.metres_per_pixel = span_y / c.width;
  double s = std::sqrt(0.5);  // 45 degrees down
  c.position = {kFrontTargetX + kCameraDistance * s, 0, kCameraDistance * s};
  c.right = {0, 1, 0};
  c.up = {-s, 0, s};
  c.fovy_deg = FovyFor(c.metres_per_pixel * c.height / 2);
  return c;
}

}  // namespace i2a::world
