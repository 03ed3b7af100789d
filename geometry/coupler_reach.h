#pragma once
// How far the coupler point P comes from a point h (the hip) over a whole
// crank turn. A crank-rocker's crank passes every angle once a cycle, so
// these are the extremes of the leg's reach at every instant of the motion,
// whatever the timing. Each extremum of a fine grid is refined by Brent's
// method inside its bracket; between grid points the function can exceed
// the grid's extremes only by about |f''| h^2 / 8, and `grid_bound` states
// that amount (from the grid's largest second difference, doubled).
#include "geometry/fourbar.h"
#include "geometry/ordered_match.h"

namespace synth::geometry {

constexpr int kReachGrid = 3600;  // 0.1 deg of crank

struct ReachExtremes {
  bool closes = false;                      // the loop closes at every grid angle
  double farthest = 0, farthest_theta = 0;  // m, rad in [0, 2 pi)
  double nearest = 0, nearest_theta = 0;    // m, rad
  double grid_bound = 0;                    // m: what the grid alone could have missed
};
ReachExtremes coupler_reach(const FourBar& fb, Point2 hip, int grid = kReachGrid);

}  // namespace synth::geometry
