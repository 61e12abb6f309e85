// Object geometry as the world consumes it: a shape is a list of convex parts that both collide
// and render, so what the camera sees is exactly what the suction cup can touch.
//
// Frame of a shape: origin at the centre of its footprint, z = 0 at its bottom, +z up.
// A part is a box, a cylinder or a convex mesh with texture coordinates. Textures are mapped
// from the top (u along x, v along y over the shape's footprint), so a pattern covers the
// whole object once, the same way in the scene and in prompt renders.
//
//   assets::Shape box = assets::MakeBox({0.07, 0.07, 0.07});
//   assets::Shape bin = assets::MakeContainer({0.16, 0.16, 0.05}, 0.002);
#pragma once

#include <array>
#include <string>
#include <vector>

#include "i2a/core/pose.h"

namespace i2a::assets {

// A convex polytope given by its vertices (the collision hull) and its surface triangles.
struct ConvexMesh {
  std::vector<Vec3> vertices;                 // object frame, metres
  std::vector<std::array<double, 2>> uv;      // one per vertex
  std::vector<std::array<int, 3>> triangles;  // counter-clockwise seen from outside
};

struct Part {
  enum class Type { kBox, kCylinder, kMesh };
  Type type = Type::kBox;
  Vec3 position;        // part centre in the shape frame (box and cylinder)
  double yaw = 0;       // part turn about z (box and cylinder)
  Vec3 half_size;       // box: half extents; cylinder: (radius, radius, half height)
  ConvexMesh mesh;      // kMesh only, already in the shape frame
};

struct Shape {
  std::vector<Part> parts;
  Vec3 size;  // full extents of the bounding box (x, y, z)
};

// a solid box of full extents `size`
Shape MakeBox(const Vec3& size);
// a solid upright cylinder of the given diameter and height
Shape MakeCylinder(double diameter, double height);
// an open-top box: a floor and four walls of thickness `wall`, outer extents `size`
Shape MakeContainer(const Vec3& size, double wall);

// the shape scaled by `s` in every direction
Shape Scaled(const Shape& shape, double s);
// the shape scaled by `s` in height only (VIMA's shorter and taller objects): the footprint and
// the texture mapping, which is taken from the top, stay as they are
Shape ScaledHeight(const Shape& shape, double s);

}  // namespace i2a::assets
