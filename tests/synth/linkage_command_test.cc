// Acceptance figures of issue #2 at the default options (docs/results.md).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "common/input_error.h"
#include "common/units.h"
#include "problems/linkage/path_synthesis_search.h"
#include "synth/commands/linkage_command.h"

namespace synth {
namespace {

problems::SearchResult design(const LinkageCommandOptions& o) {
  return problems::synthesize_path(linkage_spec(o, nullptr), search_options(o));
}

void expect_acceptable(const problems::SearchResult& r, double j_bound) {
  ASSERT_TRUE(r.found());
  const problems::LinkageEvaluation& ev = r.evaluation;
  EXPECT_LE(ev.sum_distance, j_bound);
  EXPECT_EQ(ev.ik_failures, 0);
  EXPECT_EQ(ev.outside_one_sd, 0);
  EXPECT_EQ(ev.grashof, geometry::GrashofClass::kCrankRocker);
  EXPECT_TRUE(ev.closes_full_turn);
  EXPECT_TRUE(ev.in_order);
  EXPECT_GE(rad_to_deg(ev.transmission_min), 30.0 - 1e-9);
  EXPECT_LE(rad_to_deg(ev.transmission_max), 150.0 + 1e-9);
}

class HeightAcceptance : public ::testing::TestWithParam<double> {};

TEST_P(HeightAcceptance, DefaultOptionsMeetTheBar) {
  LinkageCommandOptions o;
  o.height_m = GetParam();
  expect_acceptable(design(o), 0.06 * GetParam() / 1.75);
}
INSTANTIATE_TEST_SUITE_P(Dissertation, HeightAcceptance, ::testing::Values(1.37, 1.75, 2.13));

TEST(LinkageCommand, JointsObjectiveIsNoWorseInZScore) {
  LinkageCommandOptions o;
  const problems::SearchResult d = design(o);
  o.objective = problems::Objective::kJoints;
  const problems::SearchResult j = design(o);
  ASSERT_TRUE(d.found());
  ASSERT_TRUE(j.found());
  EXPECT_LE(j.evaluation.joint_z_mean_square, d.evaluation.joint_z_mean_square + 1e-9);
}

TEST(LinkageCommand, SumObjectiveLowersTheSumAndMeetsEveryCondition) {
  // Ipopt: with the reach held at every crank angle the penalty method of
  // the Ceres backend stops short of Eq. 2.16's optimum (J 0.0409 m against
  // 0.0398 m, docs/results.md), so each objective's own optimum is compared
  // with the interior point's.
  LinkageCommandOptions o;
  o.backend = solvers::Backend::kIpopt;
  const problems::SearchResult d = design(o);
  o.objective = problems::Objective::kSum;
  const problems::SearchResult s = design(o);
  expect_acceptable(s, 0.06);
  EXPECT_LT(s.evaluation.sum_distance, d.evaluation.sum_distance);
  EXPECT_GE(s.evaluation.mean_square_distance, d.evaluation.mean_square_distance * (1 - 1e-9));
}

TEST(LinkageCommand, BadOptionsAreInputErrorsNamingTheKey) {
  auto expect_error = [](LinkageCommandOptions o, const std::string& field) {
    try {
      linkage_spec(o, nullptr);
      FAIL() << "no error for " << field;
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), field) << e.what();
    }
  };
  LinkageCommandOptions o;
  o.height_m = 3.0;
  expect_error(o, "height_m");
  o.height_m = std::nan("");
  expect_error(o, "height_m");
  o = {};
  o.thigh_m = 0.4;
  expect_error(o, "shank_m");
  o = {};
  o.starts = 0;
  expect_error(o, "starts");
  o = {};
  o.pivot_region = "1,2,3";
  expect_error(o, "pivot_region");
  o = {};
  o.min_transmission_deg = 95;
  expect_error(o, "min_transmission_deg");
  o = {};
  o.band_sd = -1;
  expect_error(o, "band_sd");
  o = {};
  o.knee_margin_deg = 0.0;
  expect_error(o, "knee_margin_deg");
  o = {};
  o.pivot_region = "floor:x";
  expect_error(o, "pivot_region");
  o = {};
  o.max_size_m = 0.0;
  expect_error(o, "max_size_m");
}

