// Timing stage: cycle fits, the discrete timing map, the timing function,
// the follower profile and the gear train.
#include <cmath>
#include <random>

#include <Eigen/Dense>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/read_file.h"
#include "common/units.h"
#include "problems/gait/cycle_fit.h"
#include "problems/timing/follower_profile.h"
#include "problems/timing/gear_train.h"
#include "problems/linkage/linkage_json.h"
#include "problems/timing/timing_function.h"
#include "problems/timing/timing_json.h"
#include "problems/timing/timing_map.h"
#include "synth/commands/timing_command.h"

namespace synth::problems {
namespace {

const std::string kFixture = std::string(SYNTH_TEST_DATA) + "/linkage-H1.75.json";

std::vector<double> grid(int n) {
  std::vector<double> x;
  for (int i = 0; i <= n; ++i) x.push_back(360.0 * i / n);
  return x;
}

CycleFitSpec timing_spec(geometry::BasisKind basis, int degree, const std::vector<double>& x,
                         const std::vector<double>& y) {
  CycleFitSpec s;
  s.basis = basis;
  s.degree = degree;
  s.x = x;
  s.value = y;
  s.start_value = 0.0;
  s.end_value = 360.0;
  return s;
}

// y = x + s^2 (1 - s)^2 (40 + 120 s - 80 s^2), s = x / 360: degree 6, and
// y(0) = 0, y(360) = 360, y'(0) = y'(360) = 1 hold exactly.
double known_timing(double x) {
  const double s = x / 360.0;
  return x + s * s * (1 - s) * (1 - s) * (40 + 120 * s - 80 * s * s);
}

TEST(CycleFit, RecoversAKnownPolynomialExactly) {
  const std::vector<double> x = grid(50);
  std::vector<double> y;
  for (double v : x) y.push_back(known_timing(v));
  for (int n = 6; n <= 16; ++n) {
    const CycleFit f = fit_cycle(timing_spec(geometry::BasisKind::kChebyshev, n, x, y));
    ASSERT_TRUE(f.ok) << f.message;
    EXPECT_LT(f.objective, 1e-18) << "degree " << n;
    for (double v = 0; v <= 360; v += 3.7) EXPECT_NEAR(f.function(v), known_timing(v), 1e-9) << "degree " << n;
  }
  // One degree short it cannot.
  EXPECT_GT(fit_cycle(timing_spec(geometry::BasisKind::kChebyshev, 5, x, y)).objective, 1e-6);
}

std::vector<double> noisy_timing(const std::vector<double>& x, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 2.0);
  std::vector<double> y;
  for (double v : x) y.push_back(v + 25.0 * std::sin(deg_to_rad(v)) * std::sin(deg_to_rad(v / 2)) + noise(rng));
  y.front() = 0.0;
  y.back() = 360.0;
  return y;
}

TEST(CycleFit, ChebyshevAndMonomialBasesGiveTheSameFunctionAtLowDegree) {
  const std::vector<double> x = grid(50), y = noisy_timing(x, 5);
  for (int n = 3; n <= 8; ++n) {
    const CycleFit c = fit_cycle(timing_spec(geometry::BasisKind::kChebyshev, n, x, y));
    const CycleFit m = fit_cycle(timing_spec(geometry::BasisKind::kMonomial, n, x, y));
    ASSERT_TRUE(c.ok && m.ok);
    EXPECT_NEAR(c.objective, m.objective, 1e-9 * c.objective);
    for (double v = 0; v <= 360; v += 5) EXPECT_NEAR(c.function(v), m.function(v), 1e-8) << "degree " << n;
  }
}

TEST(CycleFit, ObjectiveNeverRisesOverNestedSpaces) {
  const std::vector<double> x = grid(50), y = noisy_timing(x, 11);
  for (int k = 1; k <= 3; ++k) {
    double previous = INFINITY;
    CycleFitSpec s = timing_spec(geometry::BasisKind::kChebyshev, 3, x, y);
    s.continuity = k;
    for (int n = min_cycle_degree(s); n <= 40; ++n) {
      s.degree = n;
      const CycleFit f = fit_cycle(s);
      ASSERT_TRUE(f.ok) << f.message << " degree " << n;
      EXPECT_LE(f.objective, previous * (1 + 1e-9) + 1e-12) << "continuity " << k << " degree " << n;
      EXPECT_LT(f.seam_residual, 1e-9) << "continuity " << k << " degree " << n;
      previous = f.objective;
    }
  }
}

TEST(CycleFit, HigherContinuityHoldsAtTheSeamAndCostsObjective) {
  const std::vector<double> x = grid(50), y = noisy_timing(x, 2);
  CycleFitSpec s = timing_spec(geometry::BasisKind::kChebyshev, 12, x, y);
  const CycleFit c1 = fit_cycle(s);
  s.continuity = 2;
  const CycleFit c2 = fit_cycle(s);
  s.continuity = 3;
  const CycleFit c3 = fit_cycle(s);
  ASSERT_TRUE(c1.ok && c2.ok && c3.ok);
  for (int k = 1; k <= 2; ++k) EXPECT_NEAR(c2.function(0.0, k), c2.function(360.0, k), 1e-9);
  for (int k = 1; k <= 3; ++k) EXPECT_NEAR(c3.function(0.0, k), c3.function(360.0, k), 1e-9);
  EXPECT_GT(std::abs(c1.function(0.0, 2) - c1.function(360.0, 2)), 1e-6);  // not imposed, not met by chance
  EXPECT_GE(c2.objective, c1.objective);
  EXPECT_GE(c3.objective, c2.objective);
}

TEST(CycleFit, FourierRecoversAPeriodicDeviationAndMeetsTheSeamByConstruction) {
  const std::vector<double> x = grid(50);
  auto truth = [](double v) {
    const double a = deg_to_rad(v);
    return v + 5 * std::sin(a) + 3 * (std::cos(2 * a) - 1);
  };
  std::vector<double> y;
  for (double v : x) y.push_back(truth(v));
  const CycleFit f = fit_cycle(timing_spec(geometry::BasisKind::kFourier, 4, x, y));
  ASSERT_TRUE(f.ok) << f.message;
  for (double v = 0; v <= 360; v += 7) EXPECT_NEAR(f.function(v), truth(v), 1e-9);
  for (int k = 1; k <= 3; ++k) EXPECT_NEAR(f.function(0.0, k), f.function(360.0, k), 1e-9);
}

TEST(CycleFit, DegreeBoundsFollowTheConditionsAndSamples) {
  const std::vector<double> x = grid(50), y = noisy_timing(x, 1);
  CycleFitSpec s = timing_spec(geometry::BasisKind::kChebyshev, 5, x, y);
  EXPECT_EQ(min_cycle_degree(s), 3);
  EXPECT_EQ(max_cycle_degree(s), 50);
  s.start_slope = 0.0;
  s.continuity = 2;
  EXPECT_EQ(min_cycle_degree(s), 5);
  EXPECT_THROW(require_supported_degree(s, "--degree", 4), InputError);
  s.basis = geometry::BasisKind::kFourier;
  EXPECT_EQ(max_cycle_degree(s), 24);  // 50 distinct points of the cycle: 2 m + 1 <= 50
}

// --- the stage on the shipped H = 1.75 m linkage ---------------------------

TimingContext fixture_context() {
  return timing_context_from_linkage(read_text_file(kFixture, "fixture"), kFixture, "", nullptr);
}

TEST(TimingMap, MatchedPointsAreOrderedClosestPoints) {
  const TimingContext ctx = fixture_context();
  const TimingMap map = timing_map(ctx.linkage, ctx.targets);
  const nlohmann::json doc = nlohmann::json::parse(read_text_file(kFixture, "fixture"));
  EXPECT_EQ(map.direction > 0 ? "ccw" : "cw", doc.at("crank_direction").get<std::string>());
  ASSERT_EQ(map.x_deg.size(), 51u);
  EXPECT_DOUBLE_EQ(map.crank_out_deg.front(), 0.0);
  EXPECT_DOUBLE_EQ(map.crank_out_deg.back(), 360.0);
  for (size_t i = 1; i < map.crank_out_deg.size(); ++i) EXPECT_GT(map.crank_out_deg[i], map.crank_out_deg[i - 1]);
  for (size_t i = 0; i < ctx.targets.size(); ++i) {
    double x, y, dx, dy;
    ASSERT_TRUE(geometry::coupler_point(ctx.linkage, map.theta[i], &x, &y, &dx, &dy));
    // Normality (Eq. 2.17): the offset to the target is orthogonal to the curve.
    const double ex = x - ctx.targets[i].x, ey = y - ctx.targets[i].y;
    EXPECT_LT(std::abs(ex * dx + ey * dy), 1e-9 * std::hypot(dx, dy)) << "target " << i;
    // No farther than the design's own point for that target.
    EXPECT_LE(map.distance[i], doc.at("targets")[i].at("distance_m").get<double>() + 1e-9) << "target " << i;
  }
}

TEST(TimingFunction, DefaultLinkageSweepIsMonotoneAndMeetsTheSeam) {
  const TimingContext ctx = fixture_context();
  const TimingMap map = timing_map(ctx.linkage, ctx.targets);
  const TimingResult t = fit_timing(ctx, map, TimingOptions{});
  ASSERT_EQ(t.table.size(), 16u);
  for (size_t i = 0; i < t.table.size(); ++i) {
    ASSERT_TRUE(t.table[i].ok);
    EXPECT_LT(t.table[i].seam_residual, 1e-9);
    if (i > 0) {
      EXPECT_LE(t.table[i].objective_deg2, t.table[i - 1].objective_deg2 * (1 + 1e-9));
    }
  }
  const geometry::FittedFunction& y = t.fit.function;
  EXPECT_NEAR(y(0.0), 0.0, 1e-9);
  EXPECT_NEAR(y(360.0), 360.0, 1e-9);
  EXPECT_NEAR(y(0.0, 1), y(360.0, 1), 1e-9);
  // Better than the dissertation's best (Tables 3.2-3.3, n = 11: 93.3 and 388 deg^2).
  EXPECT_EQ(t.joints.ik_failures, 0);
  EXPECT_LT(t.joints.hip_F_deg2, 93.3);
  EXPECT_LT(t.joints.knee_F_deg2, 388.0);
  // The selection is the best of its table.
  for (const DegreeRow& r : t.table) {
    if (r.joints.ik_failures == 0) {
      EXPECT_GE(r.joints.total(), t.joints.total() - 1e-12);
    }
  }
}

TEST(TimingFunction, ContinuityTwoEqualisesTheSecondDerivative) {
  const TimingContext ctx = fixture_context();
  const TimingMap map = timing_map(ctx.linkage, ctx.targets);
  TimingOptions o;
  o.degree = 14;
  const TimingResult c1 = fit_timing(ctx, map, o);
  o.continuity = 2;
  const TimingResult c2 = fit_timing(ctx, map, o);
  EXPECT_NEAR(c2.fit.function(0.0, 2), c2.fit.function(360.0, 2), 1e-9);
  EXPECT_GE(c2.fit.objective, c1.fit.objective);
}

TEST(FollowerProfile, PsiPipelineOnASyntheticProfile) {
  // psi(x) = A (1 - cos(w (x - r))) / 2 - m with psi(0) = 0: minimum -m at x = r.
  const double A = 60.0, r = 20.0, m = A * (1 - std::cos(deg_to_rad(r))) / 2;
  auto psi = [&](double x) { return A * (1 - std::cos(deg_to_rad(x - r))) / 2 - m; };
  TimingContext ctx = fixture_context();
  TimingMap map;
  map.theta_ref = 0.0;
  map.direction = 1;
  map.x_deg = grid(50);
  for (double x : map.x_deg) map.crank_out_deg.push_back(x - psi(x));
  map.crank_out_deg.back() = 360.0;
  map.theta.assign(50, 0.0);
  map.distance.assign(50, 0.0);
  TimingOptions to;
  to.basis = TimingBasis::kFourier;
  to.degree = 3;
  const TimingResult t = fit_timing(ctx, map, to);
  FollowerOptions fo;
  fo.basis = TimingBasis::kFourier;
  fo.degree = 2;
  const FollowerResult f = fit_follower(ctx, t, fo);
  EXPECT_NEAR(f.rotation_deg, r, 1e-6);
  EXPECT_NEAR(f.shift_deg, m, 1e-9);
  EXPECT_NEAR(f.fit.amplitude_deg, A, 1e-9);
  EXPECT_NEAR(f.fit.min_deg, 0.0, 1e-9);
  EXPECT_LT(f.fit.max_fit_error_deg, 1e-8);
  EXPECT_NEAR(f.fit.start_crank_lead_deg, 0.0, 1e-8);
  EXPECT_NEAR(std::remainder(f.fit.gait_start_x_deg, 360.0), 0.0, 1e-6);
  ASSERT_EQ(f.samples.size(), 50u);
  for (const FollowerSample& s : f.samples) {
    EXPECT_NEAR(s.value_deg, A * (1 - std::cos(deg_to_rad(s.cam_deg))) / 2, 1e-8);
  }
  // The crank the cam produces is the timing it was built from.
  for (double x = 0; x < 360; x += 9) EXPECT_NEAR(f.crank_out(f.fit.fit.function, x), x - psi(x), 1e-8);
}

TEST(FollowerProfile, DefaultLinkageHasNoNegativeExcursion) {
  const TimingContext ctx = fixture_context();
  const TimingMap map = timing_map(ctx.linkage, ctx.targets);
  const TimingResult t = fit_timing(ctx, map, TimingOptions{});
  FollowerOptions fo;
  fo.pin_start_weight = 100.0;
  const FollowerResult f = fit_follower(ctx, t, fo);
  EXPECT_GE(f.shift_deg, 0.0);
  EXPECT_GE(f.fit.min_deg, -1e-9);
  EXPECT_GT(f.fit.amplitude_deg, 40.0);
  EXPECT_LT(f.fit.fit.seam_residual, 1e-9);
  EXPECT_NEAR(f.fit.fit.function(0.0, 1), 0.0, 1e-9);
  EXPECT_NEAR(f.fit.fit.function(360.0, 1), 0.0, 1e-9);
  for (size_t i = 1; i < f.table.size(); ++i) {
    EXPECT_LE(f.table[i].objective_deg2, f.table[i - 1].objective_deg2 * (1 + 1e-9));
  }
  ASSERT_TRUE(f.pinned.has_value());
  // Pinning buys a smaller miss at the gait start for a larger miss overall.
  EXPECT_LE(std::abs(f.pinned->start_crank_lead_deg), std::abs(f.fit.start_crank_lead_deg) + 1e-12);
  EXPECT_GE(f.pinned->objective_unpinned_deg2, f.fit.objective_unpinned_deg2 - 1e-12);
}

TEST(GearTrain, ReproducesTable3_4) {
  const std::vector<GearOption> g = gear_options(+1);
  ASSERT_EQ(g.size(), 2u);
  // CCW relative rotation: omega_cam = 2, Ns/Np = -1 (opposite directions).
  EXPECT_EQ(g[0].cam_relative, 1);
  EXPECT_DOUBLE_EQ(g[0].cam_speed, 2.0);
  EXPECT_DOUBLE_EQ(g[0].ns_over_np, -1.0);
  EXPECT_FALSE(g[0].pulleys_possible);
  // CW: the cam keeps a stationary orientation, Ns/Np = +1; an open belt does it.
  EXPECT_EQ(g[1].cam_relative, -1);
  EXPECT_DOUBLE_EQ(g[1].cam_speed, 0.0);
  EXPECT_DOUBLE_EQ(g[1].ns_over_np, 1.0);
  EXPECT_TRUE(g[1].pulleys_possible);
  // A CW crank mirrors it: the cam turning with the carrier needs the belt.
  const std::vector<GearOption> m = gear_options(-1);
  EXPECT_DOUBLE_EQ(m[0].cam_speed, 0.0);
  EXPECT_DOUBLE_EQ(m[0].ns_over_np, 1.0);
  EXPECT_DOUBLE_EQ(m[1].cam_speed, -2.0);
  EXPECT_DOUBLE_EQ(m[1].ns_over_np, -1.0);
}

}  // namespace
}  // namespace synth::problems

