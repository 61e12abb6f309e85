// The tabletop's fixed numbers from VIMA-Bench: workspace bounds and the suction primitive's
// heights and tolerances.
#pragma once

namespace i2a::world {

struct Bounds {
  double x_min, x_max, y_min, y_max, z_min, z_max;
  bool ContainsXY(double x, double y) const {
    return x >= x_min && x <= x_max && y >= y_min && y <= y_max;
  }
};

// the workspace, metres (VIMA.md "World")
inline constexpr Bounds kBounds{0.25, 0.75, -0.5, 0.5, 0.0, 0.3};
// the suction cup travels between picks and places at this height
inline constexpr double kTravelHeight = 0.32;
// a body is at rest below this linear speed (m/s)
inline constexpr double kRestSpeed = 5e-3;
// settling gives up after this many physics steps
inline constexpr int kMaxSettleSteps = 1000;
// table colour, linear RGB in [0, 1]
inline constexpr double kTableGrey = 0.2;

}  // namespace i2a::world
