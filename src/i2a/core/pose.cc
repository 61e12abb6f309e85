#include "i2a/core/pose.h"

namespace i2a {

Vec3 Quat::Rotate(const Vec3& v) const {
  // v' = q v q*, expanded
  Quat p{0, v.x, v.y, v.z};
  Quat c{w, -x, -y, -z};
  Quat r = (*this) * p * c;
  return {r.x, r.y, r.z};
}

double AngleDiff(double a, double b) {
  double d = std::fmod(a - b, 2 * M_PI);
  if (d <= -M_PI) d += 2 * M_PI;
  if (d > M_PI) d -= 2 * M_PI;
  return d;
}

double YawErrorModulo(double a, double b, double symmetry) {
  if (symmetry <= 0) return 0;
  double d = std::fmod(std::fabs(AngleDiff(a, b)), symmetry);
  return std::min(d, symmetry - d);
}

}  // namespace i2a
