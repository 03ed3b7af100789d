#include "problems/sensing/sensor_placement.h"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "common/input_error.h"
#include "common/units.h"
#include "solvers/constrained_lsq.h"

namespace synth::problems {
namespace {

bool is_calf(const std::string& s) { return s == "calf"; }

PedallingSetup placed(const PedallingSetup& base, const std::string& segment, const double* r) {
  PedallingSetup s = base;
  if (is_calf(segment)) {
    s.params.rc1 = {r[0], r[1]};
    s.params.rc2 = {r[2], r[3]};
  } else {
    s.params.rt1 = {r[0], r[1]};
    s.params.rt2 = {r[2], r[3]};
  }
  return s;
}

double uncertainty_deg(const PedallingSetup& s, const std::string& segment, double th1, const SensorErrorOptions& o) {
  const AngleUncertainty u = linear_uncertainty(s, th1, o);
  return rad_to_deg(is_calf(segment) ? u.calf : u.thigh);
}

// t - S(theta1; r) >= 0.
struct EpigraphRow {
  const PedallingSetup* base;
  std::string segment;
  double theta1;
  SensorErrorOptions error;
  bool operator()(const double* r, const double* t, double* g) const {
    try {
      g[0] = t[0] - uncertainty_deg(placed(*base, segment, r), segment, theta1, error);
    } catch (const InputError&) {
      return false;  // coincident accelerometers
    }
    return std::isfinite(g[0]);
  }
};

struct Separation {
  template <typename T>
  bool operator()(const T* r, T* g) const {
    g[0] = (r[2] - r[0]) * (r[2] - r[0]) + (r[3] - r[1]) * (r[3] - r[1]);
    return true;
  }
};

struct Value {
  template <typename T>
  bool operator()(const T* t, T* out) const {
    out[0] = t[0];
    return true;
  }
};

double worst_case(const PedallingSetup& s, const std::string& segment, const SensorErrorOptions& o, int n) {
  double worst = 0;
  for (int i = 0; i < n; ++i) worst = std::max(worst, uncertainty_deg(s, segment, kTwoPi * i / n, o));
  return worst;
}

}  // namespace

Placement optimize_placement(const PedallingSetup& setup, const PlacementOptions& o) {
  if (!is_calf(o.segment) && o.segment != "thigh") throw InputError("segment", o.segment, "must be calf or thigh");
  const double length = is_calf(o.segment) ? setup.params.calf : setup.params.thigh;
  const double x_lo = -length + o.joint_margin, x_hi = -o.joint_margin;
  if (!(o.joint_margin >= 0) || !(x_lo < x_hi)) throw InputError("joint_margin", std::to_string(o.joint_margin), "leaves no room on the segment");
  if (!(o.y_min <= o.y_max)) throw InputError("offset band (y_min, y_max)", std::to_string(o.y_min), "needs min <= max");
  if (!(o.min_separation > 0) || o.min_separation > x_hi - x_lo) {
    throw InputError("min_separation", std::to_string(o.min_separation), "must be > 0 and fit on the segment");
  }
  Placement best;
  best.segment = o.segment;
  best.max_deg = INFINITY;
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> ux(x_lo, x_hi), uy(o.y_min, o.y_max);
  const geometry::Vec2<double> r1 = is_calf(o.segment) ? setup.params.rc1 : setup.params.rt1;
  const geometry::Vec2<double> r2 = is_calf(o.segment) ? setup.params.rc2 : setup.params.rt2;
  best.reference_max_deg = worst_case(setup, o.segment, o.error, 360);
  for (int start = 0; start < o.starts; ++start) {
    // First start: the setup's own placement clamped into the bounds; then random.
    double r[4] = {std::clamp(r1.x, x_lo, x_hi), std::clamp(r1.y, o.y_min, o.y_max), std::clamp(r2.x, x_lo, x_hi),
                   std::clamp(r2.y, o.y_min, o.y_max)};
    if (start > 0) {
      r[0] = ux(rng);
      r[1] = uy(rng);
      r[2] = ux(rng);
      r[3] = uy(rng);
    }
    if (std::hypot(r[2] - r[0], r[3] - r[1]) < o.min_separation) continue;
    double t[1] = {1.1 * worst_case(placed(setup, o.segment, r), o.segment, o.error, o.crank_samples)};
    solvers::ConstrainedLeastSquares problem;
    const int rb = problem.add_block(r, 4);
    const int tb = problem.add_block(t, 1);
    for (int k : {0, 2}) problem.set_bounds(rb, k, x_lo, x_hi);
    for (int k : {1, 3}) problem.set_bounds(rb, k, o.y_min, o.y_max);
    problem.set_bounds(tb, 0, 0.0, solvers::kUnbounded);
    problem.add_residual(new ceres::AutoDiffCostFunction<Value, 1, 1>(new Value{}), {tb});
    for (int j = 0; j < o.crank_samples; ++j) {
      problem.add_constraint(new ceres::NumericDiffCostFunction<EpigraphRow, ceres::CENTRAL, 1, 4, 1>(
                                 new EpigraphRow{&setup, o.segment, kTwoPi * j / o.crank_samples, o.error}),
                             {rb, tb}, {0.0}, {solvers::kUnbounded});
    }
    problem.add_constraint(new ceres::AutoDiffCostFunction<Separation, 1, 4>(new Separation{}), {rb},
                           {o.min_separation * o.min_separation}, {solvers::kUnbounded});
    solvers::IpoptOptions io;
    io.tolerance = 1e-8;
    io.max_iterations = 300;
    const solvers::SolveResult res = solvers::solve_with_ipopt(problem, io);
    ++best.starts;
    if (!res.converged) continue;
    const double worst = worst_case(placed(setup, o.segment, r), o.segment, o.error, 360);
    if (worst < best.max_deg) {
      best.max_deg = worst;
      best.r1 = {r[0], r[1]};
      best.r2 = {r[2], r[3]};
      best.status = res.status;
    }
  }
  best.outcome = std::isfinite(best.max_deg) ? Outcome::success()
                                             : Outcome::solver_failure("placement optimization: no start converged");
  return best;
}

}  // namespace synth::problems
