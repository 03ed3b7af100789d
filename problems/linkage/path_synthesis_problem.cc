#include "problems/linkage/path_synthesis_problem.h"

#include <ceres/autodiff_cost_function.h>
#include <ceres/sized_cost_function.h>

#include <algorithm>
#include <cmath>

#include "common/units.h"
#include "problems/linkage/motion_bands.h"

namespace synth::problems {

using geometry::FourBarPose;
using geometry::fourbar_pose;
using geometry::kNumFourBarParams;

double LegConditions::max_reach() const {
  return std::min(std::sqrt(geometry::reach2_at_knee(leg, knee_min)), leg.thigh + leg.shank - reach_margin);
}
double LegConditions::knee_floor() const {
  const double c = geometry::knee_cosine(leg, leg.thigh + leg.shank - reach_margin, 0.0);
  return std::max(knee_min, std::acos(std::clamp(c, -1.0, 1.0)));
}
double LegConditions::knee_lower(size_t i) const {
  return std::max(knee_mean[i] - band_sd * knee_sd[i], knee_floor());
}
double LegConditions::knee_upper(size_t i) const {
  return std::min(knee_mean[i] + band_sd * knee_sd[i], deg_to_rad(179.0));
}

const char* to_string(Objective o) {
  switch (o) {
    case Objective::kJoints: return "joints";
    case Objective::kSum: return "sum";
    default: return "distance";
  }
}

namespace {

constexpr int N = kNumFourBarParams;
// A zero SD (allowed in a table) would divide by zero in the z-score objective.
constexpr double kMinSd = 1e-3;
// Constraints are imposed this much inside the true bounds so that a point
// the solver calls feasible (to ~1e-7) passes the exact checks with no slack.
constexpr double kAngleMargin = 1e-5;  // rad
constexpr double kRatioMargin = 1e-6;  // dimensionless (cosines, scaled lengths)
// The bands between the samples are held this much inside (rad) at their
// points, for what a margin may dip between two of them.
constexpr double kBandGridSlack = 2e-4;
constexpr double kBandNear = 0.05;  // rad (2.9 deg)

// Eq. 2.16 as the least squares of Eq. 2.20: the two residuals f_k of
// Eq. 2.21 at one target, their Jacobian (Eq. 2.22) by Ceres' autodiff.
// theta_i is a variable too, so at the optimum dF/dtheta_i = 0, which is
// the normality condition Eq. 2.17 (P_i the foot of the normal from Q_i).
struct DistanceResidual {
  geometry::Point2 q;
  double scale;  // sqrt(w_i / W) / length_scale
  int branch;
  template <typename T>
  bool operator()(const T* p, const T* theta, T* r) const {
    FourBarPose<T> pose;
    if (!fourbar_pose(p, branch, theta[0], &pose)) return false;
    r[0] = scale * (pose.px - q.x);
    r[1] = scale * (pose.py - q.y);
    return true;
  }
};

struct JointResidual {
  geometry::LegLengths leg;
  double cos_floor;
  double hip_mean, hip_sd, knee_mean, knee_sd, scale;
  int branch;
  template <typename T>
  bool operator()(const T* p, const T* theta, T* r) const {
    FourBarPose<T> pose;
    if (!fourbar_pose(p, branch, theta[0], &pose)) return false;
    T hip, knee;
    geometry::leg_inverse_clamped(leg, cos_floor, pose.px, pose.py, &hip, &knee);
    r[0] = scale * (hip - hip_mean) / hip_sd;
    r[1] = scale * (knee - knee_mean) / knee_sd;
    return true;
  }
};

// Outputs: squared reach over (L1 + L2)^2, and hip flexion (rad).
struct LegConstraint {
  geometry::LegLengths leg;
  double cos_floor;
  int branch;
  template <typename T>
  bool operator()(const T* p, const T* theta, T* g) const {
    FourBarPose<T> pose;
    if (!fourbar_pose(p, branch, theta[0], &pose)) return false;
    const double full = leg.thigh + leg.shank;
    g[0] = (pose.px * pose.px + pose.py * pose.py) / (full * full);
    T knee;
    geometry::leg_inverse_clamped(leg, cos_floor, pose.px, pose.py, &g[1], &knee);
    return true;
  }
};

// Output: squared reach over (L1 + L2)^2 at a fixed crank angle, with its
// gradient in closed form (coupler_point_sensitivity): 360 of these are
// evaluated at every iterate, and by the Hessian's differences. Where the
// loop does not close at that angle the linkage constraints are violated
// and restore it; this one then holds (0) rather than fail the evaluation,
// which would stop a solver's step there.
class ReachConstraint : public ceres::SizedCostFunction<1, N> {
 public:
  ReachConstraint(double theta, double full, int branch) : theta_(theta), full_(full), branch_(branch) {}
  bool Evaluate(double const* const* parameters, double* g, double** jacobians) const override {
    const double* p = parameters[0];
    double x = 0, y = 0;
    std::array<double, geometry::kNumDrawingDims> dx, dy;
    const bool closes = geometry::coupler_point_sensitivity(p, branch_, theta_, &x, &y, &dx, &dy);
    const double f2 = full_ * full_;
    g[0] = closes ? (x * x + y * y) / f2 : 0.0;
    if (jacobians && jacobians[0]) {
      double g_q[geometry::kNumDrawingDims];
      for (int k = 0; k < geometry::kNumDrawingDims; ++k) {
        g_q[k] = closes ? 2.0 * (x * dx[static_cast<size_t>(k)] + y * dy[static_cast<size_t>(k)]) / f2 : 0.0;
      }
      geometry::params_gradient_of_dims_gradient(p, g_q, jacobians[0]);
    }
    return true;
  }

