#include "geometry/limb_accel.h"

#include <cmath>
#include <random>

#include <ceres/jet.h>
#include <gtest/gtest.h>

#include "common/units.h"

namespace synth::geometry {
namespace {

AccelParams appendix_params() { return appendix_accel_params(); }

LimbState<double> state_deg(const std::array<double, 12>& v) {
  return {deg_to_rad(v[0]), v[1], v[2], deg_to_rad(v[3]), v[4], v[5], v[6], v[7], deg_to_rad(v[8]), v[9], v[10],
          deg_to_rad(v[11])};
}

TEST(LimbAccel, ReproducesAppendixA2) {
  const std::array<std::array<double, 12>, 3> inputs{{{10, 2, 0, 30, 3, 1.5, 4, 2.5, 45, 2, 1, 135},
                                                      {10, 2, 0, 30, 2, 0, 1, 3, 50, 3, 7, 140},
                                                      {30, 2, 0, 30, 3, 1.5, 4, 2.5, 75, 2, 1, 165}}};
  const std::array<std::array<double, 8>, 3> expected{{{-1646.8, -402.6, -1326.8, -452.6, -572.6, 1869.3, -492.6, 1849.3},
                                                       {-1109.3, -403.3, -1089.3, -463.3, -613.3, 1389.3, -433.3, 1249.3},
                                                       {-1869.5, 119.1, -1549.5, 69.1, -50.9, 2092.0, 29.1, 2072.0}}};
  for (size_t row = 0; row < 3; ++row) {
    const Readings<double> r = accelerometer_readings(appendix_params(), state_deg(inputs[row]));
    const double got[8] = {r.c1.x, r.c1.y, r.c2.x, r.c2.y, r.t1.x, r.t1.y, r.t2.x, r.t2.y};
    for (int k = 0; k < 8; ++k) EXPECT_NEAR(got[k], expected[row][static_cast<size_t>(k)], 0.05) << "row " << row << " reading " << k;
  }
}

double wrap(double a) { return std::remainder(a, kTwoPi); }

TEST(LimbAccel, InverseOfForwardIsTheStateInEveryQuadrant) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> angle(-kPi, kPi), rate(-6, 6), acc(-20, 20);
  const AccelParams p = appendix_params();
  int per_quadrant[4][4] = {};
  for (int trial = 0; trial < 4000; ++trial) {
    const LimbState<double> s{angle(rng), rate(rng), acc(rng), angle(rng), rate(rng), acc(rng),
                              rate(rng), acc(rng), angle(rng), rate(rng), acc(rng), angle(rng)};
    const int q3 = static_cast<int>(std::floor((wrap(s.theta03) + kPi) / (kPi / 2))) % 4;
    const int q4 = static_cast<int>(std::floor((wrap(s.theta04) + kPi) / (kPi / 2))) % 4;
    ++per_quadrant[q3][q4];
    LimbSolution<double> sol;
    ASSERT_TRUE(limb_inverse(p, s.theta1, s.omega1, s.alpha1, s.theta2, s.omega2, s.alpha2,
                             accelerometer_readings(p, s), &sol));
    EXPECT_NEAR(wrap(sol.calf.theta - s.theta03), 0.0, 1e-9);
    EXPECT_NEAR(wrap(sol.thigh.theta - s.theta04), 0.0, 1e-9);
    EXPECT_NEAR(sol.calf.alpha, s.alpha3, 1e-9 * (1 + std::abs(s.alpha3)));
    EXPECT_NEAR(sol.thigh.alpha, s.alpha4, 1e-9 * (1 + std::abs(s.alpha4)));
    EXPECT_NEAR(sol.calf.omega2, s.omega3 * s.omega3, 1e-9 * (1 + s.omega3 * s.omega3));
    EXPECT_NEAR(sol.thigh.omega2, s.omega4 * s.omega4, 1e-9 * (1 + s.omega4 * s.omega4));
    EXPECT_NEAR(sol.calf.magnitude_mismatch, 0.0, 1e-7);
  }
  for (auto& row : per_quadrant) {
    for (int n : row) EXPECT_GT(n, 100);  // every pair of quadrants was tried
  }
}

TEST(LimbAccel, AppendixA1InputsComeBack) {
  const AccelParams p = appendix_params();
  const LimbState<double> s = state_deg({30, 2, 0, 30, 3, 1.5, 4, 2.5, 75, 2, 1, 165});
  LimbSolution<double> sol;
  ASSERT_TRUE(limb_inverse(p, s.theta1, s.omega1, s.alpha1, s.theta2, s.omega2, s.alpha2, accelerometer_readings(p, s), &sol));
  EXPECT_NEAR(rad_to_deg(sol.calf.theta), 75.0, 1e-9);
  EXPECT_NEAR(rad_to_deg(sol.thigh.theta), 165.0, 1e-9);
  EXPECT_NEAR(std::sqrt(sol.calf.omega2), 4.0, 1e-9);
  EXPECT_NEAR(sol.calf.alpha, 2.5, 1e-9);
  EXPECT_NEAR(std::sqrt(sol.thigh.omega2), 2.0, 1e-9);
  EXPECT_NEAR(sol.thigh.alpha, 1.0, 1e-9);
}

TEST(LimbAccel, CoincidentAccelerometersAreSingular) {
  AccelParams p = appendix_params();
  p.rc2 = p.rc1;
  LimbSolution<double> sol;
  const LimbState<double> s = state_deg({10, 2, 0, 30, 3, 1.5, 4, 2.5, 45, 2, 1, 135});
  EXPECT_FALSE(limb_inverse(p, s.theta1, s.omega1, s.alpha1, s.theta2, s.omega2, s.alpha2, accelerometer_readings(p, s), &sol));
}

TEST(LimbAccel, JetDerivativesMatchFiniteDifferences) {
  using J = ceres::Jet<double, 1>;
  const AccelParams p = appendix_params();
  const LimbState<double> s = state_deg({10, 2, 0, 30, 3, 1.5, 4, 2.5, 45, 2, 1, 135});
  const Readings<double> r = accelerometer_readings(p, s);
  // d theta03 / d a_c1x by a Jet and by central differences.
  Readings<J> rj{{J(r.c1.x, 0), J(r.c1.y)}, {J(r.c2.x), J(r.c2.y)}, {J(r.t1.x), J(r.t1.y)}, {J(r.t2.x), J(r.t2.y)}};
  LimbSolution<J> sj;
  ASSERT_TRUE(limb_inverse(p, J(s.theta1), J(s.omega1), J(s.alpha1), J(s.theta2), J(s.omega2), J(s.alpha2), rj, &sj));
  auto theta_at = [&](double dx) {
    Readings<double> q = r;
    q.c1.x += dx;
    LimbSolution<double> sol;
    limb_inverse(p, s.theta1, s.omega1, s.alpha1, s.theta2, s.omega2, s.alpha2, q, &sol);
    return sol.calf.theta;
  };
  const double h = 1e-4;
  EXPECT_NEAR(sj.calf.theta.v[0], (theta_at(h) - theta_at(-h)) / (2 * h), 1e-8);
}

}  // namespace
}  // namespace synth::geometry
