// Blocks and the flat kitting shapes. Symmetric shapes are built around their centre of
// symmetry, so that turning the object about its origin by its symmetry angle leaves it looking
// the same; round outlines are regular polygons fine enough to pass for circles.
#include <cmath>

#include "i2a/assets/shape_parts.h"
#include "i2a/assets/shapes.h"

namespace i2a::assets {
namespace {

// vertices of a polygon standing in for a circle
constexpr int kCircleSides = 32;
// sectors of the ring (each one convex part)
constexpr int kRingSectors = 16;

Shape Extruded(const std::vector<Polygon>& sections, double height, Origin origin) {
  return Assemble(Prisms(sections, 0, height), origin);
}

}  // namespace

Shape BuildBlock(const Vec3& size) {
  return Extruded({Rect(-size.x / 2, -size.y / 2, size.x / 2, size.y / 2)}, size.z,
                  Origin::kAsBuilt);
}

Shape BuildCross(const Vec3& size) {
  double hx = size.x / 2, hy = size.y / 2;
  double a = size.x / 6;  // half the arm width: arms a third of the span wide
  return Extruded({Rect(-hx, -a, hx, a), Rect(-a, a, a, hy), Rect(-a, -hy, a, -a)}, size.z,
                  Origin::kAsBuilt);
}

Shape BuildDiamond(const Vec3& size) {
  double hx = size.x / 2, hy = size.y / 2;
  return Extruded({{{hx, 0}, {0, hy}, {-hx, 0}, {0, -hy}}}, size.z, Origin::kAsBuilt);
}

Shape BuildTriangle(const Vec3& size) {
  // equilateral with side size.x, a vertex pointing +y, centred on its centroid
  double r = size.x / std::sqrt(3.0);
  return Extruded({RegularPolygon(3, r, M_PI / 2)}, size.z, Origin::kAsBuilt);
}

Shape BuildFlower(const Vec3& size) {
  // four round petals along the axes around a round heart
  double reach = size.x / 2;
  double petal = 0.41 * reach;
  double centre = reach - petal;
  std::vector<Polygon> pieces = {RegularPolygon(kCircleSides, 0.55 * reach)};
  for (int k = 0; k < 4; ++k) {
    double a = k * M_PI / 2;
    pieces.push_back(
        RegularPolygon(kCircleSides, petal, a, {centre * std::cos(a), centre * std::sin(a)}));
  }
  return Extruded(pieces, size.z, Origin::kAsBuilt);
}

Shape BuildHeart(const Vec3& size) {
  // two round lobes and the convex hull of their lower halves with the bottom point
  double r = 0.27 * size.x;
  double cx = size.x / 2 - r;
  Polygon left = RegularPolygon(kCircleSides, r, 0, {-cx, 0});
  Polygon right = RegularPolygon(kCircleSides, r, 0, {cx, 0});
  std::vector<Vec2> lower = {{0, r - size.y}};
  for (const Polygon* lobe : {&left, &right}) {
    for (const Vec2& v : *lobe) {
      if (v.y <= 1e-12) lower.push_back(v);
    }
  }
  return Extruded({left, right, ConvexHull(lower)}, size.z, Origin::kBoxCentre);
}

Shape BuildHexagon(const Vec3& size) {
  // corner to corner along x
  return Extruded({RegularPolygon(6, size.x / 2)}, size.z, Origin::kAsBuilt);
}

Shape BuildPentagon(const Vec3& size) {
  // a vertex pointing +y; size.x is the width across the two side vertices
  double r = size.x / 2 / std::sin(DegToRad(72));
  return Extruded({RegularPolygon(5, r, M_PI / 2)}, size.z, Origin::kAsBuilt);
}

Shape BuildStar(const Vec3& size) {
  // a pentagon core whose corners are the star's inner vertices, and a triangle on each side
  double r_out = size.x / 2 / std::sin(DegToRad(72));
  double r_in = 0.5 * r_out;  // plumper than a regular star so the points can be gripped
  Polygon core = RegularPolygon(5, r_in, M_PI / 2 + M_PI / 5);
  std::vector<Polygon> pieces = {core};
  for (int k = 0; k < 5; ++k) {
    double a = M_PI / 2 + 2 * M_PI * k / 5;
    Vec2 tip{r_out * std::cos(a), r_out * std::sin(a)};
    pieces.push_back(CounterClockwise({core[(k + 4) % 5], core[k], tip}));
  }
  return Extruded(pieces, size.z, Origin::kAsBuilt);
}

Shape BuildLBlock(const Vec3& size) {
  double hx = size.x / 2, hy = size.y / 2;
  double arm = 0.375 * size.x;
  return Extruded({Rect(-hx, -hy, -hx + arm, hy), Rect(-hx + arm, -hy, hx, -hy + arm)}, size.z,
                  Origin::kBoxCentre);
}

Shape BuildRing(const Vec3& size) {
  // the hole is half the outer diameter
  Annulus ring{size.x / 4, size.x / 2};
  return Assemble(AnnulusWall({0, 0}, ring, 0, ring, size.z, 0, 2 * M_PI, kRingSectors),
                  Origin::kAsBuilt);
}

Shape BuildRound(const Vec3& size) {
  return Extruded({RegularPolygon(kCircleSides, size.x / 2)}, size.z, Origin::kAsBuilt);
}

}  // namespace i2a::assets
