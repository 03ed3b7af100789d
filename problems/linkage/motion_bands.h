#pragma once
// Hip and knee against their bands at every instant of gait time, not only
// at the gait samples. The crank is where a timing function of gait time
// puts it; the bands' edges (mean +- band_sd SD) are interpolated linearly
// between the samples, as the gait table is. Each least margin is found on
// a grid of gait time and refined by Brent's method between its neighbours.
#include <functional>
#include <vector>

#include "geometry/fourbar.h"
#include "problems/linkage/path_synthesis_problem.h"

namespace synth::problems {

struct BandEdges {
  double hip_lo = 0, hip_hi = 0, knee_lo = 0, knee_hi = 0;  // rad
};
// The bands at gait time x (deg; sample i of n at 360 i / n, periodic).
BandEdges band_edges_at(const LegConditions& L, double x_deg);

// Hip and knee margins inside their bands (rad, < 0 outside) with the
// ankle at `ankle` at gait time x; false if the leg cannot reach it.
bool hip_knee_margins(const LegConditions& L, geometry::Point2 ankle, double x_deg, double* hip_margin, double* knee_margin);

// The crank angle (rad) at gait time x (deg).
using CrankOfTime = std::function<double(double x_deg)>;

// The timing fit the timing stage makes of a cam-aware linkage design (the
// cam proxy's Fourier series of spec.cam's harmonics through the crank
// angles at the samples), as a crank angle of gait time. Throws
// InputError if spec has no cam proxy.
CrankOfTime fitted_crank_of_time(const SynthesisSpec& spec, const LinkageState& state);

struct MotionBands {
  // rad: least inside the bands at any instant the leg reaches (< 0: outside), and where.
  double hip_margin = 0, knee_margin = 0;
  double hip_x_deg = 0, knee_x_deg = 0;
  int instants = 0;
  int out_of_reach = 0;      // grid instants whose ankle the leg cannot reach (or the loop does not close)
  int instants_outside = 0;  // grid instants with hip or knee outside its band, or out of reach
  std::vector<double> x_deg;                // the grid
  std::vector<geometry::Point2> ankle;      // at each grid instant
  double least() const { return hip_margin < knee_margin ? hip_margin : knee_margin; }
};

MotionBands motion_bands(const LegConditions& L, const geometry::FourBar& fb, const CrankOfTime& crank,
                         int instants = 3600);
// A cam-aware design's, on fitted_crank_of_time.
MotionBands motion_bands(const SynthesisSpec& spec, const LinkageState& state);

}  // namespace synth::problems
