#include "geometry/leg.h"

#include <gtest/gtest.h>

#include "common/units.h"
#include "problems/ankle_trajectory.h"
#include "problems/gait_data.h"

namespace synth {
namespace {

TEST(Leg, InverseOfForwardOnTheGaitTable) {
  problems::GaitTable t = problems::default_gait_table();
  problems::close_cycle(&t);
  const geometry::LegLengths leg = problems::leg_from_height(1.75);
  for (size_t i = 0; i < t.samples(); ++i) {
    const double h = deg_to_rad(t.hip.mean_deg[i]), k = deg_to_rad(t.knee.mean_deg[i]);
    double x, y, h2, k2;
    geometry::leg_forward(leg, h, k, &x, &y);
    ASSERT_TRUE(geometry::leg_inverse(leg, x, y, &h2, &k2)) << i;
    EXPECT_NEAR(h2, h, 1e-9) << i;
    EXPECT_NEAR(k2, k, 1e-9) << i;
  }
}

TEST(Leg, UnreachablePointIsReportedNotClamped) {
  const geometry::LegLengths leg{0.4, 0.4};
  double h = 123, k = 456;
  EXPECT_FALSE(geometry::leg_inverse(leg, 0.0, -0.8001, &h, &k));
  EXPECT_EQ(h, 123);  // untouched
  EXPECT_EQ(k, 456);
  EXPECT_TRUE(geometry::leg_inverse(leg, 0.0, -0.7999, &h, &k));
  EXPECT_NEAR(h, k / 2, 1e-12);  // straight below the hip: thigh and shank symmetric
}

TEST(Leg, ClosedFormStraightLegAndRightAngle) {
  const geometry::LegLengths leg{0.3, 0.4};
  double x, y;
  geometry::leg_forward(leg, 0.0, 0.0, &x, &y);
  EXPECT_NEAR(x, 0.0, 1e-15);
  EXPECT_NEAR(y, -0.7, 1e-15);
  geometry::leg_forward(leg, kPi / 2, kPi / 2, &x, &y);  // thigh forward, shank straight down
  EXPECT_NEAR(x, 0.3, 1e-15);
  EXPECT_NEAR(y, -0.4, 1e-15);
}

TEST(AnklePath, ScalesWithHeight) {
  problems::GaitTable t = problems::default_gait_table();
  problems::close_cycle(&t);
  const problems::AnklePath a = problems::ankle_path(t, problems::leg_from_height(1.37));
  const problems::AnklePath b = problems::ankle_path(t, problems::leg_from_height(2.13));
  ASSERT_EQ(a.samples.size(), 50u);
  for (size_t i = 0; i < a.samples.size(); ++i) {
    EXPECT_NEAR(b.samples[i].ankle.x, a.samples[i].ankle.x * 2.13 / 1.37, 1e-12);
    EXPECT_NEAR(b.samples[i].ankle.y, a.samples[i].ankle.y * 2.13 / 1.37, 1e-12);
  }
}

}  // namespace
}  // namespace synth
