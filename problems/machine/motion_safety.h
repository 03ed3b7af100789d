#pragma once
// The leg at every instant of the motion, not only at the gait samples.
// The crank is where the timing function puts it at gait time x (the cam
// simulation proves the cam makes it, to its max_crank_error_deg). The
// reach is judged over the whole crank turn (coupler_reach: the crank
// passes every angle once a cycle); hip and knee against their bands, the
// bands' edges (mean +- band_sd SD) interpolated linearly between the
// samples (problems/linkage/motion_bands: what the linkage stage judges on
// the cam proxy's timing, here on the timing stage's).
#include <vector>

#include "geometry/coupler_reach.h"
#include "geometry/fourbar.h"
#include "problems/linkage/motion_bands.h"
#include "problems/linkage/path_synthesis_problem.h"
#include "problems/machine/hip_window.h"
#include "problems/timing/timing_json.h"

namespace synth::problems {

struct MotionSafety {
  geometry::ReachExtremes reach;  // over the crank turn
  double reach_margin = 0;        // m: thigh + shank - the farthest reach
  double knee_min = 0;            // rad: the least knee flexion of the motion (at the farthest reach; NaN beyond full reach)
  MotionBands bands;  // hip and knee against their bands on the timing stage's timing
  double transmission_min = 0, transmission_max = 0;  // rad, over the turn
  std::vector<double> reach_margin_at;  // m, at each of bands.x_deg (the figure's)
  std::vector<LegAnnulus> annuli;              // the hip positions each instant allows
};

MotionSafety motion_safety(const LegConditions& L, const geometry::FourBar& fb, const TimingDocument& t,
                           int instants = 3600);

}  // namespace synth::problems