 private:
  double theta_, full_;
  int branch_;
};

// Output: the reach plus what a machine within +- tol of every drawing
// dimension can add to it, to first order, over thigh + shank. |s| is
// smoothed as sqrt(s^2 + eps^2), which only overstates it.
struct RobustReachConstraint {
  double theta, full, tol;
  int branch;
  template <typename T>
  bool operator()(const T* p, T* g) const {
    constexpr double kEps = 1e-3;  // m per m
    T x, y;
    std::array<T, geometry::kNumDrawingDims> dx, dy;
    if (!geometry::coupler_point_sensitivity(p, branch, T(theta), &x, &y, &dx, &dy)) {
      g[0] = T(0.0);  // as ReachConstraint
      return true;
    }
    const T r = sqrt(x * x + y * y);
    T worst = r;
    for (int k = 0; k < geometry::kNumDrawingDims; ++k) {
      const T s = (x * dx[static_cast<size_t>(k)] + y * dy[static_cast<size_t>(k)]) / r;
      worst += tol * sqrt(s * s + kEps * kEps);
    }
    g[0] = worst / full;
    return true;
  }
};

// Outputs (see linkage_bounds): cos(mu) at |BD| = d - a and d + a; crank minus
// each other link; squared pivot distances; rocker pivot coordinates.
struct LinkageConstraint {
  double scale;  // length scale
  geometry::Point2 center;
  template <typename T>
  bool operator()(const T* p, T* g) const {
    using std::cos;
    using std::sin;
    const T& a = p[geometry::kCrank];
    const T& b = p[geometry::kCoupler];
    const T& c = p[geometry::kRocker];
    const T& d = p[geometry::kFrame];
    const T near = d - a, far = d + a;
    g[0] = (b * b + c * c - near * near) / (T(2) * b * c);
    g[1] = (b * b + c * c - far * far) / (T(2) * b * c);
    g[2] = (a - b) / scale;
    g[3] = (a - c) / scale;
    g[4] = (a - d) / scale;
    const T ax = p[geometry::kPivotX] - center.x, ay = p[geometry::kPivotY] - center.y;
    const T dx = ax + d * cos(p[geometry::kFrameAngle]);
    const T dy = ay + d * sin(p[geometry::kFrameAngle]);
    g[5] = (ax * ax + ay * ay) / (scale * scale);
    g[6] = (dx * dx + dy * dy) / (scale * scale);
    g[7] = dx + center.x;
    g[8] = dy + center.y;
    return true;
  }
};
constexpr int kLinkageOutputs = 9;

// psi_i - lo and hi - psi_i, psi_i = x_i - dir (theta_i - theta_0).
struct LagConstraint {
  double x, direction;
  template <typename T>
  bool operator()(const T* theta0, const T* theta, const T* bounds, T* g) const {
    const T psi = x - direction * (theta[0] - theta0[0]);
    g[0] = psi - bounds[0];
    g[1] = bounds[1] - psi;
    return true;
  }
};

struct LagRange {
  template <typename T>
  bool operator()(const T* bounds, T* g) const {
    g[0] = bounds[1] - bounds[0];
    return true;
  }
};

struct OrderConstraint {
  double direction;
  template <typename T>
  bool operator()(const T* first, const T* second, T* g) const {
    g[0] = direction * (second[0] - first[0]);
    return true;
  }
};

// phi_j - theta(x_j): zero when the auxiliary crank angle phi_j at gait
// time x_j is where the timing fit through the samples' crank angles puts
// it, theta(x) = theta_0 + d (x - psi(x)), psi(x) = sum_i V_ji psi_i,
// psi_i = x_i - d (theta_i - theta_0). Affine; blocks theta_0 .. theta_{n-1}, phi_j.
class CrankBetweenSamples : public ceres::CostFunction {
 public:
  CrankBetweenSamples(std::shared_ptr<const FollowerInterpolation> f, int point, int crank_direction)
      : f_(std::move(f)), j_(point), d_(crank_direction) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->assign(static_cast<size_t>(f_->samples) + 1, 1);
  }
  bool Evaluate(double const* const* p, double* r, double** jac) const override {
    const int n = f_->samples;
    const double theta0 = p[0][0];
    const double x = kTwoPi * j_ / f_->points;
    double psi = 0, sum = 0;
    for (int i = 1; i < n; ++i) {
      const double v = f_->value[static_cast<size_t>(j_ * n + i)];
      psi += v * (kTwoPi * i / n - d_ * (p[i][0] - theta0));
      sum += v;
      if (jac && jac[i]) jac[i][0] = -v;
    }
    r[0] = p[n][0] - theta0 - d_ * (x - psi);
    if (jac && jac[0]) jac[0][0] = sum - 1.0;
    if (jac && jac[n]) jac[n][0] = 1.0;
    return true;
  }

