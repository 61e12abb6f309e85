#include "i2a/assets/shape_parts.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "i2a/core/error.h"

namespace i2a::assets {
namespace {

constexpr double kDegenerate = 1e-9;  // metres; shorter edges are treated as points

// appends the vertices of one planar face and fans triangles over them (the face is convex and
// its vertices run counter-clockwise seen from outside)
void AddFace(ConvexMesh& mesh, const std::vector<Vec3>& face) {
  int base = static_cast<int>(mesh.vertices.size());
  for (const Vec3& v : face) mesh.vertices.push_back(v);
  for (int i = 1; i + 1 < static_cast<int>(face.size()); ++i) {
    mesh.triangles.push_back({base, base + i, base + i + 1});
  }
}

bool SamePoint(Vec2 a, Vec2 b) { return std::hypot(a.x - b.x, a.y - b.y) < kDegenerate; }

// a top raised above an overlapping one sits this much above it (metres)
constexpr double kTopStep = 1e-5;
// tops this close above one another count as one level (far more than the steps of any shape)
constexpr double kLevelRange = 1e-3;
// footprints overlap when they share more than this area (square metres)
constexpr double kOverlapArea = 1e-9;

// a part's top: its height and the footprint of its highest vertices
struct Top {
  double z = -std::numeric_limits<double>::infinity();
  Polygon footprint;
};

Top TopOf(const Part& part) {
  Top top;
  for (const Vec3& v : part.mesh.vertices) top.z = std::max(top.z, v.z);
  std::vector<Vec2> points;
  for (const Vec3& v : part.mesh.vertices) {
    if (v.z > top.z - kDegenerate) points.push_back({v.x, v.y});
  }
  top.footprint = ConvexHull(points);
  return top;
}

bool Overlap(const Top& a, const Top& b) {
  if (a.footprint.size() < 3 || b.footprint.size() < 3) return false;
  return SignedArea(ClipConvex(a.footprint, b.footprint)) > kOverlapArea;
}

// Where two parts overlap (a letter's strokes at a joint, a flower's petals over its heart)
// their tops would be coplanar, and the renderer's additive light pass lit both, so the overlap
// showed up to ~18% brighter. Each top that overlaps an earlier one at its height is raised a
// step above it: exactly one top is then in front (the depth buffer resolves ~1 um at the
// cameras' range), and 0.01 mm a step is far below anything physics or a pixel can see. Parts
// that only touch keep their heights.
void StaggerTops(std::vector<Part>& parts) {
  std::vector<Top> tops;
  for (Part& part : parts) {
    Top top = TopOf(part);
    double raised = top.z;
    for (const Top& earlier : tops) {
      // an earlier top at this height, or already raised a few steps above it
      bool level = earlier.z > top.z - kDegenerate && earlier.z < top.z + kLevelRange;
      if (level && Overlap(top, earlier)) raised = std::max(raised, earlier.z + kTopStep);
    }
    for (Vec3& v : part.mesh.vertices) {
      if (v.z > top.z - kDegenerate) v.z = raised;
    }
    top.z = raised;
    tops.push_back(std::move(top));
  }
}

}  // namespace

Part Loft(const Polygon& bottom_in, double z0, const Polygon& top_in, double z1) {
  if (bottom_in.size() != top_in.size() || bottom_in.size() < 3 || z1 <= z0) {
    throw Error("Loft needs two polygons of the same size (at least 3) and z1 > z0");
  }
  // orient both by the bottom so that vertex i still matches vertex i
  Polygon bottom = bottom_in, top = top_in;
  if (SignedArea(bottom) < 0) {
    std::reverse(bottom.begin(), bottom.end());
    std::reverse(top.begin(), top.end());
  }
  Part part;
  part.type = Part::Type::kMesh;
  ConvexMesh& mesh = part.mesh;
  size_t n = bottom.size();
  // bottom face seen from below: the reverse order
  std::vector<Vec3> face;
  for (size_t i = n; i-- > 0;) face.push_back({bottom[i].x, bottom[i].y, z0});
  AddFace(mesh, face);
  face.clear();
  for (const Vec2& v : top) face.push_back({v.x, v.y, z1});
  AddFace(mesh, face);
  // side faces: bottom edge i -> j, then back along the top edge; an edge shrunk to a point on
  // one side leaves a triangle
  for (size_t i = 0; i < n; ++i) {
    size_t j = (i + 1) % n;
    face.clear();
    face.push_back({bottom[i].x, bottom[i].y, z0});
    if (!SamePoint(bottom[i], bottom[j])) face.push_back({bottom[j].x, bottom[j].y, z0});
    face.push_back({top[j].x, top[j].y, z1});
    if (!SamePoint(top[i], top[j])) face.push_back({top[i].x, top[i].y, z1});
    if (face.size() >= 3) AddFace(mesh, face);
  }
  mesh.uv.assign(mesh.vertices.size(), {0, 0});
  return part;
}

Part Prism(const Polygon& section, double z0, double z1) { return Loft(section, z0, section, z1); }

std::vector<Part> Prisms(const std::vector<Polygon>& sections, double z0, double z1) {
  std::vector<Part> parts;
  for (const Polygon& s : sections) parts.push_back(Prism(s, z0, z1));
  return parts;
}

std::vector<Part> AnnulusWall(Vec2 centre, Annulus bottom, double z0, Annulus top, double z1,
                              double a0, double a1, int n) {
  std::vector<Polygon> low = AnnulusSectors(centre, bottom.r_in, bottom.r_out, a0, a1, n);
  std::vector<Polygon> high = AnnulusSectors(centre, top.r_in, top.r_out, a0, a1, n);
  std::vector<Part> parts;
  for (int i = 0; i < n; ++i) parts.push_back(Loft(low[i], z0, high[i], z1));
  return parts;
}

std::vector<Polygon> RectOutline(double sx, double sy, double w, int sides) {
  double hx = sx / 2, hy = sy / 2;
  // the strips along x span the full width; the strips along y fit between them
  std::vector<Polygon> strips = {Rect(-hx, -hy, hx, -hy + w)};
  double y_end = hy;
  if (sides == 4) {
    strips.push_back(Rect(-hx, hy - w, hx, hy));
    y_end = hy - w;
  }
  strips.push_back(Rect(-hx, -hy + w, -hx + w, y_end));
  strips.push_back(Rect(hx - w, -hy + w, hx, y_end));
  return strips;
}

Shape Assemble(std::vector<Part> parts, Origin origin) {
  StaggerTops(parts);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  Vec3 lo{kInf, kInf, kInf}, hi{-kInf, -kInf, -kInf};
  for (const Part& p : parts) {
    for (const Vec3& v : p.mesh.vertices) {
      lo = {std::min(lo.x, v.x), std::min(lo.y, v.y), std::min(lo.z, v.z)};
      hi = {std::max(hi.x, v.x), std::max(hi.y, v.y), std::max(hi.z, v.z)};
    }
  }
  Vec3 shift{0, 0, -lo.z};
  if (origin == Origin::kBoxCentre) shift = {-(lo.x + hi.x) / 2, -(lo.y + hi.y) / 2, -lo.z};
  Shape shape;
  for (Part& p : parts) {
    for (size_t i = 0; i < p.mesh.vertices.size(); ++i) {
      const Vec3& v = p.mesh.vertices[i];
      // top-down planar mapping over the footprint, the same for every part
      p.mesh.uv[i] = {(v.x - lo.x) / (hi.x - lo.x), (v.y - lo.y) / (hi.y - lo.y)};
      p.mesh.vertices[i] = v + shift;
    }
    shape.parts.push_back(std::move(p));
  }
  shape.size = hi - lo;
  return shape;
}

}  // namespace i2a::assets
