#include "i2a/assets/catalogue.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <opencv2/imgproc.hpp>

#include "i2a/assets/shapes.h"
#include "i2a/core/error.h"

namespace i2a::assets {
namespace {

constexpr double kLetterHeight = 0.033;
constexpr double kFlatHeight = 0.03;
constexpr double kZoneHeight = 0.01;   // frame and square: flat, but thick enough to see
constexpr double kPropHeight = 0.002;  // sweeping props: a painted strip
constexpr double kAnyAngle = 0;
constexpr double kNoSymmetry = 2 * M_PI;

// one row of the catalogue: what VIMA says about a kind, and how its shape is built
struct Entry {
  const char* name;
  Role role;
  Profile profile;
  BaseType base_type;
  double symmetry;
  Vec3 size;
  Shape (*build)(const Vec3& size);
};

std::vector<Entry> Entries() {
  using R = Role;
  using P = Profile;
  using B = BaseType;
  const double sin72 = std::sin(DegToRad(72)), cos36 = std::cos(DegToRad(36));
  const double triangle = 0.096, pentagon = 0.10, star = 0.105;
  // one kind per row, kept as a table
  // clang-format off
  return {
      {"letter A", R::kDragged, P::kNone, B::kNone, kNoSymmetry, {0.10, 0.10, kLetterHeight},
       BuildLetterA},
      {"letter E", R::kDragged, P::kNone, B::kNone, kNoSymmetry, {0.075, 0.10, kLetterHeight},
       BuildLetterE},
      {"letter G", R::kDragged, P::kNone, B::kNone, kNoSymmetry, {0.10, 0.10, kLetterHeight},
       BuildLetterG},
      {"letter M", R::kDragged, P::kNone, B::kNone, kNoSymmetry, {0.10, 0.10, kLetterHeight},
       BuildLetterM},
      {"letter R", R::kDragged, P::kNone, B::kNone, kNoSymmetry, {0.085, 0.10, kLetterHeight},
       BuildLetterR},
      {"letter T", R::kDragged, P::kNone, B::kNone, kNoSymmetry, {0.09, 0.10, kLetterHeight},
       BuildLetterT},
      {"letter V", R::kDragged, P::kNone, B::kNone, kNoSymmetry, {0.09, 0.10, kLetterHeight},
       BuildLetterV},
      // VIMA gives both blocks a symmetry of pi/4 although a square repeats every pi/2; kept so
      // that rotation checks judge as the original does
      {"block", R::kDragged, P::kSquareLike, B::kNone, M_PI / 4, {0.07, 0.07, 0.07}, BuildBlock},
      {"shorter block", R::kDragged, P::kSquareLike, B::kNone, M_PI / 4, {0.07, 0.07, 0.03},
       BuildBlock},
      // VIMA leaves the small block's symmetry open; a square repeats every pi/2
      {"small block", R::kDragged, P::kNone, B::kNone, M_PI / 2, {0.03, 0.03, 0.03}, BuildBlock},
      {"cross", R::kDragged, P::kNone, B::kNone, M_PI, {0.096, 0.096, kFlatHeight}, BuildCross},
      {"diamond", R::kDragged, P::kNone, B::kNone, M_PI, {0.12, 0.096, kFlatHeight},
       BuildDiamond},
      {"triangle", R::kDragged, P::kNone, B::kNone, 2 * M_PI / 3,
       {triangle, triangle * std::sqrt(3.0) / 2, kFlatHeight}, BuildTriangle},
      {"flower", R::kDragged, P::kNone, B::kNone, M_PI / 2, {0.108, 0.108, kFlatHeight},
       BuildFlower},
      {"heart", R::kDragged, P::kNone, B::kNone, kNoSymmetry, {0.10, 0.10, kFlatHeight},
       BuildHeart},
      {"hexagon", R::kDragged, P::kNone, B::kNone, M_PI / 3,
       {0.10, 0.10 * std::sqrt(3.0) / 2, kFlatHeight}, BuildHexagon},
      {"pentagon", R::kDragged, P::kNone, B::kNone, 2 * M_PI / 5,
       {pentagon, pentagon / 2 / sin72 * (1 + cos36), kFlatHeight}, BuildPentagon},
      {"star", R::kDragged, P::kNone, B::kNone, 2 * M_PI / 5,
       {star, star / 2 / sin72 * (1 + cos36), kFlatHeight}, BuildStar},
      {"L-shaped block", R::kDragged, P::kNone, B::kNone, kNoSymmetry,
       {0.096, 0.096, kFlatHeight}, BuildLBlock},
      {"ring", R::kDragged, P::kCircleLike, B::kNone, kAnyAngle, {0.096, 0.096, kFlatHeight},
       BuildRing},
      {"round", R::kDragged, P::kCircleLike, B::kNone, kAnyAngle, {0.096, 0.096, kFlatHeight},
       BuildRound},
      // bases never turn; their symmetry is the geometric one (VIMA's 0 for bowl and pan)
      {"bowl", R::kBase, P::kCircleLike, B::kHolder, kAnyAngle, {0.20, 0.20, 0.07}, BuildBowl},
      {"frame", R::kBase, P::kSquareLike, B::kZone, M_PI / 2, {0.18, 0.18, kZoneHeight},
       BuildFrame},
      {"square", R::kBase, P::kSquareLike, B::kZone, M_PI / 2, {0.20, 0.20, kZoneHeight},
       BuildSquare},
      {"container", R::kBase, P::kSquareLike, B::kHolder, M_PI / 2, {0.16, 0.16, 0.05},
       BuildContainer},
      {"pallet", R::kBase, P::kSquareLike, B::kZone, M_PI, {0.21, 0.175, 0.026}, BuildPallet},
      {"pan", R::kBase, P::kCircleLike, B::kHolder, kAnyAngle, {0.29, 0.17, 0.04}, BuildPan},
      // VIMA's three-sided rectangle: strip centre lines 0.2 apart, strips 0.04 wide
      {"three-sided rectangle", R::kProp, P::kNone, B::kNone, kNoSymmetry,
       {0.24, 0.22, kPropHeight}, BuildThreeSidedRectangle},
      {"line", R::kProp, P::kNone, B::kNone, M_PI, {0.25, 0.04, kPropHeight}, BuildLine},
  };
  // clang-format on
}

// the projection of every part onto the footprint plane
std::vector<Polygon> Outline(const Shape& shape) {
  std::vector<Polygon> outline;
  for (const Part& part : shape.parts) {
    std::vector<Vec2> points;
    for (const Vec3& v : part.mesh.vertices) points.push_back({v.x, v.y});
    outline.push_back(ConvexHull(std::move(points)));
  }
  return outline;
}

// the top of a convex part above (x, y): the lowest of its upward-facing planes there, if the
// vertical line through (x, y) meets the part at all
std::optional<double> PartTopAt(const ConvexMesh& mesh, double x, double y) {
  constexpr double kTol = 1e-9;
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  for (const auto& t : mesh.triangles) {
    const Vec3 &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    Vec3 u = b - a, v = c - a;
    Vec3 n{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
    double len = n.Norm();
    if (len == 0) continue;
    n = n * (1 / len);
    // inside means n . p <= n . a; on the vertical line that bounds z
    double rhs = n.x * a.x + n.y * a.y + n.z * a.z - n.x * x - n.y * y;
    if (n.z > kTol) {
      upper = std::min(upper, rhs / n.z);
    } else if (n.z < -kTol) {
      lower = std::max(lower, rhs / n.z);
    } else if (rhs < -kTol) {
      return std::nullopt;
    }
  }
  if (lower > upper + kTol) return std::nullopt;
  return upper;
}

std::optional<double> NominalTopAt(const ObjectKind& kind, double x, double y) {
  std::optional<double> top;
  for (size_t i = 0; i < kind.outline.size(); ++i) {
    if (!ContainsConvex(kind.outline[i], {x, y}, 1e-9)) continue;
    std::optional<double> z = PartTopAt(kind.shape.parts[i].mesh, x, y);
    if (z && (!top || *z > *top)) top = z;
  }
  return top;
}

// the footprint as a fine mask, to find a grasp point
struct Raster {
  static constexpr double kStep = 0.0005;  // metres per cell
  static constexpr int kPad = 2;           // empty cells around the footprint
  Vec2 origin;                             // the corner of cell (0, 0)
  cv::Mat mask;                            // CV_8UC1, 255 on material

  Vec2 CellCentre(int col, int row) const {
    return {origin.x + (col + 0.5) * kStep, origin.y + (row + 0.5) * kStep};
  }
};

Raster Rasterise(const ObjectKind& kind) {
  constexpr int kShift = 8;  // sub-cell precision of cv::fillConvexPoly
  Raster r;
  r.origin = {kind.footprint_min.x - Raster::kPad * Raster::kStep,
              kind.footprint_min.y - Raster::kPad * Raster::kStep};
  int cols = static_cast<int>(std::ceil((kind.footprint_max.x - r.origin.x) / Raster::kStep)) +
             Raster::kPad;
  int rows = static_cast<int>(std::ceil((kind.footprint_max.y - r.origin.y) / Raster::kStep)) +
             Raster::kPad;
  r.mask = cv::Mat::zeros(rows, cols, CV_8UC1);
  for (const Polygon& polygon : kind.outline) {
    std::vector<cv::Point> points;
    for (const Vec2& v : polygon) {
      // cell (c, r) spans [c, c + 1) so its centre sits at c + 0.5 in cell units
      double cx = (v.x - r.origin.x) / Raster::kStep - 0.5;
      double cy = (v.y - r.origin.y) / Raster::kStep - 0.5;
      points.emplace_back(static_cast<int>(std::lround(cx * (1 << kShift))),
                          static_cast<int>(std::lround(cy * (1 << kShift))));
    }
    cv::fillConvexPoly(r.mask, points, cv::Scalar(255), cv::LINE_8, kShift);
  }
  return r;
}

// the material point nearest the footprint's centroid among those at least a suction cup's
// radius from every edge (or most of the way to the widest point, for thin strokes)
Vec3 FindGraspPoint(const ObjectKind& kind) {
  constexpr double kCupClearance = 0.008;
  Raster r = Rasterise(kind);
  cv::Moments m = cv::moments(r.mask, true);
  Vec2 centroid = r.CellCentre(0, 0) + Vec2{m.m10 / m.m00, m.m01 / m.m00} * Raster::kStep;
  cv::Mat clearance;
  cv::distanceTransform(r.mask, clearance, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  double widest = 0;
  cv::minMaxLoc(clearance, nullptr, &widest);
  double needed = std::min(kCupClearance / Raster::kStep, 0.75 * widest);
  double best = std::numeric_limits<double>::infinity();
  Vec2 chosen;
  for (int row = 0; row < r.mask.rows; ++row) {
    for (int col = 0; col < r.mask.cols; ++col) {
      if (clearance.at<float>(row, col) < needed) continue;
      Vec2 p = r.CellCentre(col, row);
      double d = std::hypot(p.x - centroid.x, p.y - centroid.y);
      if (d < best) {
        best = d;
        chosen = p;
      }
    }
  }
  std::optional<double> z = NominalTopAt(kind, chosen.x, chosen.y);
  if (!z) throw Error("no top surface under the grasp point of " + kind.name);
  return {chosen.x, chosen.y, *z};
}

ObjectKind MakeKind(const Entry& e) {
  ObjectKind k;
  k.name = e.name;
  k.role = e.role;
  k.profile = e.profile;
  k.base_type = e.base_type;
  k.collides = e.role != Role::kProp;
  k.symmetry = e.symmetry;
  k.size = e.size;
  k.shape = e.build(e.size);
  k.outline = Outline(k.shape);
  constexpr double kInf = std::numeric_limits<double>::infinity();
  k.footprint_min = {kInf, kInf};
  k.footprint_max = {-kInf, -kInf};
  for (const Polygon& polygon : k.outline) {
    for (const Vec2& v : polygon) {
      k.footprint_min = {std::min(k.footprint_min.x, v.x), std::min(k.footprint_min.y, v.y)};
      k.footprint_max = {std::max(k.footprint_max.x, v.x), std::max(k.footprint_max.y, v.y)};
      k.radius = std::max(k.radius, std::hypot(v.x, v.y));
    }
  }
  k.grasp_point = FindGraspPoint(k);
  return k;
}

struct Catalogue {
  std::vector<ObjectKind> kinds;
  std::vector<std::string> names;
  std::map<std::string, size_t, std::less<>> index;
};

const Catalogue& Get() {
  static const Catalogue* catalogue = [] {
    auto* c = new Catalogue;
    for (const Entry& e : Entries()) {
      c->index[e.name] = c->kinds.size();
      c->names.push_back(e.name);
      c->kinds.push_back(MakeKind(e));
    }
    return c;
  }();
  return *catalogue;
}

void CheckScale(double scale) {
  if (!(scale > 0) || !std::isfinite(scale)) {
    throw InputError("object scale must be a positive number, got " + std::to_string(scale));
  }
}

}  // namespace

const std::vector<ObjectKind>& Kinds() { return Get().kinds; }

const std::vector<std::string>& KindNames() { return Get().names; }

const ObjectKind& FindKind(std::string_view name) {
  const Catalogue& c = Get();
  auto it = c.index.find(name);
  if (it != c.index.end()) return c.kinds[it->second];
  std::string known;
  for (const std::string& n : c.names) known += (known.empty() ? "" : ", ") + n;
  throw InputError("unknown object kind '" + std::string(name) + "'; known kinds: " + known);
}

Shape KindShape(const ObjectKind& kind, double scale) {
  CheckScale(scale);
  return scale == 1.0 ? kind.shape : Scaled(kind.shape, scale);
}

Shape KindShapeOfSize(const ObjectKind& kind, const Vec3& size) {
  if (!(size.x > 0 && size.y > 0 && size.z > 0)) {
    throw InputError("the size of a " + kind.name + " must be positive");
  }
  for (const Entry& e : Entries()) {
    if (e.name == kind.name) return e.build(size);
  }
  throw InputError("unknown object kind '" + kind.name + "'");
}

std::vector<Polygon> KindOutline(const ObjectKind& kind, double scale) {
  CheckScale(scale);
  std::vector<Polygon> out;
  for (const Polygon& p : kind.outline) out.push_back(Transformed(p, 0, scale));
  return out;
}

bool IsOnMaterial(const ObjectKind& kind, double scale, double x, double y) {
  CheckScale(scale);
  for (const Polygon& p : kind.outline) {
    if (ContainsConvex(p, {x / scale, y / scale})) return true;
  }
  return false;
}

std::optional<double> TopSurfaceHeight(const ObjectKind& kind, double scale, double x, double y) {
  CheckScale(scale);
  std::optional<double> z = NominalTopAt(kind, x / scale, y / scale);
  if (z) *z *= scale;
  return z;
}

Vec3 GraspPointLocal(const ObjectKind& kind, double scale) {
  CheckScale(scale);
  return kind.grasp_point * scale;
}

Vec3 ToWorld(const Pose& pose, const Vec3& local) {
  return pose.position + pose.orientation.Rotate(local);
}

Vec3 GraspPoint(const ObjectKind& kind, const Pose& pose, double scale) {
  return ToWorld(pose, GraspPointLocal(kind, scale));
}

}  // namespace i2a::assets