 private:
  std::shared_ptr<const FollowerInterpolation> f_;
  int j_, d_;
};

}  // namespace

int add_linkage_block(const SynthesisSpec& spec, geometry::FourBar* linkage, solvers::ConstrainedLeastSquares* problem) {
  const int lb = problem->add_block(linkage->p.data(), N);
  for (int k : {geometry::kCrank, geometry::kCoupler, geometry::kRocker, geometry::kFrame,
                geometry::kPointDistance}) {
    problem->set_bounds(lb, k, spec.min_link, spec.max_link);
  }
  for (int axis : {0, 1}) {
    const PivotBounds b = pivot_bounds(spec, axis);
    problem->set_bounds(lb, axis == 0 ? geometry::kPivotX : geometry::kPivotY, b.lo, b.hi);
  }
  return lb;
}

PivotBounds pivot_bounds(const SynthesisSpec& spec, int axis) {
  const double r = spec.max_pivot_radius;
  if (axis == 0) return {std::max(spec.region.x_min, spec.size_center.x - r), std::min(spec.region.x_max, spec.size_center.x + r)};
  return {std::max(spec.region.y_min, spec.size_center.y - r), std::min(spec.region.y_max, spec.size_center.y + r)};
}

namespace {
// Clamped short of full extension even with no knee margin (the CLI asks
// for one): acos has an infinite slope at 1.
double cos_knee_floor(const SynthesisSpec& spec) {
  constexpr double kMinKneeClamp = 1e-3;  // rad
  return spec.leg ? std::cos(std::max(spec.leg->knee_floor(), kMinKneeClamp) * 0.5) : 1.0;
}
}  // namespace

