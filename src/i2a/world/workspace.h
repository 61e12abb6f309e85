// The tabletop's fixed numbers from VIMA-Bench: workspace bounds, the suction primitive's
// heights and tolerances, and the spatula's push.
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
// the spatula's push (VIMA's, after Ravens): the blade goes down kPushLead behind pose0 and
// stops kPushShort before pose1, along the push; it goes no lower than kBladeLow above the
// table, and drives at kBladeSpeed (m/s)
inline constexpr double kPushLead = 0.02;
inline constexpr double kPushShort = 0.05;
inline constexpr double kBladeLow = 0.005;
inline constexpr double kBladeSpeed = 0.1;
// table colour, linear RGB in [0, 1]
inline constexpr double kTableGrey = 0.2;

}  // namespace i2a::world
