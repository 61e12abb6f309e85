// Positions, orientations and the planar poses the tabletop uses.
//
// Quaternions follow MuJoCo's (w, x, y, z) order inside the project; VIMA's actions write them
// as (x, y, z, w), and `Quat::FromXyzw` / `ToXyzw` convert at that boundary.
//
//   i2a::Quat q = i2a::Quat::FromYaw(M_PI / 2);
//   double yaw = q.Yaw();                       // pi/2
//   double d = i2a::AngleDiff(a, b);            // a - b wrapped to (-pi, pi]
#pragma once

#include <array>
#include <cmath>

namespace i2a {

struct Vec3 {
  double x = 0, y = 0, z = 0;
  Vec3 operator+(const Vec3& o) const { return {x + o.x, y + o.y, z + o.z}; }
  Vec3 operator-(const Vec3& o) const { return {x - o.x, y - o.y, z - o.z}; }
  Vec3 operator*(double s) const { return {x * s, y * s, z * s}; }
  double Norm() const { return std::sqrt(x * x + y * y + z * z); }
  double NormXY() const { return std::hypot(x, y); }
};

struct Quat {
  double w = 1, x = 0, y = 0, z = 0;
  static Quat FromYaw(double yaw) { return {std::cos(yaw / 2), 0, 0, std::sin(yaw / 2)}; }
  static Quat FromXyzw(const std::array<double, 4>& q) { return {q[3], q[0], q[1], q[2]}; }
  std::array<double, 4> ToXyzw() const { return {x, y, z, w}; }
  // rotation about world z of this orientation (heading of its x axis in the xy plane)
  double Yaw() const {
    return std::atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z));
  }
  Quat operator*(const Quat& o) const {
    return {w * o.w - x * o.x - y * o.y - z * o.z, w * o.x + x * o.w + y * o.z - z * o.y,
            w * o.y - x * o.z + y * o.w + z * o.x, w * o.z + x * o.y - y * o.x + z * o.w};
  }
  Quat Normalized() const {
    double n = std::sqrt(w * w + x * x + y * y + z * z);
    if (n == 0) return {};
    return {w / n, x / n, y / n, z / n};
  }
  Vec3 Rotate(const Vec3& v) const;
};

// a rigid pose: position then orientation
struct Pose {
  Vec3 position;
  Quat orientation;
};

// `a - b` wrapped into (-pi, pi]
double AngleDiff(double a, double b);

// the smallest angle between two yaws when the object looks the same after turning by
// `symmetry` radians (2*pi for no symmetry, 0 for any angle)
double YawErrorModulo(double a, double b, double symmetry);

inline double DegToRad(double d) { return d * M_PI / 180.0; }
inline double RadToDeg(double r) { return r * 180.0 / M_PI; }

}  // namespace i2a