void add_linkage_terms(const SynthesisSpec& spec, Objective objective, int lb, const std::vector<int>& tb, int branch,
                       double weight, solvers::ConstrainedLeastSquares* problem) {
  using ceres::AutoDiffCostFunction;
  const size_t n = spec.targets.size();
  double wsum = 0.0;
  for (double w : spec.weights) wsum += w;
  const bool joints = objective == Objective::kJoints && spec.leg.has_value();
  const double cos_floor = cos_knee_floor(spec);
  for (size_t i = 0; i < n; ++i) {
    if (joints) {
      const LegConditions& L = *spec.leg;
      problem->add_residual(
          new AutoDiffCostFunction<JointResidual, 2, N, 1>(new JointResidual{
              L.leg, cos_floor, L.hip_mean[i], std::max(L.hip_sd[i], kMinSd), L.knee_mean[i],
              std::max(L.knee_sd[i], kMinSd),
              std::sqrt(weight / (2.0 * static_cast<double>(n))), branch}),
          {lb, tb[i]});
    } else {
      problem->add_residual(
          new AutoDiffCostFunction<DistanceResidual, 2, N, 1>(new DistanceResidual{
              spec.targets[i], std::sqrt(weight * spec.weights[i] / wsum) / spec.length_scale, branch}),
          {lb, tb[i]});
    }
  }

  const double cmu = std::cos(spec.min_transmission) - kRatioMargin;
  const double r2max = spec.max_pivot_radius * spec.max_pivot_radius / (spec.length_scale * spec.length_scale);
  const double inf = solvers::kUnbounded;
  const double edge = kRatioMargin * spec.length_scale;  // m, inside the pivot region's edges
  problem->add_constraint(
      new AutoDiffCostFunction<LinkageConstraint, kLinkageOutputs, N>(
          new LinkageConstraint{spec.length_scale, spec.size_center}),
      {lb}, {-inf, -cmu, -inf, -inf, -inf, -inf, -inf, spec.region.x_min + edge, spec.region.y_min + edge},
      {cmu, inf, -kRatioMargin, -kRatioMargin, -kRatioMargin, r2max - kRatioMargin, r2max - kRatioMargin,
       spec.region.x_max - edge, spec.region.y_max - edge});
}

void add_leg_constraints(const SynthesisSpec& spec, int lb, const std::vector<int>& tb, int branch,
                         solvers::ConstrainedLeastSquares* problem) {
  using ceres::AutoDiffCostFunction;
  const size_t n = spec.targets.size();
  const double cos_floor = cos_knee_floor(spec);
  if (spec.leg) {
    const LegConditions& L = *spec.leg;
    const double full2 = std::pow(L.leg.thigh + L.leg.shank, 2);
    for (size_t i = 0; i < n; ++i) {
      problem->add_constraint(
          new AutoDiffCostFunction<LegConstraint, 2, N, 1>(new LegConstraint{L.leg, cos_floor, branch}),
          {lb, tb[i]},
          {geometry::reach2_at_knee(L.leg, L.knee_upper(i) - kAngleMargin) / full2, L.hip_lower(i) + kAngleMargin},
          {geometry::reach2_at_knee(L.leg, L.knee_lower(i) + kAngleMargin) / full2, L.hip_upper(i) - kAngleMargin});
    }
    // Between the targets too: the crank passes every angle once a cycle.
    const double full = L.leg.thigh + L.leg.shank;
    const double bound = std::pow(L.max_reach() - kReachGridSlack * full, 2) / full2;
    for (int k = 0; k < kReachConstraintPoints; ++k) {
      problem->add_constraint(new ReachConstraint(kTwoPi * k / kReachConstraintPoints, full, branch), {lb},
                              {-solvers::kUnbounded}, {bound});
      if (spec.reach_tolerance > 0) {
        problem->add_constraint(new AutoDiffCostFunction<RobustReachConstraint, 1, N>(new RobustReachConstraint{
                                    kTwoPi * k / kReachConstraintPoints, full, spec.reach_tolerance, branch}),
                                {lb}, {-solvers::kUnbounded}, {1.0 - kReachGridSlack});
      }
    }
  }
}

