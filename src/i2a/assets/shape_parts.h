// The convex pieces the catalogue's shapes are assembled from (internal to assets/).
//
// Every piece is a ConvexMesh: a prism (a convex polygon extruded straight up) or a loft (a
// convex polygon at the bottom joined to a matching one at the top, for slanted walls). Each face
// has its own vertices so normals stay sharp. `Assemble` then gives every vertex of the shape the
// same top-down texture mapping and measures the shape.
//
//   std::vector<Part> parts = Prisms(AnnulusSectors({0, 0}, 0.024, 0.048, 0, 2 * M_PI, 16), 0,
//                                    0.03);
//   Shape ring = Assemble(std::move(parts), Origin::kAsBuilt);
#pragma once

#include <vector>

#include "i2a/assets/geometry.h"
#include "i2a/assets/polygon.h"

namespace i2a::assets {

// a convex polygon extruded from z0 to z1
Part Prism(const Polygon& section, double z0, double z1);
// the convex solid between `bottom` at z0 and `top` at z1; vertex i of one matches vertex i of
// the other, and matching edges are parallel so that every side face is planar
Part Loft(const Polygon& bottom, double z0, const Polygon& top, double z1);
// one prism per section
std::vector<Part> Prisms(const std::vector<Polygon>& sections, double z0, double z1);

// radii of a ring at one height
struct Annulus {
  double r_in = 0, r_out = 0;
};
// a ring (or a slanted wall, when the radii change with height) from angle a0 to a1, cut into
// `n` convex sectors: the ring kind, the bowl's and pan's walls, the arcs of letters
std::vector<Part> AnnulusWall(Vec2 centre, Annulus bottom, double z0, Annulus top, double z1,
                              double a0, double a1, int n);

// the strips of a rectangular outline of outer size sx by sy and strip width w: four sides, or
// three with the +y side left open
std::vector<Polygon> RectOutline(double sx, double sy, double w, int sides);

enum class Origin {
  kAsBuilt,    // keep the frame the parts were built in (a centre of symmetry, a pan's body)
  kBoxCentre,  // move the origin to the centre of the footprint's bounding box
};
// the shape made of `parts`: origin as asked, texture coordinates mapped from the top over the
// footprint's bounding box, size measured from the vertices
Shape Assemble(std::vector<Part> parts, Origin origin);

}  // namespace i2a::assets
