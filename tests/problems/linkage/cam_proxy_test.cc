// The cam proxy of the linkage problem (co-design): its follower motion is
// the timing stage's own fit, its smallest cam agrees with the exact cam
// stage's, what it accepts the exact stage builds, and the gait cycle's
// seam is no special case.
#include <algorithm>
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "common/units.h"
#include "problems/cam/cam_design.h"
#include "problems/linkage/cam_proxy.h"
#include "problems/gait/cycle_fit.h"
#include "problems/timing/follower_profile.h"

namespace synth::problems {
namespace {

constexpr int kSamples = 50;

// A smooth lag psi(x) (rad) with psi(0) = 0 and psi' < 1 (the crank never turns back).
struct Lag {
  double a1, p1, a2, p2, a3, p3;
  double operator()(double x, int order = 0) const {
    double v = 0;
    const double amp[] = {a1, a2, a3}, ph[] = {p1, p2, p3};
    for (int k = 1; k <= 3; ++k) {
      const double w = k, a = amp[k - 1], p = ph[k - 1];
      if (order == 0) v += a * (std::sin(w * x + p) - std::sin(p));
      if (order == 1) v += a * w * std::cos(w * x + p);
      if (order == 2) v -= a * w * w * std::sin(w * x + p);
    }
    return v;
  }
};

const Lag kLags[] = {
    {0.70, 0.3, 0.08, 1.0, 0.00, 0.0},   // mostly one harmonic, amplitude about 80 deg
    {0.62, -1.2, 0.12, 0.4, 0.03, 2.0},
    {0.66, 2.5, 0.05, -0.7, 0.04, 1.1},
    {0.55, 0.9, 0.15, 2.2, 0.02, -0.4},
    {0.72, -2.8, 0.06, 0.1, 0.03, 0.6},
};

std::vector<double> crank_angles(const Lag& lag, int direction, double theta0 = 0.3) {
  std::vector<double> theta;
  for (int i = 0; i < kSamples; ++i) {
    const double x = kTwoPi * i / kSamples;
    theta.push_back(theta0 + direction * (x - lag(x)));
  }
  return theta;
}

CamProxy proxy_at(double alpha_deg, int harmonics = 24) {
  CamProxy p;
  p.alpha_max = deg_to_rad(alpha_deg);
  set_interpolations(&p, kSamples, harmonics);
  return p;
}

// The timing stage's fit of the crank angles: y(x) (deg) with y(0) = 0, y(360) = 360.
geometry::FittedFunction timing_fit(const std::vector<double>& theta, int direction, int harmonics) {
  CycleFitSpec s;
  s.basis = geometry::BasisKind::kFourier;
  s.degree = harmonics;
  s.x0 = 0;
  s.x1 = 360;
  s.start_value = 0;
  s.end_value = 360;
  for (int i = 0; i <= kSamples; ++i) {
    s.x.push_back(360.0 * i / kSamples);
    s.value.push_back(i == kSamples ? 360.0 : rad_to_deg(direction * (theta[static_cast<size_t>(i)] - theta[0])));
  }
  const CycleFit f = fit_cycle(s);
  EXPECT_TRUE(f.ok) << f.message;
  return f.function;
}

// The profile the exact cam stage is built on (--profile timing): P = x - Y(x) + shift from its minimum.
CamProfile exact_profile(const std::vector<double>& theta, int direction, int harmonics) {
  CamProfile p;
  p.source = CamProfile::Source::kTiming;
  p.timing = timing_fit(theta, direction, harmonics);
  double lowest = INFINITY;
  for (int k = 0; k < 36000; ++k) {
    const double x = 360.0 * k / 36000, v = x - p.timing(x);
    if (v < lowest) {
      lowest = v;
      p.rotation_deg = x;
    }
  }
  p.shift_deg = -lowest;
  return p;
}

CamDesign exact_cam(const std::vector<double>& theta, int direction, int cam_direction, double alpha_deg,
                    bool allow_undercut) {
  CamSpec spec;
  spec.follower = exact_profile(theta, direction, 24);
  spec.crank_direction = direction;
  spec.cam_direction = cam_direction;
  spec.alpha_max = deg_to_rad(alpha_deg);
  spec.allow_undercut = allow_undercut;
  spec.cross_check = false;
  return design_cam(spec);
}

TEST(FollowerInterpolation, IsTheTimingStagesFourierFit) {
  for (int harmonics : {8, 16, 24}) {
    const CamProxy p = proxy_at(50, harmonics);
    for (int d : {1, -1}) {
      // Crank angles off any trigonometric polynomial: the fit does not interpolate them.
      std::vector<double> theta = crank_angles(kLags[1], d);
      for (size_t i = 1; i < theta.size(); ++i) theta[i] += 0.01 * std::sin(17.0 * static_cast<double>(i * i));
      const geometry::FittedFunction y = timing_fit(theta, d, harmonics);
      const std::vector<geometry::FollowerState> f = proxy_follower(*p.interpolation, theta, d);
      ASSERT_EQ(f.size(), static_cast<size_t>(kDefaultProxyPoints));
      for (size_t j = 0; j < f.size(); ++j) {
        const double x = 360.0 * static_cast<double>(j) / static_cast<double>(f.size());
        EXPECT_NEAR(f[j].psi, deg_to_rad(x - y(x)), 1e-10);
        EXPECT_NEAR(f[j].dpsi, 1.0 - y(x, 1), 1e-9);
        EXPECT_NEAR(f[j].ddpsi, -rad_to_deg(y(x, 2)), 1e-7);
      }
    }
  }
}

TEST(FollowerInterpolation, ExactForLagsItsHarmonicsCarry) {
  const CamProxy p = proxy_at(50, 5);
  EXPECT_EQ(p.interpolation->off_span_rows, kSamples - 1 - 2 * 5);
  for (int d : {1, -1}) {
    const std::vector<double> theta = crank_angles(kLags[3], d);
    const std::vector<geometry::FollowerState> f = proxy_follower(*p.interpolation, theta, d);
    for (size_t j = 0; j < f.size(); ++j) {
      const double x = kTwoPi * static_cast<double>(j) / static_cast<double>(f.size());
      EXPECT_NEAR(f[j].psi, kLags[3](x), 1e-10);
      EXPECT_NEAR(f[j].dpsi, kLags[3](x, 1), 1e-9);
      EXPECT_NEAR(f[j].ddpsi, kLags[3](x, 2), 1e-8);
    }
    CamProxyState state;
    state.cam_direction = -1;
    EXPECT_LT(cam_proxy_figures(p, theta, d, state).interpolation_error, 1e-12);
    // A lag the harmonics cannot carry is not interpolated, and the proxy says so.
    std::vector<double> rough = theta;
    rough[7] += 0.02;
    EXPECT_GT(cam_proxy_figures(p, rough, d, state).interpolation_error, 1e-3);
  }
  // 24 harmonics: one condition left (49 free samples, 48 coefficients).
  EXPECT_EQ(proxy_at(50, 24).interpolation->off_span_rows, 1);
  EXPECT_EQ(max_proxy_harmonics(kSamples), 24);
}

TEST(CamProxy, SmallestCamAgreesWithTheExactStageWithinFivePercent) {
  int compared = 0;
  for (size_t k = 0; k < std::size(kLags); ++k) {
    const int d = k % 2 == 0 ? 1 : -1;
    const int cam_direction = k % 3 == 0 ? 1 : -1;
    const std::vector<double> theta = crank_angles(kLags[k], d);
    const CamProxy p = proxy_at(50);
    const ProxyCam proxy = proxy_smallest_cam(p, theta, d, cam_direction, p.alpha_max);
    const CamDesign exact = exact_cam(theta, d, cam_direction, 50, true);
    ASSERT_TRUE(proxy.feasible) << "lag " << k;
    ASSERT_TRUE(exact.feasible()) << "lag " << k << ": " << exact.outcome.reason;
    EXPECT_NEAR(proxy.prime_radius, exact.prime_radius, 0.05 * exact.prime_radius) << "lag " << k;
    EXPECT_NEAR(proxy.pivot_distance, exact.pivot_distance, 0.05 * exact.pivot_distance) << "lag " << k;
    ++compared;
  }
  EXPECT_EQ(compared, 5);
}

TEST(CamProxy, WhatItAcceptsTheExactStageBuildsWithinTheBounds) {
  for (size_t k = 0; k < std::size(kLags); ++k) {
    for (int cam_direction : {1, -1}) {
      const int d = k % 2 == 0 ? -1 : 1;
      const std::vector<double> theta = crank_angles(kLags[k], d);
      // Bounds the proxy's own smallest cam (at its margin inside alpha_max) just meets.
      CamProxy p = proxy_at(50);
      const ProxyCam c = proxy_smallest_cam(p, theta, d, cam_direction, p.alpha_max - deg_to_rad(0.1));
      ASSERT_TRUE(c.feasible);
      p.max_prime_radius = c.prime_radius / 0.99;
      p.max_pivot_distance = c.pivot_distance / 0.99;
      CamProxyState state;
      state.cam_direction = cam_direction;
      state.center[0] = c.center[0];
      state.center[1] = c.center[1];
      const CamProxyFigures f = cam_proxy_figures(p, theta, d, state);
      ASSERT_LE(f.max_pressure_angle, p.alpha_max);
      ASSERT_LE(f.prime_radius, p.max_prime_radius);
      if (f.max_curvature > max_pitch_curvature(p)) continue;  // the proxy would not accept it
      const CamDesign exact = exact_cam(theta, d, cam_direction, 50, false);
      ASSERT_TRUE(exact.feasible()) << "lag " << k << ": " << exact.outcome.reason;
      EXPECT_FALSE(exact.undercut);
      EXPECT_LE(exact.prime_radius, p.max_prime_radius) << "lag " << k << " cam " << cam_direction;
      EXPECT_LE(exact.max_pressure_angle, p.alpha_max + deg_to_rad(0.01));
    }
  }
}

TEST(CamProxy, TheSeamIsASampleLikeEveryOther) {
  // Starting the gait cycle k samples later turns the same lag profile by
  // k samples and shifts it by a constant: the same cam.
  for (int d : {1, -1}) {
    const std::vector<double> theta = crank_angles(kLags[2], d);
    for (int k : {1, 5, 13, 25, 31}) {
      // k a multiple of 5 turns by 36 deg, a whole number of the proxy's 2-deg points.
      const double tol = k % 5 == 0 ? 1e-9 : 2e-3;
      std::vector<double> rotated;
      for (int i = 0; i < kSamples; ++i) {
        const int j = (i + k) % kSamples;
        rotated.push_back(theta[static_cast<size_t>(j)] + (i + k >= kSamples ? d * kTwoPi : 0.0));
      }
      const CamProxy p = proxy_at(50);
      for (int cam_direction : {1, -1}) {
        const ProxyCam a = proxy_smallest_cam(p, theta, d, cam_direction, p.alpha_max);
        const ProxyCam b = proxy_smallest_cam(p, rotated, d, cam_direction, p.alpha_max);
        ASSERT_TRUE(a.feasible && b.feasible);
        // Otherwise the points fall elsewhere on the profile: equal to the sampling.
        EXPECT_NEAR(a.prime_radius, b.prime_radius, tol * a.prime_radius) << k;
        EXPECT_NEAR(a.pivot_distance, b.pivot_distance, tol * a.pivot_distance) << k;
        if (k != 13) continue;  // the exact stage once per direction (it samples every 0.1 deg: aligned)
        const CamDesign ea = exact_cam(theta, d, cam_direction, 50, false);
        const CamDesign eb = exact_cam(rotated, d, cam_direction, 50, false);
        ASSERT_TRUE(ea.feasible() && eb.feasible());
        EXPECT_NEAR(ea.prime_radius, eb.prime_radius, 1e-6 * ea.prime_radius) << k;
        EXPECT_NEAR(ea.pivot_distance, eb.pivot_distance, 1e-6 * ea.pivot_distance) << k;
      }
    }
  }
}

}  // namespace
}  // namespace synth::problems
