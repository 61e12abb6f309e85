#include "i2a/assets/polygon.h"

#include <algorithm>
#include <cmath>

namespace i2a::assets {

double Cross(Vec2 a, Vec2 b, Vec2 c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

double SignedArea(const Polygon& polygon) {
  double twice = 0;
  for (size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    twice += a.x * b.y - b.x * a.y;
  }
  return twice / 2;
}

Polygon CounterClockwise(Polygon polygon) {
  if (SignedArea(polygon) < 0) std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

Polygon Rect(double x0, double y0, double x1, double y1) {
  return CounterClockwise({{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}});
}

Polygon RegularPolygon(int n, double radius, double phase, Vec2 centre) {
  Polygon p;
  for (int i = 0; i < n; ++i) {
    double a = phase + 2 * M_PI * i / n;
    p.push_back({centre.x + radius * std::cos(a), centre.y + radius * std::sin(a)});
  }
  return p;
}

Polygon AnnulusSector(Vec2 centre, double r_in, double r_out, double a0, double a1) {
  Vec2 u0{std::cos(a0), std::sin(a0)}, u1{std::cos(a1), std::sin(a1)};
  return {centre + u0 * r_in, centre + u0 * r_out, centre + u1 * r_out, centre + u1 * r_in};
}

std::vector<Polygon> AnnulusSectors(Vec2 centre, double r_in, double r_out, double a0, double a1,
                                    int n) {
  std::vector<Polygon> sectors;
  for (int i = 0; i < n; ++i) {
    double b0 = a0 + (a1 - a0) * i / n, b1 = a0 + (a1 - a0) * (i + 1) / n;
    sectors.push_back(AnnulusSector(centre, r_in, r_out, b0, b1));
  }
  return sectors;
}

Polygon ConvexHull(std::vector<Vec2> points) {
  // Andrew's monotone chain; collinear points are dropped so every hull edge turns left
  std::sort(points.begin(), points.end(),
            [](Vec2 a, Vec2 b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  if (points.size() < 3) return points;
  Polygon hull(2 * points.size());
  size_t k = 0;
  for (size_t i = 0; i < points.size(); ++i) {
    while (k >= 2 && Cross(hull[k - 2], hull[k - 1], points[i]) <= 1e-15) --k;
    hull[k++] = points[i];
  }
  for (size_t i = points.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && Cross(hull[k - 2], hull[k - 1], points[i]) <= 1e-15) --k;
    hull[k++] = points[i];
  }
  hull.resize(k - 1);
  return hull;
}

bool ContainsConvex(const Polygon& convex, Vec2 p, double eps) {
  for (size_t i = 0; i < convex.size(); ++i) {
    const Vec2& a = convex[i];
    const Vec2& b = convex[(i + 1) % convex.size()];
    double length = std::hypot(b.x - a.x, b.y - a.y);
    if (length == 0) continue;
    if (Cross(a, b, p) / length < -eps) return false;
  }
  return !convex.empty();
}

Polygon ClipConvex(const Polygon& subject, const Polygon& clip) {
  Polygon out = subject;
  for (size_t i = 0; i < clip.size() && !out.empty(); ++i) {
    const Vec2& a = clip[i];
    const Vec2& b = clip[(i + 1) % clip.size()];
    Polygon in = std::move(out);
    out.clear();
    for (size_t j = 0; j < in.size(); ++j) {
      const Vec2& p = in[j];
      const Vec2& q = in[(j + 1) % in.size()];
      double sp = Cross(a, b, p), sq = Cross(a, b, q);
      if (sp >= 0) out.push_back(p);
      // the edge p-q crosses the clip line: keep the crossing point
      if ((sp >= 0) != (sq >= 0)) out.push_back(p + (q - p) * (sp / (sp - sq)));
    }
  }
  return out;
}

Polygon Transformed(const Polygon& polygon, double yaw, double scale) {
  double c = std::cos(yaw), s = std::sin(yaw);
  Polygon out;
  for (const Vec2& v : polygon)
    out.push_back({scale * (c * v.x - s * v.y), scale * (s * v.x + c * v.y)});
  return out;
}

}  // namespace i2a::assets
