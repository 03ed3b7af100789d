#pragma once
// Exact checks and figures of merit of a synthesized linkage (issue item 5/7):
// every condition is re-evaluated on the design itself, independently of
// the solver that produced it.
#include <optional>
#include <string>
#include <vector>

#include "common/outcome.h"
#include "geometry/coupler_reach.h"
#include "geometry/fourbar.h"
#include "problems/linkage/path_synthesis_problem.h"

namespace synth::problems {

struct Violation {
  std::string check;   // e.g. "transmission_angle_min", "knee_band"
  std::string where;   // e.g. "target 17", "linkage"
  double value = 0.0;  // what was found (SI: m, rad)
  double bound = 0.0;  // the bound it missed
};

struct LinkageEvaluation {
  // Fit at the design's own crank angles.
  std::vector<geometry::Point2> matched;
  std::vector<double> distance;
  double sum_distance = 0, rms_distance = 0, max_distance = 0;
  double mean_square_distance = 0;  // Eq. 2.16, m^2
  // Legs (gait paths only).
  bool has_leg = false;
  std::vector<double> hip, knee;  // rad; NaN where IK fails
  int ik_failures = 0;
  int outside_one_sd = 0;   // hip or knee samples outside mean +- 1 SD
  int outside_band = 0;     // ... outside mean +- band_sd SD
  double joint_z_mean_square = 0;
  // The leg's reach over the whole crank turn (every instant of the motion),
  // and the least distance of the ankle inside thigh + shank.
  geometry::ReachExtremes reach;
  double reach_margin = 0;  // m
  // With SynthesisSpec::reach_tolerance: the same of the worst machine within it, to first order.
  double worst_reach_margin = 0;  // m
  // With SynthesisSpec::cam: the least hip or knee band margin at any
  // instant (rad), the crank where the proxy's timing puts it.
  double motion_band_margin = 0;
  // Linkage.
  geometry::GrashofClass grashof = geometry::GrashofClass::kNonGrashof;
  bool closes_full_turn = false;  // on its branch, at every crank angle
  double transmission_min = 0, transmission_max = 0;
  bool in_order = false;
  double lag_range = 0;  // rad: range of the timing lag (the follower amplitude a cam must make)
  // The cam proxy's figures (with SynthesisSpec::cam): what the linkage
  // problem believes of its cam; the exact cam stage judges.
  std::optional<CamProxyFigures> cam_proxy;
  std::vector<Violation> violations;
  bool feasible() const { return violations.empty(); }
};

LinkageEvaluation evaluate_linkage(const SynthesisSpec& spec, const LinkageState& state);

// Checks of the linkage alone (no targets): crank-rocker, full turn on one
// branch, transmission angle, link sizes, pivot placement.
std::vector<Violation> check_linkage(const SynthesisSpec& spec, const geometry::FourBar& fb);
// Its two parts: the shape's (crank-rocker, full turn, transmission angle),
// which a similarity transform does not change, and the placement's (link
// sizes, pivot distances and region), which it does.
std::vector<Violation> check_shape(const SynthesisSpec& spec, const geometry::FourBar& fb);
std::vector<Violation> check_placement(const SynthesisSpec& spec, const geometry::FourBar& fb);

std::string describe(const Violation& v);
// Solved when the evaluation meets every condition; else infeasible at its
// first violation (check, value and bound in SI, as Violation has them).
Outcome linkage_outcome(const LinkageEvaluation& ev);

}  // namespace synth::problems
