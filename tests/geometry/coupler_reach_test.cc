#include "geometry/coupler_reach.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/units.h"
#include "tests/support/sample_linkage.h"
#include "geometry/fourbar_dimensions.h"

namespace synth::geometry {
namespace {

double reach(const FourBar& fb, Point2 hip, double theta) {
  double x = 0, y = 0;
  EXPECT_TRUE(coupler_point(fb, theta, &x, &y));
  return std::hypot(x - hip.x, y - hip.y);
}

TEST(CouplerReach, CouplerPointAtTheCrankPinReachesPivotDistancePlusCrank) {
  // P = B: the curve is the crank circle, |A| +- a from the hip, along A.
  FourBar fb = sample_linkage();
  fb.p[kPointDistance] = 0.0;
  const ReachExtremes r = coupler_reach(fb, {0.0, 0.0});
  ASSERT_TRUE(r.closes);
  const double to_pivot = std::hypot(fb.pivot_x(), fb.pivot_y());
  EXPECT_NEAR(r.farthest, to_pivot + fb.crank(), 1e-12);
  EXPECT_NEAR(r.nearest, to_pivot - fb.crank(), 1e-12);
  const double along = std::atan2(fb.pivot_y(), fb.pivot_x());
  EXPECT_NEAR(std::remainder(r.farthest_theta - along, kTwoPi), 0.0, 1e-6);
  EXPECT_NEAR(std::remainder(r.nearest_theta - along - kPi, kTwoPi), 0.0, 1e-6);
}

TEST(CouplerReach, RefinedExtremesBeatTheGridAndMatchABruteForceScan) {
  const FourBar fb = sample_linkage();
  const Point2 hip{0.05, -0.02};
  double brute_max = 0, brute_min = 1e9;
  constexpr int kScan = 1000000;
  for (int k = 0; k < kScan; ++k) {
    const double r = reach(fb, hip, kTwoPi * k / kScan);
    brute_max = std::max(brute_max, r);
    brute_min = std::min(brute_min, r);
  }
  for (int grid : {36, 360, 3600}) {
    const ReachExtremes r = coupler_reach(fb, hip, grid);
    ASSERT_TRUE(r.closes);
    // Never short of a point of the scan, and attained by the curve.
    EXPECT_GE(r.farthest, brute_max - 1e-12) << grid;
    EXPECT_NEAR(reach(fb, hip, r.farthest_theta), r.farthest, 1e-15) << grid;
    EXPECT_LE(r.nearest, brute_min + 1e-12) << grid;
    EXPECT_NEAR(r.farthest, brute_max, 1e-10) << grid;
  }
}

TEST(CouplerReach, GridBoundCoversWhatTheGridAloneMisses) {
  const FourBar fb = sample_linkage();
  const ReachExtremes fine = coupler_reach(fb, {0.0, 0.0});
  for (int grid : {90, 360, 3600}) {
    const ReachExtremes r = coupler_reach(fb, {0.0, 0.0}, grid);
    double grid_max = 0;
    for (int k = 0; k < grid; ++k) grid_max = std::max(grid_max, reach(fb, {0.0, 0.0}, kTwoPi * k / grid));
    EXPECT_LE(fine.farthest - grid_max, r.grid_bound) << grid;
    EXPECT_GT(r.grid_bound, 0.0);
  }
}

TEST(CouplerReach, LinkageThatFailsToCloseIsReported) {
  FourBar fb = sample_linkage();
  fb.p[kCoupler] = 0.01;  // too short to meet the rocker over the turn
  EXPECT_FALSE(coupler_reach(fb, {0.0, 0.0}).closes);
}

}  // namespace
}  // namespace synth::geometry
