#pragma once
// The leg at every instant of the motion, not only at the gait samples.
// The crank is where the timing function puts it at gait time x (the cam
// simulation proves the cam makes it, to its max_crank_error_deg). The
// reach is judged over the whole crank turn (coupler_reach: the crank
// passes every angle once a cycle); hip and knee against their bands, the
// bands' edges (mean +- band_sd SD) interpolated linearly between the
// samples, on a grid of gait time with each least margin refined by
// Brent's method between its neighbours.
#include <vector>

#include "geometry/coupler_reach.h"
#include "geometry/fourbar.h"
#include "problems/linkage/path_synthesis_problem.h"
#include "problems/machine/hip_window.h"
#include "problems/timing/timing_json.h"

namespace synth::problems {

struct BandEdges {
  double hip_lo = 0, hip_hi = 0, knee_lo = 0, knee_hi = 0;  // rad
};
// The bands at gait time x (deg; sample i of n at 360 i / n, periodic).
BandEdges band_edges_at(const LegConditions& L, double x_deg);

struct MotionSafety {
  geometry::ReachExtremes reach;  // over the crank turn
  double reach_margin = 0;        // m: thigh + shank - the farthest reach
  double knee_min = 0;            // rad: the least knee flexion of the motion (at the farthest reach; NaN beyond full reach)
  // rad: least inside the bands at any instant the leg reaches (< 0: outside), and where.
  double hip_band_margin = 0, knee_band_margin = 0;
  double hip_band_x_deg = 0, knee_band_x_deg = 0;
  int instants = 0;
  int out_of_reach = 0;      // grid instants whose ankle the leg cannot reach
  int instants_outside = 0;  // grid instants with hip or knee outside its band, or out of reach
  double transmission_min = 0, transmission_max = 0;  // rad, over the turn
  std::vector<double> x_deg, reach_margin_at;  // m, at every grid instant (the figure's)
  std::vector<LegAnnulus> annuli;              // the hip positions each instant allows
};

MotionSafety motion_safety(const LegConditions& L, const geometry::FourBar& fb, const TimingDocument& t,
                           int instants = 3600);

}  // namespace synth::problems
