#pragma once
// Four-bar path synthesis as a constrained least-squares problem
// (dissertation §2.7, Eq. 2.14 to Eq. 2.22, with the feasibility conditions as
// constraints). Variables: the linkage (9 parameters) and one crank angle
// theta_i per target: at target i the coupler point is P(theta_i), so the
// theta_i are the design's timing and must go once round the crank in order.
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "geometry/fourbar.h"
#include "geometry/fourbar_dimensions.h"
#include "geometry/leg.h"
#include "geometry/ordered_match.h"
#include "problems/linkage/cam_proxy.h"
#include "solvers/constrained_lsq.h"

namespace synth::problems {

struct PivotRegion {
  std::string name = "any";  // any | floor | box
  double x_min = -std::numeric_limits<double>::infinity();
  double x_max = std::numeric_limits<double>::infinity();
  double y_min = -std::numeric_limits<double>::infinity();
  double y_max = std::numeric_limits<double>::infinity();
  bool contains(double x, double y) const {
    return x >= x_min && x <= x_max && y >= y_min && y <= y_max;
  }
};

// Hip and knee conditions for an ankle path (absent for a plain --points path).
struct LegConditions {
  geometry::LegLengths leg;
  std::vector<double> hip_mean, hip_sd, knee_mean, knee_sd;  // rad, one per target
  double band_sd = 1.0;   // hip and knee within mean +- band_sd * SD
  double knee_min = 0.0;  // rad: the knee may not straighten beyond this
  double reach_margin = 0.0;  // m: the ankle stays this far inside thigh + shank, at every crank angle
  std::string gait_source;  // the gait table's name (reported by the later stages)
  // The farthest the ankle may be from the hip (the tighter of the two
  // margins), and the knee flexion there: the knee's floor at every instant.
  double max_reach() const;
  double knee_floor() const;
  double hip_lower(size_t i) const { return hip_mean[i] - band_sd * hip_sd[i]; }
  double hip_upper(size_t i) const { return hip_mean[i] + band_sd * hip_sd[i]; }
  double knee_lower(size_t i) const;
  double knee_upper(size_t i) const;
};

// The reach is constrained at kReachConstraintPoints crank angles (every
// 2 deg), each kReachGridSlack (relative to thigh + shank: 21 um at 1.75 m)
// inside the bound: between grid points a coupler curve near full reach
// rises above its grid values by |f''| h^2 / 8, 17 um at 2 deg for the
// default design (|f''| 0.11 m/rad^2). Fewer points than that cost the fit
// the slack; more cost time (360 took the default design from 7 to 11 s).
// The exact check on the whole turn (coupler_reach) is the judge.
constexpr int kReachConstraintPoints = 180;
constexpr double kReachGridSlack = 2.4e-5;

struct SynthesisSpec {
  std::vector<geometry::Point2> targets;  // visiting order
  std::vector<double> weights;            // w_i of Eq. 2.16 (all 1 by default)
  bool closed = true;
  std::optional<LegConditions> leg;
  double min_transmission = 0.0;          // rad
  double min_link = 0.0, max_link = 0.0;  // m, bounds on a, b, c, d, e
  geometry::Point2 size_center;           // fixed pivots within max_pivot_radius of it
  double max_pivot_radius = 0.0;
  PivotRegion region;
  double min_crank_step = 0.0;            // rad between consecutive targets
  double length_scale = 1.0;              // m, scales distance residuals (path diagonal)
  // Largest range of the timing lag psi_i = x_i - dir (theta_i - theta_0),
  // x_i = 2 pi i / n (closed paths only): the crank's lag behind a uniformly
  // turning carrier, which a timing cam must make up. Its range is the
  // follower amplitude, and a cam exists only for alpha_max above half of it.
  std::optional<double> max_lag_range;    // rad
  // The cam the linkage's timing will need (closed paths only): its
  // conditions at the proxy's points become constraints of the problem.
  std::optional<CamProxy> cam;
  // With a leg: every drawing dimension is made within +- this (m), and the
  // knee must stay off full extension for every machine so made, to first
  // order (the reach plus tolerance times the sum of |dr/dq| over the nine
  // dimensions of geometry/fourbar_dimensions.h, at every crank angle).
  double reach_tolerance = 0.0;
};


// kDistance: Eq. 2.16, the mean squared distance; kSum: the sum of
// distances J itself (the figure the fit is judged by), reached from the
// kDistance optimum by iteratively reweighted Eq. 2.16 (w_i / d_i);
// kJoints: hip and knee z-scores.
enum class Objective { kDistance, kJoints, kSum };
const char* to_string(Objective o);

// A linkage with the crank angle of every target; `direction` is the sense
// in which the crank turns while the targets are visited (+1 CCW, -1 CW).
struct LinkageState {
  geometry::FourBar linkage;
  std::vector<double> theta;
  int direction = 1;
  // Auxiliary variables of the lag-range constraint: lo <= psi_i <= hi.
  double lag_bounds[2] = {0.0, 0.0};
  // The cam proxy's variables (with SynthesisSpec::cam).
  CamProxyState cam;
  // The crank angles at the gait times between the samples where the bands
  // are held (with CamProxy::band_interpolation; auxiliary variables).
  std::vector<double> band_theta;
};

// psi_i of the state (rad), see SynthesisSpec::max_lag_range.
std::vector<double> timing_lag(const SynthesisSpec& spec, const LinkageState& state);

enum class ConstraintSet {
  kLinkageAndOrder,  // crank-rocker, transmission, size, region, order
  kAll,              // plus reach and hip/knee bands at every target
};

// Builds the problem over `state`'s storage (which must outlive it and
// receives the solution). The objective is Eq. 2.16 scaled by 1/length_scale^2
// (kDistance) or the mean squared hip/knee z-score (kJoints, needs leg).
solvers::ConstrainedLeastSquares build_path_problem(const SynthesisSpec& spec, Objective objective,
                                                    ConstraintSet constraints, LinkageState* state);

// Bounds on the crank pivot's coordinate (axis 0: x, 1: y): inside both
// the pivot region and the size box about size_center.
struct PivotBounds {
  double lo = 0.0, hi = 0.0;
};
PivotBounds pivot_bounds(const SynthesisSpec& spec, int axis);

// The parts of build_path_problem that concern one linkage, for problems
// that hold several linkages (one machine at several patient heights):
// its block (bounds: link sizes, pivot placement), and over that block and
// the crank-angle blocks `tb` its residuals (scaled by sqrt(weight)), its
// linkage constraint; and its reach and hip/knee bands (gait paths).
int add_linkage_block(const SynthesisSpec& spec, geometry::FourBar* linkage, solvers::ConstrainedLeastSquares* problem);
void add_linkage_terms(const SynthesisSpec& spec, Objective objective, int lb, const std::vector<int>& tb, int branch,
                       double weight, solvers::ConstrainedLeastSquares* problem);
void add_leg_constraints(const SynthesisSpec& spec, int lb, const std::vector<int>& tb, int branch,
                         solvers::ConstrainedLeastSquares* problem);

// Eq. 2.16: weighted mean squared distance, m^2. NaN if the loop fails to close.
double weighted_mean_square_distance(const SynthesisSpec& spec, const LinkageState& state);
// Mean squared z-score of hip and knee at the targets (NaN if any IK fails).
double mean_square_joint_z(const SynthesisSpec& spec, const LinkageState& state);

}  // namespace synth::problems
