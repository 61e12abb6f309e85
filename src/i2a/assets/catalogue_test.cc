#include "i2a/assets/catalogue.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <opencv2/imgproc.hpp>
#include <string>

#include "i2a/core/error.h"
#include "i2a/core/image.h"

namespace i2a::assets {
namespace {

using ::testing::HasSubstr;

const std::vector<std::string> kLetters = {"letter A", "letter E", "letter G", "letter M",
                                           "letter R", "letter T", "letter V"};

Vec3 CrossProduct(const Vec3& u, const Vec3& v) {
  return {u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
}
double Dot(const Vec3& u, const Vec3& v) { return u.x * v.x + u.y * v.y + u.z * v.z; }

Vec3 MeanVertex(const ConvexMesh& mesh) {
  Vec3 sum;
  for (const Vec3& v : mesh.vertices) sum = sum + v;
  return sum * (1.0 / mesh.vertices.size());
}

// whether p is inside the convex part (on the inner side of every face plane)
bool InsidePart(const Part& part, const Vec3& p) {
  const ConvexMesh& m = part.mesh;
  for (const auto& t : m.triangles) {
    Vec3 a = m.vertices[t[0]];
    Vec3 n = CrossProduct(m.vertices[t[1]] - a, m.vertices[t[2]] - a);
    if (Dot(n, p - a) > 0) return false;
  }
  return true;
}

bool InsideShape(const Shape& shape, const Vec3& p) {
  for (const Part& part : shape.parts) {
    if (InsidePart(part, p)) return true;
  }
  return false;
}

// the outline turned by `yaw`, filled into a mask of `px` pixels per metre centred on the origin
Mask RasteriseOutline(const ObjectKind& kind, double yaw, double px = 2000) {
  constexpr int kShift = 8;
  int half = static_cast<int>(std::ceil(kind.radius * px)) + 4;
  Mask mask = cv::Mat::zeros(2 * half, 2 * half, CV_8UC1);
  for (const Polygon& polygon : kind.outline) {
    std::vector<cv::Point> points;
    for (const Vec2& v : Transformed(polygon, yaw)) {
      points.emplace_back(static_cast<int>(std::lround((half + v.x * px) * (1 << kShift))),
                          static_cast<int>(std::lround((half - v.y * px) * (1 << kShift))));
    }
    cv::fillConvexPoly(mask, points, cv::Scalar(255), cv::LINE_8, kShift);
  }
  return mask;
}

double SelfIoU(const ObjectKind& kind, double yaw) {
  return MaskIoU(RasteriseOutline(kind, 0), RasteriseOutline(kind, yaw));
}

TEST(Polygon, ClipConvexKeepsTheOverlap) {
  Polygon a = Rect(0, 0, 2, 2), b = Rect(1, 1, 3, 4);
  EXPECT_NEAR(SignedArea(ClipConvex(a, b)), 1.0, 1e-12);
  EXPECT_NEAR(SignedArea(ClipConvex(b, a)), 1.0, 1e-12);
  // a diamond inside a square, corners cut off by it
  Polygon diamond = {{1, -0.5}, {2.5, 1}, {1, 2.5}, {-0.5, 1}};
  EXPECT_NEAR(SignedArea(ClipConvex(diamond, a)), 4.5 - 4 * 0.25, 1e-12);
  EXPECT_TRUE(ClipConvex(a, Rect(5, 5, 6, 6)).empty());
}

TEST(Catalogue, ListsEveryVimaKindByItsName) {
  EXPECT_THAT(
      KindNames(),
      ::testing::ElementsAre("letter A", "letter E", "letter G", "letter M", "letter R", "letter T",
                             "letter V", "block", "shorter block", "small block", "cross",
                             "diamond", "triangle", "flower", "heart", "hexagon", "pentagon",
                             "star", "L-shaped block", "ring", "round", "bowl", "frame", "square",
                             "container", "pallet", "pan", "three-sided rectangle", "line"));
  ASSERT_EQ(Kinds().size(), KindNames().size());
  for (size_t i = 0; i < Kinds().size(); ++i) EXPECT_EQ(Kinds()[i].name, KindNames()[i]);
  EXPECT_EQ(&FindKind("letter R"), &Kinds()[4]);
}

TEST(Catalogue, UnknownNameIsAnInputErrorListingTheKnownOnes) {
  try {
    FindKind("letter Q");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("'letter Q'"));
    EXPECT_THAT(e.what(), HasSubstr("letter A, letter E"));
    EXPECT_THAT(e.what(), HasSubstr("three-sided rectangle, line"));
  }
}

TEST(Catalogue, FactsFollowVima) {
  struct Facts {
    Role role;
    Profile profile;
    BaseType base;
    double symmetry;
  };
  const double two_pi = 2 * M_PI;
  const std::map<std::string, Facts> expected = {
      {"letter A", {Role::kDragged, Profile::kNone, BaseType::kNone, two_pi}},
      {"letter E", {Role::kDragged, Profile::kNone, BaseType::kNone, two_pi}},
      {"letter G", {Role::kDragged, Profile::kNone, BaseType::kNone, two_pi}},
      {"letter M", {Role::kDragged, Profile::kNone, BaseType::kNone, two_pi}},
      {"letter R", {Role::kDragged, Profile::kNone, BaseType::kNone, two_pi}},
      {"letter T", {Role::kDragged, Profile::kNone, BaseType::kNone, two_pi}},
      {"letter V", {Role::kDragged, Profile::kNone, BaseType::kNone, two_pi}},
      {"block", {Role::kDragged, Profile::kSquareLike, BaseType::kNone, M_PI / 4}},
      {"shorter block", {Role::kDragged, Profile::kSquareLike, BaseType::kNone, M_PI / 4}},
      {"small block", {Role::kDragged, Profile::kNone, BaseType::kNone, M_PI / 2}},
      {"cross", {Role::kDragged, Profile::kNone, BaseType::kNone, M_PI}},
      {"diamond", {Role::kDragged, Profile::kNone, BaseType::kNone, M_PI}},
      {"triangle", {Role::kDragged, Profile::kNone, BaseType::kNone, two_pi / 3}},
      {"flower", {Role::kDragged, Profile::kNone, BaseType::kNone, M_PI / 2}},
      {"heart", {Role::kDragged, Profile::kNone, BaseType::kNone, two_pi}},
      {"hexagon", {Role::kDragged, Profile::kNone, BaseType::kNone, M_PI / 3}},
      {"pentagon", {Role::kDragged, Profile::kNone, BaseType::kNone, two_pi / 5}},
      {"star", {Role::kDragged, Profile::kNone, BaseType::kNone, two_pi / 5}},
      {"L-shaped block", {Role::kDragged, Profile::kNone, BaseType::kNone, two_pi}},
      {"ring", {Role::kDragged, Profile::kCircleLike, BaseType::kNone, 0}},
      {"round", {Role::kDragged, Profile::kCircleLike, BaseType::kNone, 0}},
      {"bowl", {Role::kBase, Profile::kCircleLike, BaseType::kHolder, 0}},
      {"frame", {Role::kBase, Profile::kSquareLike, BaseType::kZone, M_PI / 2}},
      {"square", {Role::kBase, Profile::kSquareLike, BaseType::kZone, M_PI / 2}},
      {"container", {Role::kBase, Profile::kSquareLike, BaseType::kHolder, M_PI / 2}},
      {"pallet", {Role::kBase, Profile::kSquareLike, BaseType::kZone, M_PI}},
      {"pan", {Role::kBase, Profile::kCircleLike, BaseType::kHolder, 0}},
      {"three-sided rectangle", {Role::kProp, Profile::kNone, BaseType::kNone, two_pi}},
      {"line", {Role::kProp, Profile::kNone, BaseType::kNone, M_PI}},
  };
  ASSERT_EQ(expected.size(), Kinds().size());
  for (const ObjectKind& k : Kinds()) {
    SCOPED_TRACE(k.name);
    const Facts& f = expected.at(k.name);
    EXPECT_EQ(k.role, f.role);
    EXPECT_EQ(k.profile, f.profile);
    EXPECT_EQ(k.base_type, f.base);
    EXPECT_NEAR(k.symmetry, f.symmetry, 1e-12);
    EXPECT_EQ(k.collides, k.role != Role::kProp);
  }
}

TEST(Catalogue, DeclaredSizesMatchVima) {
  const std::map<std::string, Vec3> expected = {
      {"block", {0.07, 0.07, 0.07}},       {"shorter block", {0.07, 0.07, 0.03}},
      {"small block", {0.03, 0.03, 0.03}}, {"cross", {0.096, 0.096, 0.03}},
      {"diamond", {0.12, 0.096, 0.03}},    {"flower", {0.108, 0.108, 0.03}},
      {"heart", {0.10, 0.10, 0.03}},       {"L-shaped block", {0.096, 0.096, 0.03}},
      {"ring", {0.096, 0.096, 0.03}},      {"round", {0.096, 0.096, 0.03}},
      {"bowl", {0.20, 0.20, 0.07}},        {"frame", {0.18, 0.18, 0.01}},
      {"square", {0.20, 0.20, 0.01}},      {"container", {0.16, 0.16, 0.05}},
      {"pallet", {0.21, 0.175, 0.026}},    {"pan", {0.29, 0.17, 0.04}},
      {"line", {0.25, 0.04, 0.002}},
  };
  for (const auto& [name, size] : expected) {
    SCOPED_TRACE(name);
    const ObjectKind& k = FindKind(name);
    EXPECT_NEAR(k.size.x, size.x, 1e-9);
    EXPECT_NEAR(k.size.y, size.y, 1e-9);
    EXPECT_NEAR(k.size.z, size.z, 1e-9);
  }
  EXPECT_NEAR(FindKind("triangle").size.x, 0.096, 1e-9);
  EXPECT_NEAR(FindKind("hexagon").size.x, 0.10, 1e-9);
  EXPECT_NEAR(FindKind("pentagon").size.x, 0.10, 1e-9);
  EXPECT_NEAR(FindKind("star").size.x, 0.105, 1e-9);
  for (const std::string& letter : kLetters) {
    const ObjectKind& k = FindKind(letter);
    EXPECT_NEAR(k.size.z, 0.033, 1e-9) << letter;
    EXPECT_GE(std::min(k.size.x, k.size.y), 0.06) << letter;
    EXPECT_LE(std::max(k.size.x, k.size.y), 0.11) << letter;
  }
}

TEST(Catalogue, EveryPartIsAClosedConvexMeshWoundOutward) {
  for (const ObjectKind& k : Kinds()) {
    for (size_t i = 0; i < k.shape.parts.size(); ++i) {
      SCOPED_TRACE(k.name + " part " + std::to_string(i));
      const Part& part = k.shape.parts[i];
      ASSERT_EQ(part.type, Part::Type::kMesh);
      const ConvexMesh& m = part.mesh;
      ASSERT_GE(m.vertices.size(), 4u);
      ASSERT_EQ(m.uv.size(), m.vertices.size());
      Vec3 centre = MeanVertex(m);
      double volume = 0;
      for (const auto& t : m.triangles) {
        Vec3 a = m.vertices[t[0]], b = m.vertices[t[1]], c = m.vertices[t[2]];
        Vec3 n = CrossProduct(b - a, c - a);
        ASSERT_GT(n.Norm(), 1e-12) << "degenerate triangle";
        n = n * (1 / n.Norm());
        // convex: every vertex on the inner side of the face's plane
        for (const Vec3& v : m.vertices) ASSERT_LE(Dot(n, v - a), 1e-9);
        // outward: the part's inside is behind every face
        ASSERT_LT(Dot(n, centre - a), -1e-6);
        volume += Dot(a - centre, CrossProduct(b - centre, c - centre)) / 6;
      }
      // the faces enclose the part: signed volume equals the hull's, which is positive
      EXPECT_GT(volume, 0);
    }
  }
}

TEST(Catalogue, TextureCoordinatesMapTheFootprintOnce) {
  for (const ObjectKind& k : Kinds()) {
    SCOPED_TRACE(k.name);
    double u_min = 1, u_max = 0, v_min = 1, v_max = 0;
    for (const Part& p : k.shape.parts) {
      for (size_t i = 0; i < p.mesh.vertices.size(); ++i) {
        const Vec3& v = p.mesh.vertices[i];
        double u = p.mesh.uv[i][0], w = p.mesh.uv[i][1];
        EXPECT_NEAR(u, (v.x - k.footprint_min.x) / (k.footprint_max.x - k.footprint_min.x), 1e-9);
        EXPECT_NEAR(w, (v.y - k.footprint_min.y) / (k.footprint_max.y - k.footprint_min.y), 1e-9);
        u_min = std::min(u_min, u), u_max = std::max(u_max, u);
        v_min = std::min(v_min, w), v_max = std::max(v_max, w);
      }
    }
    EXPECT_NEAR(u_min, 0, 1e-9);
    EXPECT_NEAR(u_max, 1, 1e-9);
    EXPECT_NEAR(v_min, 0, 1e-9);
    EXPECT_NEAR(v_max, 1, 1e-9);
  }
}

TEST(Catalogue, BoundingBoxIsTheDeclaredSize) {
  for (const ObjectKind& k : Kinds()) {
    SCOPED_TRACE(k.name);
    EXPECT_NEAR(k.shape.size.x, k.size.x, 0.05 * k.size.x);
    EXPECT_NEAR(k.shape.size.y, k.size.y, 0.05 * k.size.y);
    EXPECT_NEAR(k.shape.size.z, k.size.z, 0.05 * k.size.z);
    EXPECT_NEAR(k.footprint_max.x - k.footprint_min.x, k.shape.size.x, 1e-9);
    EXPECT_NEAR(k.footprint_max.y - k.footprint_min.y, k.shape.size.y, 1e-9);
    double z_min = 1;
    for (const Part& p : k.shape.parts) {
      for (const Vec3& v : p.mesh.vertices) z_min = std::min(z_min, v.z);
    }
    EXPECT_NEAR(z_min, 0, 1e-12);
    EXPECT_EQ(k.outline.size(), k.shape.parts.size());
  }
}

TEST(Catalogue, OriginIsTheFootprintCentre) {
  for (const ObjectKind& k : Kinds()) {
    SCOPED_TRACE(k.name);
    if (k.name == "pan") continue;  // the body's centre, below
    // kinds built around a centre of symmetry may have it off the box centre: a triangle's
    // centroid is a sixth of its height below the box centre
    EXPECT_LT(std::fabs(k.footprint_min.x + k.footprint_max.x) / 2, 0.17 * k.size.x);
    EXPECT_LT(std::fabs(k.footprint_min.y + k.footprint_max.y) / 2, 0.17 * k.size.y);
  }
  const ObjectKind& pan = FindKind("pan");
  EXPECT_NEAR(pan.footprint_min.x, -pan.size.y / 2, 1e-3);
  EXPECT_NEAR(pan.footprint_min.y, -pan.size.y / 2, 1e-3);
  EXPECT_NEAR(pan.footprint_max.x, pan.size.x - pan.size.y / 2, 1e-3);
  EXPECT_GT(pan.radius, pan.size.x / 2);
}

TEST(Catalogue, RingHasAHoleAndIsGraspedOnItsBand) {
  const ObjectKind& ring = FindKind("ring");
  EXPECT_FALSE(IsOnMaterial(ring, 1.0, 0, 0));
  EXPECT_FALSE(IsOnMaterial(ring, 1.0, 0.02, 0.01));
  EXPECT_TRUE(IsOnMaterial(ring, 1.0, 0.036, 0));
  EXPECT_TRUE(IsOnMaterial(ring, 1.0, 0, -0.036));
  EXPECT_FALSE(IsOnMaterial(ring, 1.0, 0.05, 0));
  Vec3 g = GraspPointLocal(ring);
  EXPECT_TRUE(IsOnMaterial(ring, 1.0, g.x, g.y));
  EXPECT_NEAR(g.z, 0.03, 1e-9);
  double r = std::hypot(g.x, g.y);
  EXPECT_GT(r, 0.024 + 0.007);
  EXPECT_LT(r, 0.048 - 0.007);
}

TEST(Catalogue, GraspPointsSitOnTheTopSurfaceNearTheCentre) {
  for (const ObjectKind& k : Kinds()) {
    SCOPED_TRACE(k.name);
    Vec3 g = GraspPointLocal(k);
    ASSERT_TRUE(IsOnMaterial(k, 1.0, g.x, g.y));
    std::optional<double> top = TopSurfaceHeight(k, 1.0, g.x, g.y);
    ASSERT_TRUE(top.has_value());
    EXPECT_NEAR(g.z, *top, 1e-9);
    if (k.role == Role::kDragged) {
      EXPECT_LE(std::hypot(g.x, g.y), 0.7 * k.radius);
    }
    // a suction cup a few millimetres wide fits around the point
    for (double a = 0; a < 2 * M_PI; a += M_PI / 4) {
      EXPECT_TRUE(IsOnMaterial(k, 1.0, g.x + 0.005 * std::cos(a), g.y + 0.005 * std::sin(a)));
    }
  }
  // the tops of overlapping strokes are raised 0.01 mm a step (shape_parts.cc)
  for (const std::string& name : kLetters) {
    Vec3 g = GraspPointLocal(FindKind(name));
    EXPECT_NEAR(g.z, 0.033, 1e-4) << name;
  }
}

TEST(Catalogue, LettersHaveGapsBetweenTheirStrokes) {
  // points in the letters' counters and notches, in the bounding-box-centred frame
  struct Gap {
    std::string letter;
    double x, y;
  };
  for (const Gap& gap : std::vector<Gap>{{"letter A", 0, -0.04},    // between the legs
                                         {"letter A", 0, 0.005},    // the hole
                                         {"letter E", 0.01, 0.02},  // between the arms
                                         {"letter E", 0.01, -0.02},
                                         {"letter G", 0, 0},         // the counter
                                         {"letter G", 0.035, 0.03},  // the mouth
                                         {"letter M", 0, 0.045},     // the V notch
                                         {"letter M", -0.01, -0.04},
                                         {"letter R", -0.005, 0.02},  // the bowl's hole
                                         {"letter R", 0.0, -0.04},    // under the bowl
                                         {"letter T", -0.03, 0},
                                         {"letter V", 0, 0.04}}) {
    EXPECT_FALSE(IsOnMaterial(FindKind(gap.letter), 1.0, gap.x, gap.y))
        << gap.letter << " at " << gap.x << ", " << gap.y;
  }
}

TEST(Catalogue, SymmetricKindsLookTheSameAfterTheirSymmetryTurn) {
  for (const ObjectKind& k : Kinds()) {
    SCOPED_TRACE(k.name);
    // VIMA gives the pan a symmetry of 0 despite its handle; bases are never turned
    if (k.name == "pan") continue;
    if (k.symmetry == 0) {
      for (double a : {0.3, 1.0, 2.2}) EXPECT_GT(SelfIoU(k, a), 0.95);
    } else if (k.symmetry < 2 * M_PI) {
      // the blocks' pi/4 is VIMA's quirk; their outline repeats every pi/2
      bool quirk = k.name == "block" || k.name == "shorter block";
      EXPECT_GT(SelfIoU(k, quirk ? M_PI / 2 : k.symmetry), 0.95);
    }
  }
}

TEST(Catalogue, AsymmetricKindsChangeUnderAQuarterTurn) {
  for (const ObjectKind& k : Kinds()) {
    if (k.symmetry < 2 * M_PI || k.role != Role::kDragged) continue;
    SCOPED_TRACE(k.name);
    for (double a : {M_PI / 2, M_PI, 3 * M_PI / 2}) EXPECT_LT(SelfIoU(k, a), 0.95);
  }
}

TEST(Catalogue, VesselsHaveACavityAboveTheirFloor) {
  for (const char* name : {"bowl", "container", "pan"}) {
    SCOPED_TRACE(name);
    const ObjectKind& k = FindKind(name);
    EXPECT_EQ(k.base_type, BaseType::kHolder);
    EXPECT_FALSE(InsideShape(k.shape, {0, 0, k.size.z / 2}));
    EXPECT_FALSE(InsideShape(k.shape, {0.03, -0.02, k.size.z * 0.8}));
    EXPECT_TRUE(InsideShape(k.shape, {0, 0, 0.002}));
    // walls rise around the cavity on every side: a ray out from the centre near the rim's
    // height meets one
    for (double a = 0.1; a < 2 * M_PI; a += M_PI / 6) {
      bool wall = false;
      for (double r = 0; r < k.radius && !wall; r += 0.0005) {
        wall = InsideShape(k.shape, {r * std::cos(a), r * std::sin(a), k.size.z - 0.003});
      }
      EXPECT_TRUE(wall) << "no wall at angle " << a;
    }
    // grasped on the floor, the point a ray from above hits
    Vec3 g = GraspPointLocal(k);
    EXPECT_LT(g.z, 0.01);
    EXPECT_LT(std::hypot(g.x, g.y), 0.03);
  }
}

TEST(Catalogue, ZonesAreFlat) {
  for (const char* name : {"frame", "square", "pallet"}) {
    const ObjectKind& k = FindKind(name);
    EXPECT_EQ(k.base_type, BaseType::kZone) << name;
    EXPECT_LE(k.size.z, 0.03) << name;
  }
  // objects go inside the outline zones, onto the pallet's deck
  EXPECT_FALSE(IsOnMaterial(FindKind("frame"), 1.0, 0, 0));
  EXPECT_FALSE(IsOnMaterial(FindKind("square"), 1.0, 0, 0));
  EXPECT_NEAR(*TopSurfaceHeight(FindKind("pallet"), 1.0, 0.05, 0.0), 0.026, 1e-9);
}

TEST(Catalogue, PanHandleSticksOutAlongPlusX) {
  const ObjectKind& pan = FindKind("pan");
  double tip = pan.footprint_max.x;
  EXPECT_TRUE(IsOnMaterial(pan, 1.0, tip - 0.01, 0));
  EXPECT_FALSE(IsOnMaterial(pan, 1.0, tip - 0.01, 0.03));
  EXPECT_FALSE(IsOnMaterial(pan, 1.0, -pan.size.y / 2 - 0.01, 0));
}

TEST(Catalogue, ScaledShapesScaleEverything) {
  const ObjectKind& k = FindKind("letter G");
  Shape big = KindShape(k, 1.5);
  EXPECT_NEAR(big.size.x, 1.5 * k.shape.size.x, 1e-12);
  EXPECT_NEAR(big.size.z, 1.5 * k.shape.size.z, 1e-12);
  Vec3 g = GraspPointLocal(k, 1.5);
  EXPECT_NEAR(g.x, 1.5 * k.grasp_point.x, 1e-12);
  EXPECT_NEAR(g.z, 1.5 * k.grasp_point.z, 1e-12);
  EXPECT_TRUE(IsOnMaterial(k, 1.5, g.x, g.y));
  EXPECT_NEAR(*TopSurfaceHeight(k, 1.5, g.x, g.y), g.z, 1e-9);
  EXPECT_NEAR(KindOutline(k, 1.5)[0][0].x, 1.5 * k.outline[0][0].x, 1e-12);
  EXPECT_THROW(KindShape(k, 0), InputError);
  EXPECT_THROW(IsOnMaterial(k, -1, 0, 0), InputError);
}

TEST(Catalogue, HeightScalingKeepsTheFootprint) {
  const ObjectKind& k = FindKind("letter G");
  Shape tall = ScaledHeight(k.shape, 2.3);
  EXPECT_NEAR(tall.size.x, k.shape.size.x, 1e-12);
  EXPECT_NEAR(tall.size.y, k.shape.size.y, 1e-12);
  EXPECT_NEAR(tall.size.z, 2.3 * k.shape.size.z, 1e-12);
  ASSERT_EQ(tall.parts.size(), k.shape.parts.size());
  for (size_t p = 0; p < tall.parts.size(); ++p) {
    const ConvexMesh &before = k.shape.parts[p].mesh, &after = tall.parts[p].mesh;
    ASSERT_EQ(after.vertices.size(), before.vertices.size());
    for (size_t v = 0; v < after.vertices.size(); ++v) {
      EXPECT_EQ(after.vertices[v].x, before.vertices[v].x);
      EXPECT_EQ(after.vertices[v].y, before.vertices[v].y);
      EXPECT_NEAR(after.vertices[v].z, 2.3 * before.vertices[v].z, 1e-12);
    }
    EXPECT_EQ(after.uv, before.uv);
  }
  // a box part keeps its footprint and stands on the table still
  Shape flat = ScaledHeight(MakeBox({0.07, 0.05, 0.03}), 0.4);
  EXPECT_NEAR(flat.parts[0].half_size.x, 0.035, 1e-12);
  EXPECT_NEAR(flat.parts[0].half_size.z, 0.006, 1e-12);
  EXPECT_NEAR(flat.parts[0].position.z - flat.parts[0].half_size.z, 0, 1e-12);
}

TEST(Catalogue, GraspPointFollowsThePose) {
  const ObjectKind& k = FindKind("L-shaped block");
  Vec3 local = GraspPointLocal(k);
  Pose pose{{0.5, -0.1, 0}, Quat::FromYaw(M_PI / 2)};
  Vec3 world = GraspPoint(k, pose);
  // a quarter turn maps local (x, y) to (-y, x)
  EXPECT_NEAR(world.x, 0.5 - local.y, 1e-12);
  EXPECT_NEAR(world.y, -0.1 + local.x, 1e-12);
  EXPECT_NEAR(world.z, local.z, 1e-12);
}

// A contact sheet of every kind, each fitted to its tile: seen from above (+x right, +y up) with
// the grasp point in red and the origin as a white cross, and below that seen from the side
// (+x right, +z up). Material in blue with each part's edges. Written for people to look at.
TEST(Catalogue, DrawsAContactSheet) {
  constexpr int kTile = 240, kSide = 90, kColumns = 6;
  const cv::Scalar kFill(90, 140, 210), kEdge(50, 80, 130);
  const std::vector<ObjectKind>& kinds = Kinds();
  int rows = static_cast<int>((kinds.size() + kColumns - 1) / kColumns);
  Image sheet(rows * (kTile + kSide), kColumns * kTile, CV_8UC3, cv::Scalar(40, 40, 40));
  for (size_t i = 0; i < kinds.size(); ++i) {
    const ObjectKind& k = kinds[i];
    cv::Point corner(static_cast<int>(i % kColumns) * kTile,
                     static_cast<int>(i / kColumns) * (kTile + kSide));
    double px = 0.7 * kTile / std::max(k.size.x, k.size.y);
    Vec2 mid = (k.footprint_min + k.footprint_max) * 0.5;
    auto to_pixel = [&](double x, double y) {
      return cv::Point(
          static_cast<int>(std::lround(corner.x + kTile / 2.0 + (x - mid.x) * px)),
          static_cast<int>(std::lround(corner.y + kTile / 2.0 + 14 - (y - mid.y) * px)));
    };
    // the side view stands on a ground line below the top view
    double side_px = std::min(px, (kSide - 10) / k.size.z);
    auto to_side_pixel = [&](double x, double z) {
      return cv::Point(
          static_cast<int>(std::lround(corner.x + kTile / 2.0 + (x - mid.x) * side_px)),
          static_cast<int>(std::lround(corner.y + kTile + kSide - 6 - z * side_px)));
    };
    std::vector<std::vector<cv::Point>> top, side;
    for (size_t p = 0; p < k.outline.size(); ++p) {
      top.emplace_back();
      for (const Vec2& v : k.outline[p]) top.back().push_back(to_pixel(v.x, v.y));
      std::vector<Vec2> xz;
      for (const Vec3& v : k.shape.parts[p].mesh.vertices) xz.push_back({v.x, v.z});
      side.emplace_back();
      for (const Vec2& v : ConvexHull(xz)) side.back().push_back(to_side_pixel(v.x, v.y));
    }
    for (const auto* view : {&top, &side}) {
      for (const auto& polygon : *view) cv::fillConvexPoly(sheet, polygon, kFill, cv::LINE_AA);
      cv::polylines(sheet, *view, true, kEdge, 1, cv::LINE_AA);
    }
    cv::drawMarker(sheet, to_pixel(0, 0), cv::Scalar(255, 255, 255), cv::MARKER_CROSS, 10, 1);
    cv::circle(sheet, to_pixel(k.grasp_point.x, k.grasp_point.y), 4, cv::Scalar(255, 40, 40),
               cv::FILLED);
    char dims[64];
    std::snprintf(dims, sizeof dims, "%.0f x %.0f x %.0f mm, %zu parts", 1000 * k.shape.size.x,
                  1000 * k.shape.size.y, 1000 * k.shape.size.z, k.shape.parts.size());
    for (auto [text, y] : {std::pair{k.name, 14}, std::pair{std::string(dims), 28}}) {
      cv::putText(sheet, text, corner + cv::Point(4, y), cv::FONT_HERSHEY_SIMPLEX, 0.4,
                  cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    }
  }
  WritePng(testing::TempDir() + "shapes_sheet.png", sheet);
}

}  // namespace
}  // namespace i2a::assets
