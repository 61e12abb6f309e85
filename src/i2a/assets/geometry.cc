#include "i2a/assets/geometry.h"

namespace i2a::assets {
namespace {

Part BoxPart(const Vec3& centre, const Vec3& half) {
  Part p;
  p.type = Part::Type::kBox;
  p.position = centre;
  p.half_size = half;
  return p;
}

}  // namespace

Shape MakeBox(const Vec3& size) {
  Shape s;
  s.parts.push_back(BoxPart({0, 0, size.z / 2}, size * 0.5));
  s.size = size;
  return s;
}

Shape MakeCylinder(double diameter, double height) {
  Shape s;
  Part p;
  p.type = Part::Type::kCylinder;
  p.position = {0, 0, height / 2};
  p.half_size = {diameter / 2, diameter / 2, height / 2};
  s.parts.push_back(p);
  s.size = {diameter, diameter, height};
  return s;
}

Shape MakeContainer(const Vec3& size, double wall) {
  Shape s;
  double hx = size.x / 2, hy = size.y / 2, hz = size.z / 2;
  double hw = wall / 2;
  // floor
  s.parts.push_back(BoxPart({0, 0, hw}, {hx, hy, hw}));
  // walls along y (at +-x) span the full width; walls along x fit between them
  s.parts.push_back(BoxPart({hx - hw, 0, hz}, {hw, hy, hz}));
  s.parts.push_back(BoxPart({-hx + hw, 0, hz}, {hw, hy, hz}));
  s.parts.push_back(BoxPart({0, hy - hw, hz}, {hx - wall, hw, hz}));
  s.parts.push_back(BoxPart({0, -hy + hw, hz}, {hx - wall, hw, hz}));
  s.size = size;
  return s;
}

Shape Scaled(const Shape& shape, double k) {
  Shape out = shape;
  for (Part& p : out.parts) {
    p.position = p.position * k;
    p.half_size = p.half_size * k;
    for (Vec3& v : p.mesh.vertices) v = v * k;
  }
  out.size = out.size * k;
  return out;
}

Shape ScaledHeight(const Shape& shape, double k) {
  Shape out = shape;
  for (Part& p : out.parts) {
    p.position.z *= k;
    p.half_size.z *= k;
    for (Vec3& v : p.mesh.vertices) v.z *= k;
  }
  out.size.z *= k;
  return out;
}

}  // namespace i2a::assets
