#pragma once
// Accelerometer placement that minimizes the worst-case angle uncertainty
// over the crank cycle (epigraph form, solved by Ipopt with multistart):
//   minimize t  subject to  t >= S(theta1_j; r1, r2) at every sampled crank
//   angle, r1, r2 on the segment (margins from both joints, a band of skin
//   offsets), |r2 - r1| >= a minimum separation.
// S is the linearized RSS uncertainty of the segment angle (sensor_error.h),
// itself computed with exact derivatives; its gradient in (r1, r2) is taken
// by central differences (Ceres' NumericDiffCostFunction).
#include <cstdint>
#include <string>

#include "common/outcome.h"
#include "problems/sensing/sensor_error.h"

namespace synth::problems {

struct PlacementOptions {
  std::string segment = "calf";   // calf | thigh (the thigh with the calf as given in the setup)
  SensorErrorOptions error;       // precision and basis (Monte Carlo is not used)
  double joint_margin = 0.0;      // m from the knee / foot joint (hip / knee)
  double y_min = -0.07, y_max = -0.03;  // m, skin-surface offsets allowed
  double min_separation = 0.02;   // m
  int crank_samples = 72;         // epigraph constraints
  int starts = 6;
  uint64_t seed = 1;
};

struct Placement {
  // A solver failure when no start of the search converged (the rest unset).
  Outcome outcome = Outcome::solver_failure("not placed");
  std::string segment;
  geometry::Vec2<double> r1, r2;  // m, segment frame
  double max_deg = 0;             // worst case over 360 crank angles, re-evaluated
  double reference_max_deg = 0;   // the setup's own placement (the thesis's), same precision
  std::string status;
  int starts = 0;
};

// Throws InputError for an impossible band or margin.
Placement optimize_placement(const PedallingSetup& setup, const PlacementOptions& options);

}  // namespace synth::problems