namespace {

// The hip and knee bands at the gait times between the samples, each on an
// auxiliary crank angle tied to the samples' by the timing fit.
void add_band_constraints(const SynthesisSpec& spec, int lb, const std::vector<int>& tb, LinkageState* state,
                          solvers::ConstrainedLeastSquares* problem) {
  using ceres::AutoDiffCostFunction;
  const LegConditions& L = *spec.leg;
  const std::shared_ptr<const FollowerInterpolation>& f = spec.cam->band_interpolation;
  const int per = f->points / f->samples;
  const double full2 = std::pow(L.leg.thigh + L.leg.shank, 2);
  const double margin = kAngleMargin + kBandGridSlack - spec.cam->band_relaxation;
  const CrankOfTime crank = fitted_crank_of_time(spec, *state);
  // Only the points whose margin at the start is within kBandNear of a bound
  // carry it: most of the band is far from the motion.
  std::vector<int> points;
  std::vector<double> start;
  for (int j = 0; j < f->points; ++j) {
    if (j % per == 0) continue;  // a sample: held by its own crank angle
    const double x = 360.0 * j / f->points, phi = crank(x);
    geometry::Point2 ankle;
    double hip = 0, knee = 0;
    if (geometry::coupler_point(state->linkage, phi, &ankle.x, &ankle.y) && hip_knee_margins(L, ankle, x, &hip, &knee) &&
        std::min(hip, knee) > kBandNear) {
      continue;
    }
    points.push_back(j);
    start.push_back(phi);
  }
  state->band_theta = start;
  for (size_t k = 0; k < points.size(); ++k) {
    const int j = points[k];
    const int pb = problem->add_block(&state->band_theta[k], 1);
    std::vector<int> blocks = tb;
    blocks.push_back(pb);
    problem->add_constraint(new CrankBetweenSamples(f, j, state->direction), blocks, {0.0}, {0.0}, true);
    const BandEdges b = band_edges_at(L, 360.0 * j / f->points);
    // A relaxed band (margin < 0) stops at full extension and full flexion:
    // the reach is quadratic in the knee there, and the reach constraints hold the floor.
    const double knee_lo = std::max(0.0, std::max(b.knee_lo, L.knee_floor()) + margin);
    const double knee_hi = std::min(kPi, std::min(b.knee_hi, deg_to_rad(179.0)) - margin);
    problem->add_constraint(
        new AutoDiffCostFunction<LegConstraint, 2, N, 1>(new LegConstraint{L.leg, cos_knee_floor(spec), state->linkage.branch}),
        {lb, pb}, {geometry::reach2_at_knee(L.leg, knee_hi) / full2, b.hip_lo + margin},
        {geometry::reach2_at_knee(L.leg, knee_lo) / full2, b.hip_hi - margin});
  }
}

}  // namespace

