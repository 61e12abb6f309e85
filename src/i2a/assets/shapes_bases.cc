// Base objects (the bowl, container and pan hold what is dropped in them; the frame, square and
// pallet are flat zones) and the visual-only sweeping props.
#include <cmath>

#include "i2a/assets/shape_parts.h"
#include "i2a/assets/shapes.h"

namespace i2a::assets {
namespace {

// convex sectors of a round wall and sides of a round floor
constexpr int kWallSectors = 24;

Shape Extruded(const std::vector<Polygon>& sections, double height) {
  return Assemble(Prisms(sections, 0, height), Origin::kAsBuilt);
}

// a round vessel: a floor disc and a wall slanting out from radius r_bottom at z = 0 to
// radius r_top at `height`; both radii are the wall's outer edge, `wall` its horizontal width
std::vector<Part> RoundVessel(Vec2 centre, double r_bottom, double r_top, double height,
                              double wall, double floor) {
  // the floor reaches half-way into the wall so the two overlap and nothing slips between them
  double slope = (r_top - r_bottom) / height;
  double r_floor = r_bottom - wall / 2 + slope * floor;
  std::vector<Part> parts = {Prism(RegularPolygon(kWallSectors, r_floor, 0, centre), 0, floor)};
  std::vector<Part> wall_parts =
      AnnulusWall(centre, {r_bottom - wall, r_bottom}, 0, {r_top - wall, r_top}, height, 0,
                  2 * M_PI, kWallSectors);
  parts.insert(parts.end(), wall_parts.begin(), wall_parts.end());
  return parts;
}

}  // namespace

Shape BuildBowl(const Vec3& size) {
  // wide slanted wall, 7 mm across: thick enough that a dropped object cannot pass through it
  double r_top = size.x / 2;
  return Assemble(RoundVessel({0, 0}, 0.65 * r_top, r_top, size.z, 0.007, 0.006), Origin::kAsBuilt);
}

Shape BuildFrame(const Vec3& size) {
  // a thin square outline, strips 16 mm wide: about four pixels of the top camera
  return Extruded(RectOutline(size.x, size.y, 0.016, 4), size.z);
}

Shape BuildSquare(const Vec3& size) {
  return Extruded(RectOutline(size.x, size.y, 0.04, 4), size.z);
}

Shape BuildContainer(const Vec3& size) {
  // 4 mm walls and floor (VIMA's are 2 mm): thicker walls keep fast objects from tunnelling
  constexpr double kWall = 0.004;
  double hx = size.x / 2, hy = size.y / 2;
  std::vector<Part> parts = {
      Prism(Rect(-hx + kWall, -hy + kWall, hx - kWall, hy - kWall), 0, kWall)};
  std::vector<Part> walls = Prisms(RectOutline(size.x, size.y, kWall, 4), 0, size.z);
  parts.insert(parts.end(), walls.begin(), walls.end());
  return Assemble(std::move(parts), Origin::kAsBuilt);
}

Shape BuildPallet(const Vec3& size) {
  // a flat deck of five boards along x with 5 mm gaps, on a 3 x 3 grid of blocks
  constexpr int kBoards = 5;
  constexpr double kGap = 0.005, kDeck = 0.008, kBlock = 0.03;
  double hx = size.x / 2, hy = size.y / 2;
  double board = (size.y - (kBoards - 1) * kGap) / kBoards;
  double z_deck = size.z - kDeck;
  std::vector<Part> parts;
  for (int i = 0; i < kBoards; ++i) {
    double y0 = -hy + i * (board + kGap);
    parts.push_back(Prism(Rect(-hx, y0, hx, y0 + board), z_deck, size.z));
  }
  for (double bx : {-hx + kBlock / 2, 0.0, hx - kBlock / 2}) {
    for (double by : {-hy + kBlock / 2, 0.0, hy - kBlock / 2}) {
      double h = kBlock / 2;
      parts.push_back(Prism(Rect(bx - h, by - h, bx + h, by + h), 0, z_deck));
    }
  }
  return Assemble(std::move(parts), Origin::kAsBuilt);
}

Shape BuildPan(const Vec3& size) {
  // a round body as wide as the footprint is deep, its handle straight out along +x; the origin
  // is the body's centre, where objects are put into the pan
  double r_top = size.y / 2;
  double handle_end = size.x - r_top;
  constexpr double kWall = 0.005, kFloor = 0.005, kHandleWidth = 0.025, kHandleThick = 0.01;
  double r_bottom = r_top - 0.01;
  std::vector<Part> parts = RoundVessel({0, 0}, r_bottom, r_top, size.z, kWall, kFloor);
  // the handle starts just inside the wall's outer face at its height
  double z1 = size.z - 0.004, z0 = z1 - kHandleThick;
  double x0 = r_bottom + (r_top - r_bottom) * z0 / size.z - 0.001;
  parts.push_back(Prism(Rect(x0, -kHandleWidth / 2, handle_end, kHandleWidth / 2), z0, z1));
  return Assemble(std::move(parts), Origin::kAsBuilt);
}

Shape BuildThreeSidedRectangle(const Vec3& size) {
  // VIMA's strips are 4 cm wide; the open side faces +y
  return Extruded(RectOutline(size.x, size.y, 0.04, 3), size.z);
}

Shape BuildLine(const Vec3& size) {
  return Extruded({Rect(-size.x / 2, -size.y / 2, size.x / 2, size.y / 2)}, size.z);
}

}  // namespace i2a::assets
