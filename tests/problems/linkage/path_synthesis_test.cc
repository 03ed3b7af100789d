#include <gtest/gtest.h>

#include <cmath>

#include "common/units.h"
#include "geometry/cognates.h"
#include "problems/linkage/linkage_evaluation.h"
#include "problems/linkage/path_synthesis_search.h"
#include "synth/commands/linkage_command.h"

namespace synth::problems {
namespace {

geometry::FourBar known_linkage() {
  geometry::FourBar fb;
  fb.p = {0.05, -0.62, 0.11, 0.26, 0.24, 0.31, deg_to_rad(25.0), 0.52, deg_to_rad(-30.0)};
  fb.branch = 1;
  return fb;
}

// Targets on the known linkage's own coupler curve at uneven crank angles.
SynthesisSpec spec_from_linkage(const geometry::FourBar& fb, int n, std::vector<double>* theta) {
  SynthesisSpec spec;
  double th = 0.4;
  for (int i = 0; i < n; ++i) {
    double x, y;
    EXPECT_TRUE(geometry::coupler_point(fb, th, &x, &y));
    spec.targets.push_back({x, y});
    if (theta) theta->push_back(th);
    th += kTwoPi / n * (0.6 + 0.8 * (i % 3) / 2.0);
  }
  spec.weights.assign(spec.targets.size(), 1.0);
  spec.min_transmission = deg_to_rad(30.0);
  spec.min_crank_step = deg_to_rad(0.5);
  double xmin = 1e9, xmax = -1e9, ymin = 1e9, ymax = -1e9;
  for (const auto& q : spec.targets) {
    xmin = std::min(xmin, q.x);
    xmax = std::max(xmax, q.x);
    ymin = std::min(ymin, q.y);
    ymax = std::max(ymax, q.y);
  }
  spec.length_scale = std::hypot(xmax - xmin, ymax - ymin);
  spec.size_center = {(xmin + xmax) / 2, (ymin + ymax) / 2};
  spec.max_link = spec.max_pivot_radius = 10 * spec.length_scale;
  spec.min_link = 0.01 * spec.length_scale;
  return spec;
}

// The crank pivot's bounds are the pivot region cut by the size box, and
// they are the problem's variable bounds.
TEST(PathSynthesis, PivotBoundsAreTheRegionWithinTheSizeBox) {
  std::vector<double> theta;
  SynthesisSpec spec = spec_from_linkage(known_linkage(), 20, &theta);
  spec.max_pivot_radius = 0.5;
  spec.region.x_min = spec.size_center.x - 0.2;  // inside the box on the left
  spec.region.y_max = spec.size_center.y + 0.7;  // beyond it at the top
  const PivotBounds bx = pivot_bounds(spec, 0), by = pivot_bounds(spec, 1);
  EXPECT_EQ(bx.lo, spec.size_center.x - 0.2);
  EXPECT_EQ(bx.hi, spec.size_center.x + 0.5);
  EXPECT_EQ(by.lo, spec.size_center.y - 0.5);
  EXPECT_EQ(by.hi, spec.size_center.y + 0.5);
  LinkageState state;
  state.linkage = known_linkage();
  state.theta = theta;
  const solvers::ConstrainedLeastSquares problem =
      build_path_problem(spec, Objective::kDistance, ConstraintSet::kLinkageAndOrder, &state);
  const solvers::ParameterBlock& b = problem.blocks()[0];
  EXPECT_EQ(b.lower[geometry::kPivotX], bx.lo);
  EXPECT_EQ(b.upper[geometry::kPivotX], bx.hi);
  EXPECT_EQ(b.lower[geometry::kPivotY], by.lo);
  EXPECT_EQ(b.upper[geometry::kPivotY], by.hi);
}

TEST(PathSynthesis, KnownLinkageSatisfiesEveryCheckAtItsOwnAngles) {
  std::vector<double> theta;
  const SynthesisSpec spec = spec_from_linkage(known_linkage(), 24, &theta);
  LinkageState s;
  s.linkage = known_linkage();
  s.theta = theta;
  const LinkageEvaluation ev = evaluate_linkage(spec, s);
  EXPECT_TRUE(ev.feasible()) << (ev.violations.empty() ? "" : describe(ev.violations[0]));
  EXPECT_LT(ev.sum_distance, 1e-12);
}

TEST(PathSynthesis, GlobalSearchRecoversAKnownLinkageFromItsCouplerPoints) {
  const SynthesisSpec spec = spec_from_linkage(known_linkage(), 24, nullptr);
  SearchOptions o;
  o.seed = 7;
  o.starts = 120;
  o.refine = 6;
  const SearchResult r = synthesize_path(spec, o);
  ASSERT_TRUE(r.found());
  EXPECT_LT(r.evaluation.sum_distance, 1e-6);
  EXPECT_TRUE(r.evaluation.in_order);
}

TEST(PathSynthesis, CeresAndIpoptAgreeOnASharedInstance) {
  // The default H = 1.75 gait problem, refined with every constraint from the same start.
  LinkageStageOptions opt;
  const SynthesisSpec spec = linkage_spec(opt, nullptr);
  SearchOptions o;  // the default search's start count: its design is the instance
  o.refine = 1;
  const SearchResult seed = synthesize_path(spec, o);
  ASSERT_TRUE(seed.found());
  // Perturb the design so that both backends have real work to do.
  LinkageState start = seed.design;
  start.linkage.p[geometry::kCrank] *= 1.03;
  start.linkage.p[geometry::kPointDistance] *= 0.98;
  start.linkage.p[geometry::kPivotX] += 0.01;
  LinkageState by_ceres = start, by_ipopt = start;
  const solvers::SolveResult rc = solve_local(spec, Objective::kDistance, ConstraintSet::kAll, solvers::Backend::kCeres, &by_ceres);
  const solvers::SolveResult ri = solve_local(spec, Objective::kDistance, ConstraintSet::kAll, solvers::Backend::kIpopt, &by_ipopt);
  EXPECT_TRUE(rc.feasible()) << rc.status;
  EXPECT_TRUE(ri.feasible()) << ri.status;
  const LinkageEvaluation ec = evaluate_linkage(spec, by_ceres), ei = evaluate_linkage(spec, by_ipopt);
  EXPECT_TRUE(ec.feasible());
  EXPECT_TRUE(ei.feasible());
  // From a start the reach constraints push back, the penalty method stops
  // at a feasible design no better than the interior point's.
  EXPECT_GE(ec.mean_square_distance, ei.mean_square_distance * 0.98);
  // Started at Ipopt's optimum, the penalty method stays there: same design,
  // lengths and pivot within 2 mm, frame and coupler-point angles within 0.5 deg
  // (it stops within its tolerances, short of Ipopt's optimum).
  by_ceres = by_ipopt;
  const solvers::SolveResult again = solve_local(spec, Objective::kDistance, ConstraintSet::kAll, solvers::Backend::kCeres, &by_ceres);
  EXPECT_TRUE(again.feasible()) << again.status;
  EXPECT_NEAR(evaluate_linkage(spec, by_ceres).mean_square_distance, ei.mean_square_distance, 0.02 * ei.mean_square_distance);
  for (int k = 0; k < geometry::kNumFourBarParams; ++k) {
    const bool angle = k == geometry::kFrameAngle || k == geometry::kPointAngle;
    EXPECT_NEAR(by_ceres.linkage.p[static_cast<size_t>(k)], by_ipopt.linkage.p[static_cast<size_t>(k)],
                angle ? deg_to_rad(0.5) : 2e-3)
        << "parameter " << k;
  }
  for (size_t i = 0; i < by_ceres.theta.size(); ++i) {
    EXPECT_NEAR(by_ceres.theta[i], by_ipopt.theta[i], deg_to_rad(0.5)) << "crank angle of target " << i;
  }
}

TEST(PathSynthesis, ConstraintsBindWhereTheyShould) {
  // With a band of +- 0.5 SD the search still meets it everywhere, at no better fit than +- 1 SD.
  LinkageStageOptions opt;
  opt.band_sd = 0.5;
  const SynthesisSpec spec = linkage_spec(opt, nullptr);
  SearchOptions o;
  o.starts = 40;
  o.refine = 3;
  const SearchResult r = synthesize_path(spec, o);
  ASSERT_TRUE(r.found());
  EXPECT_EQ(r.evaluation.outside_band, 0);
  EXPECT_EQ(r.evaluation.ik_failures, 0);
  // Tighter band, worse (or equal) fit than the default band's: the constraint is active.
  LinkageStageOptions wide;
  SearchOptions ow = o;
  const SearchResult rw = synthesize_path(linkage_spec(wide, nullptr), ow);
  ASSERT_TRUE(rw.found());
  EXPECT_GE(r.evaluation.mean_square_distance, rw.evaluation.mean_square_distance * 0.999);
}

}  // namespace
}  // namespace synth::problems