solvers::ConstrainedLeastSquares build_path_problem(const SynthesisSpec& spec, Objective objective,
                                                    ConstraintSet constraints, LinkageState* state) {
  using ceres::AutoDiffCostFunction;
  const size_t n = spec.targets.size();
  solvers::ConstrainedLeastSquares problem;
  const int lb = add_linkage_block(spec, &state->linkage, &problem);
  std::vector<int> tb(n);
  for (size_t i = 0; i < n; ++i) tb[i] = problem.add_block(&state->theta[i], 1);
  add_linkage_terms(spec, objective, lb, tb, state->linkage.branch, 1.0, &problem);

  const double inf = solvers::kUnbounded;
  const double dir = static_cast<double>(state->direction);
  for (size_t i = 0; i + 1 < n; ++i) {
    problem.add_constraint(new AutoDiffCostFunction<OrderConstraint, 1, 1, 1>(new OrderConstraint{dir}),
                           {tb[i], tb[i + 1]}, {spec.min_crank_step + kAngleMargin}, {inf});
  }
  // Once round the crank at most: the last target stops short of the first.
  problem.add_constraint(new AutoDiffCostFunction<OrderConstraint, 1, 1, 1>(new OrderConstraint{dir}),
                         {tb[0], tb[n - 1]}, {-inf}, {kTwoPi - spec.min_crank_step - kAngleMargin});

  if (spec.max_lag_range && spec.closed) {
    const std::vector<double> psi = timing_lag(spec, *state);
    state->lag_bounds[0] = *std::min_element(psi.begin(), psi.end());
    state->lag_bounds[1] = *std::max_element(psi.begin(), psi.end());
    const int bb = problem.add_block(state->lag_bounds, 2);
    for (size_t i = 1; i < n; ++i) {
      problem.add_constraint(new AutoDiffCostFunction<LagConstraint, 2, 1, 1, 2>(new LagConstraint{
                                 kTwoPi * static_cast<double>(i) / static_cast<double>(n), dir}),
                             {tb[0], tb[i], bb}, {0.0, 0.0}, {inf, inf});
    }
    // psi_0 = 0 lies within the bounds too.
    problem.set_bounds(bb, 0, -inf, 0.0);
    problem.set_bounds(bb, 1, 0.0, inf);
    problem.add_constraint(new AutoDiffCostFunction<LagRange, 1, 2>(new LagRange{}), {bb}, {-inf},
                           {*spec.max_lag_range - kAngleMargin});
  }

  if (constraints == ConstraintSet::kAll && spec.cam && spec.closed) {
    add_cam_conditions(*spec.cam, tb, state->theta, state->direction, &state->cam, &problem);
  }
  if (constraints == ConstraintSet::kAll) {
    add_leg_constraints(spec, lb, tb, state->linkage.branch, &problem);
    if (spec.leg && spec.closed && spec.cam && spec.cam->band_interpolation) add_band_constraints(spec, lb, tb, state, &problem);
  }
  return problem;
}

std::vector<double> timing_lag(const SynthesisSpec& spec, const LinkageState& s) {
  std::vector<double> psi;
  const double n = static_cast<double>(spec.targets.size());
  for (size_t i = 0; i < s.theta.size(); ++i) {
    psi.push_back(kTwoPi * static_cast<double>(i) / n - s.direction * (s.theta[i] - s.theta[0]));
  }
  return psi;
}

double weighted_mean_square_distance(const SynthesisSpec& spec, const LinkageState& s) {
  double sum = 0.0, wsum = 0.0;
  for (size_t i = 0; i < spec.targets.size(); ++i) {
    FourBarPose<double> pose;
    if (!fourbar_pose(s.linkage.p.data(), s.linkage.branch, s.theta[i], &pose)) return std::nan("");
    const double dx = pose.px - spec.targets[i].x, dy = pose.py - spec.targets[i].y;
    sum += spec.weights[i] * (dx * dx + dy * dy);
    wsum += spec.weights[i];
  }
  return sum / wsum;
}

double mean_square_joint_z(const SynthesisSpec& spec, const LinkageState& s) {
  if (!spec.leg) return std::nan("");
  const LegConditions& L = *spec.leg;
  double sum = 0.0;
  for (size_t i = 0; i < spec.targets.size(); ++i) {
    FourBarPose<double> pose;
    double hip = 0, knee = 0;
    if (!fourbar_pose(s.linkage.p.data(), s.linkage.branch, s.theta[i], &pose) ||
        !geometry::leg_inverse(L.leg, pose.px, pose.py, &hip, &knee)) {
      return std::nan("");
    }
    sum += std::pow((hip - L.hip_mean[i]) / std::max(L.hip_sd[i], kMinSd), 2) +
           std::pow((knee - L.knee_mean[i]) / std::max(L.knee_sd[i], kMinSd), 2);
  }
  return sum / (2.0 * static_cast<double>(spec.targets.size()));
}

}  // namespace synth::problems
