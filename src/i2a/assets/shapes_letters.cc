// Block letters: each stroke is a convex prism (rectangles and slanted quads), each curve a run
// of annulus sectors. Letters are drawn in a frame with the baseline at y = 0, the cap line at
// y = H and x centred, then moved to their bounding box's centre.
#include <cmath>

#include "i2a/assets/shape_parts.h"
#include "i2a/assets/shapes.h"

namespace i2a::assets {
namespace {

// stroke width: bold enough for a suction cup to sit on any stroke
constexpr double kStroke = 0.02;
// the largest angle one convex sector of a curved stroke may span
constexpr double kMaxArcStep = 20.0 * M_PI / 180.0;

int ArcSteps(double a0, double a1) {
  return static_cast<int>(std::ceil((a1 - a0) / kMaxArcStep - 1e-9));
}

// the letter extruded to its height, centred on its bounding box
Shape Letter(const std::vector<Polygon>& strokes, const std::vector<Part>& curves,
             const Vec3& size) {
  std::vector<Part> parts = Prisms(strokes, 0, size.z);
  parts.insert(parts.end(), curves.begin(), curves.end());
  return Assemble(std::move(parts), Origin::kBoxCentre);
}

// a curved stroke of width kStroke whose outer edge has radius r_out
std::vector<Part> Curve(Vec2 centre, double r_out, double a0, double a1, double height) {
  Annulus ring{r_out - kStroke, r_out};
  return AnnulusWall(centre, ring, 0, ring, height, a0, a1, ArcSteps(a0, a1));
}

}  // namespace

Shape BuildLetterA(const Vec3& size) {
  double w = size.x, h = size.y;
  double b = kStroke * 1.1;  // horizontal width of a slanted leg
  // legs from the bottom corners to a flat apex of width b
  Polygon left = CounterClockwise({{-w / 2, 0}, {-w / 2 + b, 0}, {b / 2, h}, {-b / 2, h}});
  Polygon right = CounterClockwise({{w / 2 - b, 0}, {w / 2, 0}, {b / 2, h}, {-b / 2, h}});
  // the crossbar ends on the legs' centre lines, so it overlaps both legs
  auto centre_line = [&](double y) { return -w / 2 + b / 2 + (w / 2 - b / 2) * y / h; };
  double y0 = 0.22 * h, y1 = y0 + kStroke;
  Polygon bar = CounterClockwise({{centre_line(y0), y0},
                                  {-centre_line(y0), y0},
                                  {-centre_line(y1), y1},
                                  {centre_line(y1), y1}});
  return Letter({left, right, bar}, {}, size);
}

Shape BuildLetterE(const Vec3& size) {
  double w = size.x, h = size.y, s = kStroke;
  double x0 = -w / 2, x1 = w / 2;
  return Letter({Rect(x0, 0, x0 + s, h),                                    // spine
                 Rect(x0 + s, h - s, x1, h),                                // top arm
                 Rect(x0 + s, h / 2 - s / 2, x1 - 0.1 * w, h / 2 + s / 2),  // middle arm
                 Rect(x0 + s, 0, x1, s)},                                   // bottom arm
                {}, size);
}

Shape BuildLetterG(const Vec3& size) {
  double r = std::min(size.x, size.y) / 2;
  Vec2 c{0, size.y / 2};
  // the round body open at the upper right, then the bar turning in at mid height
  std::vector<Part> body = Curve(c, r, DegToRad(50), DegToRad(360), size.z);
  return Letter({Rect(0.1 * r, c.y, r, c.y + kStroke)}, body, size);
}

Shape BuildLetterM(const Vec3& size) {
  double w = size.x, h = size.y, s = kStroke;
  double xi = -w / 2 + s;  // inner edge of the left stem
  double dv = 1.75 * s;    // vertical thickness of a diagonal
  double y_v = 0.25 * h;   // the V's lowest point
  Polygon left_diag = CounterClockwise({{xi, h - dv}, {0, y_v}, {0, y_v + dv}, {xi, h}});
  Polygon right_diag = CounterClockwise({{-xi, h - dv}, {-xi, h}, {0, y_v + dv}, {0, y_v}});
  return Letter({Rect(-w / 2, 0, xi, h), Rect(-xi, 0, w / 2, h), left_diag, right_diag}, {}, size);
}

Shape BuildLetterR(const Vec3& size) {
  double w = size.x, h = size.y, s = kStroke;
  double x0 = -w / 2;
  double y_mid = 0.4 * h;         // bottom of the bowl
  double r = (h - y_mid) / 2;     // outer radius of the bowl's curve
  double xb = w / 2 - 0.005 - r;  // where the straight bars meet the curve
  Vec2 c{xb, y_mid + r};
  std::vector<Part> bowl = Curve(c, r, DegToRad(-90), DegToRad(90), size.z);
  double b = s * 1.1;  // horizontal width of the leg
  Polygon leg =
      CounterClockwise({{xb - 0.7 * b, y_mid}, {xb + 0.3 * b, y_mid}, {w / 2, 0}, {w / 2 - b, 0}});
  return Letter({Rect(x0, 0, x0 + s, h),              // stem
                 Rect(x0 + s, h - s, xb, h),          // top of the bowl
                 Rect(x0 + s, y_mid, xb, y_mid + s),  // bottom of the bowl
                 leg},
                bowl, size);
}

Shape BuildLetterT(const Vec3& size) {
  double w = size.x, h = size.y, s = kStroke;
  return Letter({Rect(-w / 2, h - s, w / 2, h), Rect(-s / 2, 0, s / 2, h - s)}, {}, size);
}

Shape BuildLetterV(const Vec3& size) {
  double w = size.x, h = size.y;
  double b = kStroke * 1.1;  // horizontal width of an arm
  // two arms from the top corners to a flat bottom point of width b
  Polygon left = CounterClockwise({{-b / 2, 0}, {b / 2, 0}, {-w / 2 + b, h}, {-w / 2, h}});
  Polygon right = CounterClockwise({{-b / 2, 0}, {b / 2, 0}, {w / 2, h}, {w / 2 - b, h}});
  return Letter({left, right}, {}, size);
}

}  // namespace i2a::assets