TEST(LinkageCommand, FloorClearanceAndSizeBoundReachTheSpec) {
  LinkageCommandOptions o;
  o.pivot_region = "floor:-0.2";
  o.max_size_m = 2.8;
  const problems::SynthesisSpec spec = linkage_spec(o, nullptr);
  double lowest = 0;
  for (const auto& q : spec.targets) lowest = std::min(lowest, q.y);
  EXPECT_NEAR(spec.region.y_max, lowest + 0.2, 1e-12);
  EXPECT_EQ(spec.max_link, 2.8);
  EXPECT_EQ(spec.max_pivot_radius, 2.8);
  // The default is 1.2 H.
  EXPECT_NEAR(linkage_spec(LinkageCommandOptions{}, nullptr).max_link, 1.2 * 1.75, 1e-12);
}

}  // namespace
}  // namespace synth

namespace synth {
namespace {

TEST(LinkageCommand, FloorStandingMachineMeetsEveryCondition) {
  // Both fixed pivots below the lowest ankle point by 0.05 m, as for an elliptical trainer.
  // The leg's reach held at every crank angle (not only at the samples)
  // costs such a machine most: 0.3103 m with Ipopt (the designs judged at
  // the samples only, 0.2515 m, overreached by up to 14 mm between them),
  // and the penalty method of the Ceres backend ends at 1.88 m.
  LinkageCommandOptions o;
  o.pivot_region = "floor";
  o.backend = solvers::Backend::kIpopt;
  const problems::SearchResult r = design(o);
  expect_acceptable(r, 0.32);  // 7x the free region's: see docs/results.md, the trade-off
  // Minimizing J itself (the sum of distances) lowers it to 0.3032 m; the
  // prototype's 0.244 m was judged at its samples only.
  o.objective = problems::Objective::kSum;
  const problems::SearchResult sum = design(o);
  expect_acceptable(sum, 0.31);
  EXPECT_LT(sum.evaluation.sum_distance, r.evaluation.sum_distance);
  EXPECT_GT(sum.evaluation.mean_square_distance, r.evaluation.mean_square_distance);  // each optimizes its own
  const problems::SynthesisSpec spec = linkage_spec(o, nullptr);
  EXPECT_LE(r.design.linkage.pivot_y(), spec.region.y_max + 1e-9);
  EXPECT_LE(r.design.linkage.rocker_pivot_y(), spec.region.y_max + 1e-9);
  double lowest = 0;
  for (const auto& q : spec.targets) lowest = std::min(lowest, q.y);
  EXPECT_NEAR(spec.region.y_max, lowest - 0.05, 1e-12);
}

}  // namespace
}  // namespace synth

namespace synth {
namespace {

TEST(LinkageCommand, LagLimitedSearchKeepsTheFitAndTheLimit) {
  // The timing lag range is the follower amplitude a cam must make. The
  // free optimum lags by 98.4 deg; walked down to 85 deg (and searched at
  // 85 deg directly) the fit stays within the default bar.
  LinkageCommandOptions o;
  o.max_lag_range_deg = 85.0;
  const problems::SynthesisSpec spec = linkage_spec(o, nullptr);
  const problems::SearchResult r = design(o);
  expect_acceptable(r, 0.06);
  EXPECT_LE(rad_to_deg(r.evaluation.lag_range), 85.0 + 1e-6);
  // lag_range is the range of the timing lag psi_i = x_i - dir (theta_i - theta_0).
  const std::vector<double> psi = problems::timing_lag(spec, r.design);
  ASSERT_EQ(psi.size(), spec.targets.size());
  EXPECT_EQ(psi[0], 0.0);
  const auto [lo, hi] = std::minmax_element(psi.begin(), psi.end());
  EXPECT_NEAR(*hi - *lo, r.evaluation.lag_range, 1e-12);
  for (size_t i = 1; i < psi.size(); ++i) {
    const double x = kTwoPi * static_cast<double>(i) / static_cast<double>(psi.size());
    EXPECT_NEAR(psi[i], x - r.design.direction * (r.design.theta[i] - r.design.theta[0]), 1e-12);
  }
  // The free optimum does not meet the limit: the constraint is what moved it.
  const problems::SearchResult free = design(LinkageCommandOptions{});
  EXPECT_GT(rad_to_deg(free.evaluation.lag_range), 95.0);
  EXPECT_LT(free.evaluation.sum_distance, r.evaluation.sum_distance);
}

}  // namespace
}  // namespace synth
