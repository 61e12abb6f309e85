// 2-D polygons in the footprint plane of an object: the cross-sections the catalogue's parts are
// extruded from, and the outlines that tests, drawings and perception read back.
//
// A `Polygon` is a list of vertices, counter-clockwise seen from above (+z), in metres in the
// object frame. The helpers below make the convex pieces every shape is built from.
//
//   assets::Polygon hex = assets::RegularPolygon(6, 0.05);
//   bool inside = assets::ContainsConvex(hex, {0.01, 0.0});
//   std::vector<assets::Polygon> arc = assets::AnnulusSectors({0, 0}, 0.03, 0.05, 0, M_PI, 9);
#pragma once

#include <vector>

namespace i2a::assets {

struct Vec2 {
  double x = 0, y = 0;
  Vec2 operator+(const Vec2& o) const { return {x + o.x, y + o.y}; }
  Vec2 operator-(const Vec2& o) const { return {x - o.x, y - o.y}; }
  Vec2 operator*(double s) const { return {x * s, y * s}; }
};

using Polygon = std::vector<Vec2>;

// z component of (b - a) x (c - a): positive when a, b, c turn counter-clockwise
double Cross(Vec2 a, Vec2 b, Vec2 c);
// positive for a counter-clockwise polygon
double SignedArea(const Polygon& polygon);
// the polygon with its vertices in counter-clockwise order
Polygon CounterClockwise(Polygon polygon);

// the axis-aligned rectangle with corners (x0, y0) and (x1, y1)
Polygon Rect(double x0, double y0, double x1, double y1);
// a regular n-gon of circumradius `radius`, first vertex at angle `phase` from +x
Polygon RegularPolygon(int n, double radius, double phase = 0, Vec2 centre = {});
// the quad between radii r_in and r_out and angles a0 < a1 (straight chords): one convex piece
// of a ring
Polygon AnnulusSector(Vec2 centre, double r_in, double r_out, double a0, double a1);
// the arc from a0 to a1 cut into `n` equal annulus sectors
std::vector<Polygon> AnnulusSectors(Vec2 centre, double r_in, double r_out, double a0, double a1,
                                    int n);
// the smallest convex polygon holding every point (counter-clockwise, no collinear vertices)
Polygon ConvexHull(std::vector<Vec2> points);

// whether `p` is inside (or within `eps` of) a convex counter-clockwise polygon
bool ContainsConvex(const Polygon& convex, Vec2 p, double eps = 1e-12);
// the part of convex polygon `subject` inside convex polygon `clip` (both counter-clockwise;
// Sutherland-Hodgman), empty when they do not overlap
Polygon ClipConvex(const Polygon& subject, const Polygon& clip);
// the polygon turned by `yaw` about the origin, then scaled by `scale`
Polygon Transformed(const Polygon& polygon, double yaw, double scale = 1.0);

}  // namespace i2a::assets
