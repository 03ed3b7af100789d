// Both backends on the same problems with known optima (Drake-style shared examples).
#include <algorithm>
#include <cmath>
#include <set>

#include <ceres/autodiff_cost_function.h>
#include <glog/logging.h>
#include <gtest/gtest.h>

#include "solvers/constrained_lsq.h"
#include "solvers/threshold_search.h"

namespace synth::solvers {
namespace {

struct Offset {
  double target;
  template <typename T>
  bool operator()(const T* x, T* r) const {
    r[0] = x[0] - target;
    return true;
  }
};
struct Sum {
  template <typename T>
  bool operator()(const T* x, const T* y, T* g) const {
    g[0] = x[0] + y[0];
    return true;
  }
};
struct Circle {
  template <typename T>
  bool operator()(const T* x, const T* y, T* g) const {
    g[0] = x[0] * x[0] + y[0] * y[0];
    return true;
  }
};

// min (x-2)^2 + (y-1)^2  s.t. x + y <= 2  ->  (1.5, 0.5)
// and, second case, x^2 + y^2 >= 9 with x, y <= 10, target (1, 1) -> (3/sqrt2, 3/sqrt2)
struct Case {
  double tx, ty;
  bool circle;
  double ex, ey;
};

class BothBackends : public ::testing::TestWithParam<std::tuple<Case, bool>> {};

TEST_P(BothBackends, ReachKnownOptimum) {
  const auto [c, use_ipopt] = GetParam();
  double x = 0.3, y = 0.2;
  ConstrainedLeastSquares p;
  const int bx = p.add_block(&x, 1), by = p.add_block(&y, 1);
  p.set_bounds(bx, 0, -10, 10);
  p.set_bounds(by, 0, -10, 10);
  p.add_residual(new ceres::AutoDiffCostFunction<Offset, 1, 1>(new Offset{c.tx}), {bx});
  p.add_residual(new ceres::AutoDiffCostFunction<Offset, 1, 1>(new Offset{c.ty}), {by});
  if (c.circle) {
    p.add_constraint(new ceres::AutoDiffCostFunction<Circle, 1, 1, 1>(new Circle), {bx, by}, {9.0}, {kUnbounded});
  } else {
    p.add_constraint(new ceres::AutoDiffCostFunction<Sum, 1, 1, 1>(new Sum), {bx, by}, {-kUnbounded}, {2.0});
  }
  const SolveResult r = use_ipopt ? solve_with_ipopt(p, IpoptOptions{}) : solve_with_ceres(p, CeresOptions{});
  EXPECT_TRUE(r.converged) << r.status;
  EXPECT_TRUE(r.feasible()) << r.max_violation;
  // The penalty method stops within its feasibility tolerance of the boundary.
  const double tol = use_ipopt ? 1e-6 : 1e-4;
  EXPECT_NEAR(x, c.ex, tol);
  EXPECT_NEAR(y, c.ey, tol);
}

INSTANTIATE_TEST_SUITE_P(
    Examples, BothBackends,
    ::testing::Combine(::testing::Values(Case{2, 1, false, 1.5, 0.5}, Case{1, 1, true, 2.1213203435596424, 2.1213203435596424}),
                       ::testing::Bool()));

// `feasible` is one test in both backends, converged or not: the exact
// largest violation within the options' feasibility tolerance.
struct Identity {
  template <typename T>
  bool operator()(const T* x, T* g) const {
    g[0] = x[0];
    return true;
  }
};

TEST(Backends, FeasibleIsTheSameTestConvergedOrNot) {
  for (const solvers::Backend backend : {solvers::Backend::kCeres, solvers::Backend::kIpopt}) {
    for (const bool contradictory : {false, true}) {
      for (const int iterations : {1, 200}) {
        double x = 0.3, y = 0.2;
        ConstrainedLeastSquares p;
        const int bx = p.add_block(&x, 1), by = p.add_block(&y, 1);
        p.add_residual(new ceres::AutoDiffCostFunction<Offset, 1, 1>(new Offset{3.0}), {bx});
        p.add_residual(new ceres::AutoDiffCostFunction<Offset, 1, 1>(new Offset{3.0}), {by});
        p.add_constraint(new ceres::AutoDiffCostFunction<Circle, 1, 1, 1>(new Circle), {bx, by}, {-kUnbounded}, {4.0});
        // x <= 0.5 and x >= 1 together: no point meets both.
        if (contradictory) {
          p.add_constraint(new ceres::AutoDiffCostFunction<Identity, 1, 1>(new Identity), {bx}, {-kUnbounded}, {0.5});
          p.add_constraint(new ceres::AutoDiffCostFunction<Identity, 1, 1>(new Identity), {bx}, {1.0}, {kUnbounded});
        }
        const SolveResult r = solve_with(backend, p, iterations);
        const std::string what = std::string(to_string(backend)) + (contradictory ? " contradictory" : " feasible") +
                                 ", " + std::to_string(iterations) + " iterations: " + r.status;
        const double tolerance = backend == solvers::Backend::kIpopt ? IpoptOptions{}.feasibility_tolerance
                                                                     : CeresOptions{}.feasibility_tolerance;
        double violation = 0;
        ASSERT_TRUE(p.max_violation(&violation)) << what;
        EXPECT_EQ(violation, r.max_violation) << what;
        EXPECT_EQ(r.feasible(), violation <= tolerance) << what;
        // Not solved: infeasible at the check max_violation when the
        // backend stood by its point, a solver failure when it did not.
        if (!r.feasible()) {
          EXPECT_EQ(r.outcome.status, r.converged || r.status == "LOCAL_INFEASIBILITY" ? Status::kInfeasible : Status::kSolverFailure)
              << what;
          EXPECT_NE(r.outcome.reason.find("tolerance"), std::string::npos) << what;
        }
        if (r.outcome.status == Status::kInfeasible) {
          EXPECT_EQ(r.outcome.check, "max_violation") << what;
          EXPECT_EQ(r.outcome.value, violation) << what;
          EXPECT_EQ(r.outcome.bound, tolerance) << what;
        }
        if (contradictory) {
          EXPECT_FALSE(r.feasible()) << what;
        }
        if (!contradictory && iterations == 200) {
          EXPECT_TRUE(r.converged && r.feasible()) << what;
          EXPECT_NEAR(x, std::sqrt(2.0), 1e-3) << what;  // (3, 3) pulled onto the circle of radius 2
        }
      }
    }
  }
}

// Ipopt solves with its constraints' bounds relaxed: it may converge a
// little outside them. Beyond the tolerance that is not feasible.
TEST(IpoptBackend, AConvergedPointOutsideTheToleranceIsNotFeasible) {
  double x = 0.0;
  ConstrainedLeastSquares p;
  const int bx = p.add_block(&x, 1);
  p.add_residual(new ceres::AutoDiffCostFunction<Offset, 1, 1>(new Offset{3.0}), {bx});
  p.add_constraint(new ceres::AutoDiffCostFunction<Identity, 1, 1>(new Identity), {bx}, {-kUnbounded}, {1.0});
  IpoptOptions o;
  o.bound_relax_factor = 5e-7;  // lets x end up to 5e-7 past its bound x <= 1
  const SolveResult r = solve_with_ipopt(p, o);
  EXPECT_TRUE(r.converged) << r.status;
  EXPECT_GT(r.max_violation, o.feasibility_tolerance);
  EXPECT_FALSE(r.feasible()) << r.max_violation;
  EXPECT_EQ(r.outcome.status, Status::kInfeasible) << r.outcome.reason;
}

// |x| as sqrt(x^2) has a 0/0 slope at 0: the start hands Ipopt a NaN
// Jacobian, which must end as a failed solve, not reach the linear solver.
struct SqrtResidual {
  template <typename T>
  bool operator()(const T* x, T* r) const {
    using std::sqrt;
    r[0] = sqrt(x[0] * x[0]) - 1.0;
    return true;
  }
};

TEST(IpoptBackend, NonFiniteJacobianIsAFailedEvaluationNotACrash) {
  for (bool as_constraint : {false, true}) {
    double x = 0.0, y = 0.5;
    ConstrainedLeastSquares p;
    const int bx = p.add_block(&x, 1), by = p.add_block(&y, 1);
    p.add_residual(new ceres::AutoDiffCostFunction<Offset, 1, 1>(new Offset{2.0}), {by});
    if (as_constraint) {
      p.add_constraint(new ceres::AutoDiffCostFunction<SqrtResidual, 1, 1>(new SqrtResidual), {bx}, {-kUnbounded}, {0.5});
    } else {
      p.add_residual(new ceres::AutoDiffCostFunction<SqrtResidual, 1, 1>(new SqrtResidual), {bx});
    }
    const SolveResult r = solve_with_ipopt(p, IpoptOptions{});
    EXPECT_FALSE(r.converged) << r.status;
    EXPECT_TRUE(std::isfinite(x)) << r.status;
    EXPECT_TRUE(std::isfinite(y)) << r.status;
  }
}

TEST(ThresholdSearch, FindsTheFirstTrueOfAMonotonePredicate) {
  for (int lo : {-3, 0, 5}) {
    for (int hi = lo; hi <= lo + 40; ++hi) {
      for (int threshold = lo - 2; threshold <= hi + 2; ++threshold) {
        int calls = 0;
        std::set<int> seen;
        auto pred = [&](int k) {
          ++calls;
          EXPECT_TRUE(k >= lo && k <= hi) << k;
          EXPECT_TRUE(seen.insert(k).second) << "asked twice at " << k;
          return k >= threshold;
        };
        const int expected = std::clamp(threshold, lo, hi + 1);
        EXPECT_EQ(first_true(lo, hi, pred), expected) << lo << " " << hi << " " << threshold;
        EXPECT_LE(calls, 2 + static_cast<int>(std::ceil(std::log2(hi - lo + 1))));
        calls = 0;
        seen.clear();
        EXPECT_EQ(first_true_near(lo, hi, pred), expected) << lo << " " << hi << " " << threshold;
      }
    }
  }
}

TEST(ConstrainedLsq, ReportsViolationOfBoundsAndConstraints) {
  double x = 5.0, y = 0.0;
  ConstrainedLeastSquares p;
  const int bx = p.add_block(&x, 1), by = p.add_block(&y, 1);
  p.set_bounds(bx, 0, -1, 1);
  p.add_constraint(new ceres::AutoDiffCostFunction<Sum, 1, 1, 1>(new Sum), {bx, by}, {-kUnbounded}, {2.0});
  double v = 0;
  ASSERT_TRUE(p.max_violation(&v));
  EXPECT_DOUBLE_EQ(v, 4.0);  // x exceeds its bound by 4 (and x + y exceeds 2 by 3)
}

}  // namespace
}  // namespace synth::solvers

namespace synth::solvers {
namespace {

// Ceres' glog lines reached the CLI's stderr before its one-line message.
TEST(SolverLogging, WarningsDoNotReachStderr) {
  quiet_solver_logging("solvers_test");
  ::testing::internal::CaptureStderr();
  LOG(WARNING) << "a solver warning";
  LOG(INFO) << "a solver note";
  EXPECT_EQ(::testing::internal::GetCapturedStderr(), "");
}

}  // namespace
}  // namespace synth::solvers
