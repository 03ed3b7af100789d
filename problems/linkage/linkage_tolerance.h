#pragma once
// The linkage as a workshop makes it: nine drawing dimensions, each within
// +- a tolerance of its nominal, and what they do to the leg. Exact
// sensitivities (forward-mode derivatives of the four-bar), the linearized
// worst case over the tolerance box, and a Monte Carlo of machines that
// confirms it. The crank angle of each instant is the nominal one: the cam
// drives the crank whatever the links are.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/coupler_reach.h"
#include "geometry/fourbar.h"
#include "geometry/fourbar_dimensions.h"
#include "problems/linkage/path_synthesis_problem.h"

namespace synth::problems {

// The drawing dimensions of geometry/fourbar_dimensions.h.
constexpr int kNumDrawingDims = geometry::kNumDrawingDims;
using DrawingDims = std::array<double, kNumDrawingDims>;
DrawingDims drawing_dims(const geometry::FourBar& fb);
geometry::FourBar from_drawing_dims(const DrawingDims& q, int branch);

struct ToleranceOptions {
  double length = 0.5e-3;  // m, +- on every dimension
  int machines = 1000;     // Monte Carlo, uniform in the box
  uint64_t seed = 1;
};

struct DimensionSensitivity {
  std::string name;
  double ankle = 0;         // largest |dP/dq| over the gait samples, m per m
  double reach_margin = 0;  // d(reach margin)/dq at the farthest crank angle, m per m
};

struct ToleranceResult {
  double tolerance = 0;  // m
  std::vector<DimensionSensitivity> sensitivity;
  // Nominal figures.
  double reach_margin = 0, max_path_error = 0;       // m
  double hip_band_margin = 0, knee_band_margin = 0;  // rad, least over the gait samples
  // Linearized worst case over the box: each figure minus (plus, for the
  // path error) the sum of tolerance |d figure / dq| at its worst instant.
  double worst_reach_margin = 0, worst_reach_theta = 0;  // m, rad
  double worst_path_error = 0;                           // m
  double worst_hip_band_margin = 0, worst_knee_band_margin = 0;  // rad
  // Monte Carlo: the worst machine of each figure, and its 5 % / 95 % point.
  int machines = 0;
  // Machines whose reach margin is negative (the knee driven through full
  // extension) or whose loop fails to close; their band margins count only
  // at the samples the leg reaches.
  int overreaching = 0;
  double mc_min_reach_margin = 0, mc_p05_reach_margin = 0;
  double mc_max_path_error = 0, mc_p95_path_error = 0;
  double mc_min_hip_band_margin = 0, mc_min_knee_band_margin = 0;  // rad
};

// The least reach margin (thigh + shank `full` minus the reach) over the
// crank turn of any machine within +- tol of every drawing dimension, to
// first order: at each of `grid` crank angles the margin minus tol times
// the sum of its |d/dq| (exact, coupler_point_sensitivity). NaN if the
// loop fails to close.
struct WorstReach {
  double margin = 0, theta = 0;  // m, rad
};
WorstReach worst_reach_margin(const geometry::FourBar& fb, double full, double tol, int grid = geometry::kReachGrid);

// Of the design for `targets` with the leg `leg` (a gait path).
ToleranceResult linkage_tolerance(const LegConditions& leg, const std::vector<geometry::Point2>& targets,
                                  const LinkageState& design, const ToleranceOptions& options);

}  // namespace synth::problems
