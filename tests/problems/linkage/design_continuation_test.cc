#include "problems/linkage/design_continuation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/units.h"
#include "problems/linkage/linkage_evaluation.h"
#include "problems/linkage/path_synthesis_search.h"
#include "problems/linkage/similar_design.h"
#include "tests/support/gait_problem.h"

namespace synth::problems {
namespace {

// A local optimum of Eq. 2.16 with every constraint at H = 1.75 m.
LinkageState optimum_at_175() {
  SearchOptions o;
  o.starts = 20;
  o.refine = 1;
  const SynthesisSpec spec = gait_spec(1.75);
  LinkageState s = synthesize_path(spec, o).design;
  solve_local(spec, Objective::kDistance, ConstraintSet::kAll, solvers::Backend::kIpopt, &s);
  EXPECT_TRUE(evaluate_linkage(spec, s).feasible());
  return s;
}

TEST(DesignContinuation, TracksTheOptimumOfAGrowingPatient) {
  // From 1.75 to 2.10 m the problem only scales, so its optimum is the
  // 1.75 m optimum scaled by 1.2: the walk must end there.
  const LinkageState start = optimum_at_175();
  std::vector<double> ts;
  ContinuationOptions o;
  o.steps = 3;
  o.on_step = [&](double t, const SynthesisSpec& s, const LinkageState& state) {
    ts.push_back(t);
    EXPECT_TRUE(evaluate_linkage(s, state).feasible()) << "step at t = " << t;
  };
  LinkageState walked = start;
  std::string status;
  ASSERT_TRUE(continue_design([](double t) { return gait_spec(1.75 + 0.35 * t); }, o, &walked, &status));
  EXPECT_FALSE(status.empty());
  ASSERT_EQ(ts.size(), 3u);
  EXPECT_LT(ts[0], ts[1]);
  EXPECT_EQ(ts.back(), 1.0);  // the last step is the end problem itself
  const LinkageState scaled = scaled_design(start, 1.2);
  for (int k = 0; k < geometry::kNumFourBarParams; ++k) {  // m and rad
    EXPECT_NEAR(walked.linkage.p[static_cast<size_t>(k)], scaled.linkage.p[static_cast<size_t>(k)], 1e-5) << "parameter " << k;
  }
  const SynthesisSpec end = gait_spec(2.10);
  EXPECT_NEAR(evaluate_linkage(end, walked).sum_distance, 1.2 * evaluate_linkage(gait_spec(1.75), start).sum_distance, 1e-6);
}

TEST(DesignContinuation, TowardsTheSumKeepsADesignNearJsOptimum) {
  // From J's optimum at 1.75 m (reweighted Eq. 2.16 at its fixed point),
  // walked to 2.10 m: reweighted at every step the walk stays near J's
  // scaled optimum; plain Eq. 2.16 slides to its own optimum, higher in J.
  const SynthesisSpec from = gait_spec(1.75), to = gait_spec(2.10);
  LinkageState start = optimum_at_175();
  polish_sum_of_distances(from, solvers::Backend::kIpopt, 40, 1e-9, &start);
  const double j0 = evaluate_linkage(from, start).sum_distance;
  double j[2] = {0, 0};
  for (bool towards : {false, true}) {
    ContinuationOptions o;
    o.steps = 3;
    o.towards_sum = towards;
    LinkageState walked = start;
    ASSERT_TRUE(continue_design([](double t) { return gait_spec(1.75 + 0.35 * t); }, o, &walked)) << towards;
    j[towards] = evaluate_linkage(to, walked).sum_distance;
  }
  EXPECT_NEAR(j[1], 1.2 * j0, 1e-4 * j0);  // 2e-5 measured
  EXPECT_GT(j[0], 1.02 * 1.2 * j0);         // 2.5 % measured
}

TEST(DesignContinuation, StopsAtTheLastStepThatMetItsProblem) {
  // The transmission limit rises from 30 to 89 deg: no crank-rocker meets
  // the end, and the walk, halving up to twice, stops where it last held.
  const LinkageState start = optimum_at_175();
  const SynthesisSpec base = gait_spec(1.75);
  const auto spec_at = [&](double t) {
    SynthesisSpec s = base;
    s.min_transmission = deg_to_rad(30.0 + 59.0 * t);
    return s;
  };
  double last_t = 0;
  int steps = 0;
  ContinuationOptions o;
  o.steps = 4;
  o.max_halvings = 2;
  o.on_step = [&](double t, const SynthesisSpec&, const LinkageState&) {
    last_t = t;
    ++steps;
  };
  LinkageState walked = start;
  EXPECT_FALSE(continue_design(spec_at, o, &walked));
  // The first quarter (30 to 44.75 deg, about the design's own 44 deg) is met.
  ASSERT_GE(steps, 1);
  EXPECT_GE(last_t, 0.25);
  EXPECT_LT(last_t, 1.0);
  EXPECT_EQ(std::fmod(last_t * 16, 1.0), 0.0) << "t = " << last_t << " is off the halved steps' grid";
  EXPECT_TRUE(evaluate_linkage(spec_at(last_t), walked).feasible()) << "t = " << last_t;
  EXPECT_NE(walked.linkage.p, start.linkage.p);
}

}  // namespace
}  // namespace synth::problems
