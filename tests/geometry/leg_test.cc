#include "geometry/leg.h"

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include <utility>
#include <vector>

#include "common/units.h"
#include "problems/gait/ankle_trajectory.h"
#include "problems/gait/gait_data.h"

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

// d(hip, knee)/d(x, y) by Jets against central differences of the double
// version, for both inverse forms; the clamped one equals the plain one
// inside the reach and holds the knee at its floor outside it.
TEST(Leg, JetDerivativesOfTheInverseMatchFiniteDifferences) {
  using J = ceres::Jet<double, 2>;
  const geometry::LegLengths leg{0.43, 0.45};
  const double cos_floor = std::cos(0.02);
  const double h = 1e-6;
  for (const auto& [x, y] : std::vector<std::pair<double, double>>{{0.1, -0.7}, {-0.25, -0.6}, {0.35, -0.45}}) {
    J hj, kj, hc, kc;
    ASSERT_TRUE(geometry::leg_inverse(leg, J(x, 0), J(y, 1), &hj, &kj));
    geometry::leg_inverse_clamped(leg, cos_floor, J(x, 0), J(y, 1), &hc, &kc);
    EXPECT_EQ(hc.a, hj.a);
    EXPECT_EQ(kc.a, kj.a);
    for (int d = 0; d < 2; ++d) {
      const double dx = d == 0 ? h : 0.0, dy = d == 1 ? h : 0.0;
      double h1, k1, h0, k0;
      ASSERT_TRUE(geometry::leg_inverse(leg, x + dx, y + dy, &h1, &k1));
      ASSERT_TRUE(geometry::leg_inverse(leg, x - dx, y - dy, &h0, &k0));
      EXPECT_NEAR(hj.v[d], (h1 - h0) / (2 * h), 1e-6) << x << " " << y << " " << d;
      EXPECT_NEAR(kj.v[d], (k1 - k0) / (2 * h), 1e-6) << x << " " << y << " " << d;
      EXPECT_NEAR(hc.v[d], hj.v[d], 1e-12);
      EXPECT_NEAR(kc.v[d], kj.v[d], 1e-12);
    }
  }
  // Beyond full reach: the knee stays at its floor and only the hip moves.
  const double x = 0.3, y = -0.85;
  J hc, kc;
  geometry::leg_inverse_clamped(leg, cos_floor, J(x, 0), J(y, 1), &hc, &kc);
  EXPECT_NEAR(kc.a, 0.02, 1e-12);
  EXPECT_EQ(kc.v[0], 0.0);
  EXPECT_EQ(kc.v[1], 0.0);
  auto hip_at = [&](double px, double py) {
    double hh, kk;
    geometry::leg_inverse_clamped(leg, cos_floor, px, py, &hh, &kk);
    return hh;
  };
  EXPECT_NEAR(hc.v[0], (hip_at(x + h, y) - hip_at(x - h, y)) / (2 * h), 1e-6);
  EXPECT_NEAR(hc.v[1], (hip_at(x, y + h) - hip_at(x, y - h)) / (2 * h), 1e-6);
  double hf, kf;
  EXPECT_FALSE(geometry::leg_inverse(leg, x, y, &hf, &kf));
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
