#pragma once
// Where the patient's hip may sit relative to the machine. At gait time x
// the ankle is at P(x) (hip frame) and the leg allows an annulus of hip
// positions about it, r_lo(x) <= |P(x) - h| <= r_hi(x): r_hi the reach at
// the knee band's lower edge (never beyond full extension), r_lo the reach
// at its upper edge. The window is the intersection of the annuli over the
// cycle: the discs' intersection is convex, the smaller discs' outsides cut
// into it. It is found along rays from the design position h = 0: the
// least slack over the instants is 1-Lipschitz in h, so stepping by it
// never steps over a boundary (sphere tracing), and each ray's extent is
// exact for the instants given.
#include <string>
#include <vector>

#include "geometry/ordered_match.h"

namespace synth::problems {

struct LegAnnulus {
  geometry::Point2 ankle;  // m, hip frame
  double r_lo = 0, r_hi = 0;  // m
  double x_deg = 0;           // gait time
};

// What bounds the window on one side: the condition and the instant.
struct WindowSide {
  double extent = 0;    // m from the design position
  std::string bound;    // "full reach" / "knee band lower edge" (r_hi), "knee band upper edge" (r_lo), "none"
  double x_deg = 0;
};

struct HipWindow {
  bool contains_design = false;  // h = 0 meets every instant (else every extent is 0)
  double slack_at_design = 0;    // m: the least slack of h = 0
  std::vector<double> ray_angle;             // rad, from +x
  std::vector<WindowSide> rays;              // along each ray
  WindowSide forward, back, up, down;        // +x, -x, +y, -y
  double box_half_width = 0;  // m: the largest square centred on h = 0 within the rays' extents
};

// `rays` directions, evenly spaced from +x; each traced at most `reach_limit` far.
HipWindow hip_window(const std::vector<LegAnnulus>& path, int rays = 72, double reach_limit = 0.25);

}  // namespace synth::problems
