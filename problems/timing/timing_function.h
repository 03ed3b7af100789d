#pragma once
// Timing function of the crank (dissertation §3.4): y(x), the crank
// rotation from theta_ref (deg) at gait time x (deg of the cycle), fitted to
// the discrete timing map with y(0) = 0, y(360) = 360 and equal derivatives
// across the seam, over a range of degrees; each degree judged by the hip
// and knee it produces (Eq. 3.24). Degrees in and out: the source tables
// and the users quote the fit in degrees.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "geometry/fourbar.h"
#include "geometry/function_basis.h"
#include "geometry/leg.h"
#include "problems/gait/cycle_fit.h"
#include "problems/timing/timing_map.h"

namespace synth::problems {

enum class TimingBasis { kPolynomial, kFourier };
const char* to_string(TimingBasis b);
geometry::BasisKind basis_kind(TimingBasis b);

struct DegreeRange {
  int lo = 5, hi = 20;
  // A default range (not given by the user) starts at the lowest degree the
  // seam conditions allow, if that is above lo.
  bool given = false;
};

// What the timing is judged against: the linkage, the leg and the
// normative hip and knee means (rad) at each distinct gait sample.
struct TimingContext {
  geometry::FourBar linkage;
  geometry::LegLengths leg;
  std::vector<geometry::Point2> targets;
  std::vector<double> hip_mean, knee_mean;
  std::vector<double> hip_sd, knee_sd;
  // The linkage design's own crank angles (rad) and direction, when known.
  std::vector<double> design_theta;
  int design_direction = 0;
};

// Hip and knee against the normative means when the crank is put where a
// function of gait time says, at every sample of the closed cycle.
struct JointFit {
  double hip_F_deg2 = 0, knee_F_deg2 = 0;  // Eq. 3.24
  int ik_failures = 0;
  std::vector<double> hip_deg, knee_deg;   // NaN where IK fails
  double total() const { return hip_F_deg2 + knee_F_deg2; }
};
// crank_out(x) gives the crank rotation from theta_ref (deg) at gait time x (deg).
JointFit joint_fit(const TimingContext& ctx, const TimingMap& map, const std::function<double(double)>& crank_out);

struct DegreeRow {
  int degree = 0;
  bool ok = false;
  std::string message;  // why the fit failed
  double objective_deg2 = 0;   // Eq. 3.6 (or Eq. 3.38 for the follower)
  double seam_residual = 0;
  double condition = 0;
  bool rejected = false;  // fails the sweep's own acceptance test (the follower: dips below zero)
  JointFit joints;
};

// Index of the row with the smallest hip + knee F (no IK failures first,
// then rows not rejected); -1 if none is usable.
int select_by_joints(const std::vector<DegreeRow>& rows);

// One fit per degree of the range (and of `degree` if outside it), each
// judged by `judge`; the pick is `degree` or else select_by_joints. Checks
// the degrees against what the spec supports (InputError naming the
// option's key: `field_prefix` + "degree" or + "degree_range", the prefix
// "" or "follower_") and throws InfeasibleError if the picked fit failed.
struct DegreeSweep {
  std::vector<DegreeRow> table;
  std::vector<CycleFit> fits;
  int pick = -1;
  std::string selection;
};
DegreeSweep sweep_degrees(const DegreeRange& range, std::optional<int> degree, const std::string& field_prefix,
                          const std::function<CycleFitSpec(int)>& spec,
                          const std::function<JointFit(const geometry::FittedFunction&)>& judge,
                          const std::function<bool(const geometry::FittedFunction&)>& reject = nullptr);

struct TimingOptions {
  TimingBasis basis = TimingBasis::kPolynomial;
  DegreeRange range;
  std::optional<int> degree;  // overrides the selection
  int continuity = 1;
};

struct TimingResult {
  TimingMap map;
  std::vector<DegreeRow> table;
  int degree = 0;
  std::string selection;  // why this degree
  CycleFit fit;
  JointFit joints;           // at the selected degree
  // With continuity > 1: F of the continuity-1 fit at the same degree (the price is the difference).
  std::optional<double> c1_objective_deg2;
  // Smallest slope y' over the cycle (dense): below 0 the crank turns back.
  double min_slope = 0, min_slope_at_deg = 0;
  JointFit discrete_joints;  // crank exactly at the matched angles (the best any timing can do)
};

// The fit spec of the timing map (for a given degree).
CycleFitSpec timing_fit_spec(const TimingMap& map, const TimingOptions& o, int degree);

// Throws synth::InputError for a degree or range the data cannot support.
TimingResult fit_timing(const TimingContext& ctx, const TimingMap& map, const TimingOptions& o);

}  // namespace synth::problems