namespace synth::problems {
namespace {

TEST(TimingJson, FunctionRoundTripsAndBadFieldsAreNamed) {
  geometry::FittedFunction f;
  f.basis = geometry::FunctionBasis(geometry::BasisKind::kChebyshev, 3, 0.0, 360.0);
  f.coefficients = {1.0, -2.0, 0.5, 0.25};
  f.slope = 0.0;
  const geometry::FittedFunction g = function_from_json(function_to_json(f), "fit");
  for (double x = 0; x <= 360; x += 30) {
    for (int k = 0; k <= 3; ++k) EXPECT_DOUBLE_EQ(g(x, k), f(x, k));
  }
  nlohmann::json j = function_to_json(f);
  j["coefficients"].push_back(1.0);
  try {
    function_from_json(j, "follower.function");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "follower.function.coefficients");
  }
}

}  // namespace
}  // namespace synth::problems

namespace synth::problems {
namespace {

// The dissertation's App. B method: a_2..a_{n-1} from the normal equations
// x = B^-1 d (Eq. 3.23) in the monomial basis of s = x / 360. Returns F.
double appendix_b_objective(const TimingMap& map, int n) {
  const size_t N = map.x_deg.size();
  auto b = [&](int i, double s) { return (-double(i) / n) * std::pow(s, n) + std::pow(s, i) + (double(i - n) / n) * s; };
  Eigen::MatrixXd B = Eigen::MatrixXd::Zero(n - 2, n - 2);
  Eigen::VectorXd d = Eigen::VectorXd::Zero(n - 2);
  for (size_t j = 1; j + 1 < N; ++j) {
    const double s = map.x_deg[j] / 360.0, c = 360.0 * s;
    for (int k = 2; k < n; ++k) {
      d(k - 2) += (map.crank_out_deg[j] - c) * b(k, s);
      for (int i = 2; i < n; ++i) B(k - 2, i - 2) += b(i, s) * b(k, s);
    }
  }
  const Eigen::VectorXd a = B.inverse() * d;
  double F = 0;
  for (size_t j = 0; j < N; ++j) {
    const double s = map.x_deg[j] / 360.0;
    double y = 360.0 * s;
    for (int i = 2; i < n; ++i) y += a(i - 2) * b(i, s);
    F += (y - map.crank_out_deg[j]) * (y - map.crank_out_deg[j]);
  }
  return F;
}

TEST(TimingFunction, NormalEquationsOfAppendixBDegradeWhereTheOrthogonalSolverDoesNot) {
  const TimingContext ctx = fixture_context();
  const TimingMap map = timing_map(ctx.linkage, ctx.targets);
  // Same problem, same optimum at low degree: the two methods agree there.
  for (int n = 4; n <= 8; ++n) {
    const CycleFit f = fit_cycle(timing_fit_spec(map, TimingOptions{}, n));
    EXPECT_NEAR(appendix_b_objective(map, n), f.objective, 1e-6 * f.objective) << "degree " << n;
  }
  // At high degree the normal equations lose the optimum (the dissertation's
  // Table 3.1-3.3 rise); the null-space QR solution keeps falling.
  double worst = 0;
  for (int n = 12; n <= 24; ++n) {
    const CycleFit f = fit_cycle(timing_fit_spec(map, TimingOptions{}, n));
    worst = std::max(worst, appendix_b_objective(map, n) / f.objective);
  }
  EXPECT_GT(worst, 100.0);
}

}  // namespace
}  // namespace synth::problems
