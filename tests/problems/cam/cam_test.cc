// Cam stage: kinematics, the exact permissible region, the smallest cam,
// the simulation and the drawing.
#include <cmath>
#include <cstdio>
#include <sstream>

#include <ceres/jet.h>
#include <dxflib/dl_creationadapter.h>
#include <dxflib/dl_dxf.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/read_file.h"
#include "common/units.h"
#include "geometry/cam.h"
#include "geometry/cam_region.h"
#include "problems/cam/cam_alpha_choice.h"
#include "problems/cam/cam_design.h"
#include "problems/cam/cam_peaks.h"
#include "problems/cam/cam_simulation.h"
#include "problems/timing/follower_profile.h"
#include "problems/timing/timing_function.h"
#include "problems/timing/timing_json.h"
#include "problems/timing/timing_map.h"
#include "synth/report/cam_drawing.h"
#include "synth/commands/timing_command.h"
#include "tests/support/timing_fixture.h"

namespace synth {
namespace {

using geometry::FollowerState;
using geometry::Point2;

// SPEC check case: cycloidal rise 120 deg, dwell 60, return 120, dwell 60, stroke beta.
FollowerState dwell_rise_dwell_return(double theta, double beta = deg_to_rad(30)) {
  const double T = deg_to_rad(120);
  auto cyc = [&](double u, double* v, double* dv, double* ddv) {
    const double x = u / T;
    *v = beta * (x - std::sin(kTwoPi * x) / kTwoPi);
    *dv = beta / T * (1 - std::cos(kTwoPi * x));
    *ddv = beta / (T * T) * kTwoPi * std::sin(kTwoPi * x);
  };
  FollowerState s;
  const double th = std::fmod(std::fmod(theta, kTwoPi) + kTwoPi, kTwoPi);
  if (th < T) {
    cyc(th, &s.psi, &s.dpsi, &s.ddpsi);
  } else if (th < kPi) {
    s.psi = beta;
  } else if (th < kPi + T) {
    double v, dv, ddv;
    cyc(th - kPi, &v, &dv, &ddv);
    s.psi = beta - v;
    s.dpsi = -dv;
    s.ddpsi = -ddv;
  }
  return s;
}

std::vector<FollowerState> sampled(FollowerState (*f)(double, double), int n, double beta) {
  std::vector<FollowerState> out;
  for (int i = 0; i < n; ++i) out.push_back(f(kTwoPi * i / n, beta));
  return out;
}

// An asymmetric smooth profile: rise faster than return.
FollowerState skewed(double theta, double beta) {
  const double u = theta + 0.4 * (1 - std::cos(theta));  // warped time, not symmetric about 0
  const double du = 1 + 0.4 * std::sin(theta), ddu = 0.4 * std::cos(theta);
  FollowerState s;
  s.psi = beta * (1 - std::cos(u)) / 2;
  s.dpsi = beta * std::sin(u) / 2 * du;
  s.ddpsi = beta * (std::cos(u) / 2 * du * du + std::sin(u) / 2 * ddu);
  return s;
}

TEST(CamKinematics, PressureAngleMatchesTheNormalOfANumericalPitchCurve) {
  for (int sigma : {1, -1}) {
    const geometry::CamSetup cam{1.0, 0.2, sigma, {1.3, -0.9}};
    for (double th = 0.05; th < kTwoPi; th += 0.37) {
      const double h = 1e-6;
      const Point2 a = geometry::pitch_point(cam, th - h, dwell_rise_dwell_return(th - h));
      const Point2 b = geometry::pitch_point(cam, th + h, dwell_rise_dwell_return(th + h));
      // The normal of the pitch curve, turned into the follower's frame.
      const double tx = b.x - a.x, ty = b.y - a.y;
      const double c = std::cos(sigma * th), s = std::sin(sigma * th);
      const double nx = c * -ty - s * tx, ny = s * -ty + c * tx;
      const FollowerState st = dwell_rise_dwell_return(th);
      const Point2 motion{-std::sin(st.psi), std::cos(st.psi)};
      const double cosang = std::abs(nx * motion.x + ny * motion.y) / std::hypot(nx, ny);
      EXPECT_NEAR(std::acos(std::min(1.0, cosang)), std::abs(geometry::pressure_angle(cam, st)), 1e-6)
          << "sigma " << sigma << " theta " << th;
    }
  }
}

TEST(CamKinematics, CurvatureMatchesFiniteDifferences) {
  for (int sigma : {1, -1}) {
    const geometry::CamSetup cam{1.0, 0.2, sigma, {1.1, -0.8}};
    for (double th = 0.1; th < kTwoPi; th += 0.29) {
      const double h = 1e-4;
      const Point2 p0 = geometry::pitch_point(cam, th - h, skewed(th - h, 0.5));
      const Point2 p1 = geometry::pitch_point(cam, th, skewed(th, 0.5));
      const Point2 p2 = geometry::pitch_point(cam, th + h, skewed(th + h, 0.5));
      const double dx = (p2.x - p0.x) / (2 * h), dy = (p2.y - p0.y) / (2 * h);
      const double ddx = (p2.x - 2 * p1.x + p0.x) / (h * h), ddy = (p2.y - 2 * p1.y + p0.y) / (h * h);
      const double kappa = -sigma * (dx * ddy - dy * ddx) / std::pow(dx * dx + dy * dy, 1.5);
      EXPECT_NEAR(geometry::pitch_curvature(cam, skewed(th, 0.5)), kappa, 1e-5 * (1 + std::abs(kappa)));
      const Point2 t = geometry::pitch_tangent(cam, th, skewed(th, 0.5));
      EXPECT_NEAR(t.x, dx, 1e-6);
      EXPECT_NEAR(t.y, dy, 1e-6);
    }
  }
}

// In a dwell the roller stands still and the pitch curve is the circle
// through it about the cam centre: convex, rho = |B - C|.
TEST(CamKinematics, PitchRadiusOfADwellIsTheDistanceToTheCentre) {
  for (int sigma : {1, -1}) {
    const geometry::CamSetup cam{1.0, 0.2, sigma, {1.1, -0.8}};
    const FollowerState dwell{0.3, 0.0, 0.0};
    EXPECT_NEAR(geometry::pitch_radius(cam, dwell), std::hypot(std::cos(0.3) - 1.1, std::sin(0.3) + 0.8), 1e-12);
  }
}

// d kappa / d C by Jets (as the cam proxy's curvature condition is
// differentiated) against central differences of the double version.
TEST(CamKinematics, CurvatureJetMatchesFiniteDifferencesInTheCentre) {
  using J = ceres::Jet<double, 2>;
  for (int sigma : {1, -1}) {
    for (double th = 0.1; th < kTwoPi; th += 0.53) {
      const geometry::FollowerState s = skewed(th, 0.5);
      const double c[2] = {1.1, -0.8};
      const J cj[2] = {J(c[0], 0), J(c[1], 1)};
      J kj;
      ASSERT_TRUE(geometry::pitch_curvature_of(1.0, sigma, J(s.psi), J(s.dpsi), J(s.ddpsi), cj, &kj));
      const double h = 1e-6;
      for (int d = 0; d < 2; ++d) {
        double cp[2] = {c[0], c[1]}, cm[2] = {c[0], c[1]}, kp = 0, km = 0;
        cp[d] += h;
        cm[d] -= h;
        ASSERT_TRUE(geometry::pitch_curvature_of(1.0, sigma, s.psi, s.dpsi, s.ddpsi, cp, &kp));
        ASSERT_TRUE(geometry::pitch_curvature_of(1.0, sigma, s.psi, s.dpsi, s.ddpsi, cm, &km));
        EXPECT_NEAR(kj.v[d], (kp - km) / (2 * h), 1e-6 * (1 + std::abs(kj.v[d]))) << sigma << " " << th << " " << d;
      }
    }
  }
}

TEST(CamKinematics, ProfileIsTheRollerRadiusInsideThePitchCurve) {
  const geometry::CamSetup cam{1.0, 0.15, -1, {1.2, -0.7}};
  for (double th = 0; th < kTwoPi; th += 0.5) {
    const FollowerState s = dwell_rise_dwell_return(th);
    const Point2 p = geometry::pitch_point(cam, th, s), q = geometry::profile_point(cam, th, s);
    EXPECT_NEAR(std::hypot(p.x - q.x, p.y - q.y), 0.15, 1e-12);
    EXPECT_LT(std::hypot(q.x, q.y), std::hypot(p.x, p.y));  // towards the cam centre
  }
}

TEST(PermissibleRegion, KnownOptimumOfTheDwellRiseDwellReturnCam) {
  const std::vector<FollowerState> s = sampled(dwell_rise_dwell_return, 3600, deg_to_rad(30));
  for (int sigma : {1, -1}) {
    const geometry::PermissibleRegion r = geometry::permissible_region(1.0, sigma, deg_to_rad(30), s, 1000, {1.0, 0.0});
    ASSERT_TRUE(r.feasible);
    EXPECT_NEAR(r.closest.point.x, 1.1689, 2e-4);
    EXPECT_NEAR(r.closest.point.y, -0.6970, 2e-4);
    EXPECT_NEAR(r.closest.distance, 0.7171, 2e-4);
    EXPECT_NEAR(std::hypot(r.closest.point.x, r.closest.point.y), 1.3609, 2e-4);
    ASSERT_EQ(r.closest.active.size(), 2u);  // a vertex: one rise and one return line
    const FollowerState a = s[static_cast<size_t>(r.closest.active[0].sample)];
    const FollowerState b = s[static_cast<size_t>(r.closest.active[1].sample)];
    EXPECT_LT(a.dpsi * b.dpsi, 0.0);
  }
  // Brute force: no grid point that meets every sampled constraint is closer.
  const geometry::PermissibleRegion r = geometry::permissible_region(1.0, 1, deg_to_rad(30), s, 1000, {1.0, 0.0});
  double best = INFINITY;
  for (double x = 0.9; x <= 1.5; x += 0.002) {
    for (double y = -1.0; y <= -0.4; y += 0.002) {
      bool ok = true;
      for (const FollowerState& f : s) {
        ok = ok && std::abs(geometry::pressure_angle({1.0, 0.0, 1, {x, y}}, f)) <= deg_to_rad(30);
        if (!ok) break;
      }
      if (ok) best = std::min(best, std::hypot(x - 1.0, y));
    }
  }
  EXPECT_GE(best, r.closest.distance - 1e-12);
  EXPECT_LT(best, r.closest.distance + 0.005);  // the grid's step costs up to about 0.003
}

TEST(PermissibleRegion, ExistsExactlyAboveHalfTheStroke) {
  const double beta = deg_to_rad(30);
  const std::vector<FollowerState> s = sampled(skewed, 3600, beta);
  const double huge = 1e9;  // no clipping near the bound
  EXPECT_FALSE(geometry::permissible_region(1.0, 1, beta / 2 - deg_to_rad(0.01), s, huge, {1, 0}).feasible);
  EXPECT_TRUE(geometry::permissible_region(1.0, 1, beta / 2 + deg_to_rad(0.01), s, huge, {1, 0}).feasible);
  EXPECT_FALSE(geometry::permissible_region(1.0, -1, beta / 2 - deg_to_rad(0.01), s, huge, {1, 0}).feasible);
  EXPECT_TRUE(geometry::permissible_region(1.0, -1, beta / 2 + deg_to_rad(0.01), s, huge, {1, 0}).feasible);
  // The cam grows without bound as alpha_max falls to the bound.
  const double near = geometry::permissible_region(1.0, 1, beta / 2 + deg_to_rad(0.1), s, huge, {1, 0}).closest.distance;
  const double far = geometry::permissible_region(1.0, 1, beta / 2 + deg_to_rad(5), s, huge, {1, 0}).closest.distance;
  EXPECT_GT(near, 5 * far);
}

TEST(PermissibleRegion, DirectionsAgreeOnASymmetricProfileAndDifferOtherwise) {
  const std::vector<FollowerState> sym = sampled(dwell_rise_dwell_return, 3600, deg_to_rad(30));
  const auto a = geometry::permissible_region(1.0, 1, deg_to_rad(30), sym, 1000, {1, 0});
  const auto b = geometry::permissible_region(1.0, -1, deg_to_rad(30), sym, 1000, {1, 0});
  EXPECT_NEAR(a.closest.point.x, b.closest.point.x, 1e-9);
  EXPECT_NEAR(a.closest.point.y, b.closest.point.y, 1e-9);
  const std::vector<FollowerState> skew = sampled(skewed, 3600, deg_to_rad(30));
  const auto c = geometry::permissible_region(1.0, 1, deg_to_rad(25), skew, 1000, {1, 0});
  const auto d = geometry::permissible_region(1.0, -1, deg_to_rad(25), skew, 1000, {1, 0});
  EXPECT_GT(std::abs(c.closest.distance - d.closest.distance), 1e-3);
}

// P = A (1 - cos x) / 2 exactly, as a fitted Fourier function (degrees).
problems::CamProfile cosine_profile(double amplitude_deg) {
  problems::CamProfile p;
  p.source = problems::CamProfile::Source::kRefit;
  p.refit.basis = geometry::FunctionBasis(geometry::BasisKind::kFourier, 1, 0.0, 360.0);
  p.refit.coefficients = {amplitude_deg / 2, -amplitude_deg / 2, 0.0};
  return p;
}

problems::CamSpec cosine_spec(double amplitude_deg, double alpha_deg) {
  problems::CamSpec spec;
  spec.follower = cosine_profile(amplitude_deg);
  spec.alpha_max = deg_to_rad(alpha_deg);
  return spec;
}

// A centre on the roller at zero displacement: where the follower is at
// rest there (the cosine's foot, cam angle 0) the pitch curve stops and its
// curvature is infinite at that one sample, finite at its neighbours. That
// sample is a peak of its own (it used to be skipped as not finite, so a
// cusp could pass as no undercut); away from it the peaks are refined.
TEST(CamPeaks, AnInfiniteCurvatureSampleIsAPeakAsItStands) {
  const problems::CamProfile follower = cosine_profile(60.0);
  const geometry::CamSetup cam{1.0, 0.2, 1, {1.0, 0.0}};
  problems::CamSamples samples;
  const int n = 360;
  for (int i = 0; i < n; ++i) samples.add(kTwoPi * i / n, problems::follower_state(follower, kTwoPi * i / n));
  ASSERT_TRUE(std::isinf(geometry::pitch_curvature(cam, samples.state[0])));
  ASSERT_TRUE(std::isfinite(geometry::pitch_curvature(cam, samples.state[1])));
  ASSERT_TRUE(std::isfinite(geometry::pitch_curvature(cam, samples.state[n - 1])));
  const std::vector<problems::CamPeak> peaks = problems::curvature_peaks(cam, follower, samples);
  bool cusp = false;
  for (const problems::CamPeak& k : peaks) {
    if (k.theta == 0.0) {
      cusp = true;
      EXPECT_TRUE(std::isinf(k.value));
    } else {
      EXPECT_TRUE(std::isfinite(k.value)) << k.theta;
    }
  }
  EXPECT_TRUE(cusp);
}

TEST(CamDesign, CgalAndIpoptAgreeAndTheFineCheckHolds) {
  for (int dir : {-1, 1}) {
    problems::CamSpec spec = cosine_spec(60.0, 38.0);
    spec.cam_direction = dir;
    spec.allow_undercut = true;
    const problems::CamDesign d = problems::design_cam(spec);
    ASSERT_TRUE(d.feasible()) << d.outcome.reason;
    ASSERT_TRUE(d.same_problem);
    EXPECT_LT(d.cgal_ipopt_difference, 1e-6);
    EXPECT_LE(d.max_pressure_angle, spec.alpha_max + deg_to_rad(0.01));
    EXPECT_NEAR(d.half_amplitude, deg_to_rad(30), 1e-9);
    EXPECT_NEAR(d.base_radius, d.prime_radius - d.roller_radius, 1e-15);
  }
}

TEST(CamDesign, NoUndercutByDefault) {
  problems::CamSpec spec = cosine_spec(60.0, 50.0);
  spec.roller_ratio = 0.45;  // large roller: the smallest cam would undercut
  spec.allow_undercut = true;
  const problems::CamDesign loose = problems::design_cam(spec);
  spec.allow_undercut = false;
  const problems::CamDesign d = problems::design_cam(spec);
  ASSERT_TRUE(loose.feasible() && d.feasible());
  EXPECT_TRUE(loose.undercut);
  EXPECT_FALSE(d.undercut);
  EXPECT_GE(d.min_convex_pitch_rho, d.roller_radius * (1 + spec.undercut_margin_ratio) * (1 - 1e-6));
  EXPECT_GT(d.prime_radius, loose.prime_radius);
  EXPECT_LE(d.max_pressure_angle, spec.alpha_max + deg_to_rad(0.01));
}

// The shipped linkage's timing profile, cam CCW, no Ipopt cross-check.
problems::CamSpec fixture_ccw_spec() {
  const problems::TimingDocument t = fixture_timing();
  problems::CamSpec spec;
  spec.follower = problems::cam_profile(t, problems::CamProfile::Source::kTiming);
  spec.crank_direction = t.direction;
  spec.cam_direction = 1;
  spec.cross_check = false;
  return spec;
}

// The least radius where a closed curve is convex, from its points alone:
// the circle through each point and its neighbours.
double least_convex_radius(const std::vector<geometry::Point2>& p) {
  double area = 0;
  for (size_t i = 0; i < p.size(); ++i) area += p[i].x * p[(i + 1) % p.size()].y - p[(i + 1) % p.size()].x * p[i].y;
  double least = INFINITY;
  for (size_t i = 0; i < p.size(); ++i) {
    const geometry::Point2 a = p[(i + p.size() - 1) % p.size()], b = p[i], c = p[(i + 1) % p.size()];
    const double cross = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
    if (cross * area <= 0) continue;  // concave or straight
    const double ab = std::hypot(b.x - a.x, b.y - a.y), bc = std::hypot(c.x - b.x, c.y - b.y), ca = std::hypot(a.x - c.x, a.y - c.y);
    least = std::min(least, ab * bc * ca / (2 * std::abs(cross)));
  }
  return least;
}

TEST(CamDesign, ThePitchRadiusRatioHoldsOnThePitchCurveAndCostsCamSize) {
  problems::CamSpec spec = fixture_ccw_spec();
  spec.alpha_max = deg_to_rad(66.0);
  double previous = 0;
  for (double k : {1.1, 2.0, 3.0}) {
    spec.undercut_margin_ratio = k - 1;
    const problems::CamDesign d = problems::design_cam(spec);
    ASSERT_TRUE(d.feasible()) << k << ": " << d.outcome.reason;
    EXPECT_GE(d.min_convex_pitch_rho, k * d.roller_radius * (1 - 1e-6)) << k;
    // The pitch curve from positions alone (no curvature formula), 100 times
    // as finely as the design samples it: the nose of a sharp cam spans a
    // few of the drawing's 3600 points.
    const double L = spec.follower_length;
    const geometry::Point2 c = problems::to_physical(d.center, spec.crank_direction);
    const geometry::CamSetup cam{1.0, spec.roller_ratio, -spec.crank_direction * spec.cam_direction, {c.x / L, c.y / L}};
    std::vector<geometry::Point2> pitch;
    const int n = 360000;
    for (int i = 0; i < n; ++i) {
      const double theta = kTwoPi * i / n;
      pitch.push_back(geometry::pitch_point(cam, theta, problems::follower_state(spec.follower, theta)));
    }
    const double rho = least_convex_radius(pitch) * L;
    // The pressure limit holds as finely too, not only on the design's samples.
    double alpha = 0;
    for (int i = 0; i < n; ++i) {
      alpha = std::max(alpha, std::abs(geometry::pressure_angle(cam, problems::follower_state(spec.follower, kTwoPi * i / n))));
    }
    EXPECT_LE(alpha, spec.alpha_max + 1e-7) << k;
    EXPECT_NEAR(alpha, d.max_pressure_angle, 1e-9) << k;
    EXPECT_GE(rho, k * d.roller_radius * (1 - 1e-4)) << k;
    EXPECT_NEAR(rho, d.min_convex_pitch_rho, 1e-3 * d.min_convex_pitch_rho) << k;
    // The drawing's own points never show a sharper profile than that.
    EXPECT_GE(least_convex_radius(d.profile), (k - 1) * d.roller_radius * (1 - 1e-3)) << k;
    // A blunter cam is a larger one.
    EXPECT_GE(d.prime_radius, previous * (1 - 1e-9)) << k;
    previous = d.prime_radius;
  }
}

// The cam at a fixed pivot distance (the gears'), against the free optimum
// of the same problem: at the free optimum's own distance it is that cam
// (a 1-D search along a circle against CGAL's nearest point and Ipopt's
// undercut-free centre); elsewhere it holds every condition, sits at the
// distance asked to rounding, and is no smaller than the free cam.
TEST(CamDesign, AFixedPivotDistanceHoldsEveryConditionAndTheFreeOptimumIsItsOwn) {
  for (bool blunt : {false, true}) {
    problems::CamSpec spec = fixture_ccw_spec();
    spec.alpha_max = deg_to_rad(60.0);
    spec.undercut_margin_ratio = blunt ? 1.0 : 0.1;
    const problems::CamDesign free = problems::design_cam(spec);
    ASSERT_TRUE(free.feasible()) << free.outcome.reason;
    spec.pivot_distance = free.pivot_distance;
    const problems::CamDesign same = problems::design_cam(spec);
    ASSERT_TRUE(same.feasible()) << same.outcome.reason;
    EXPECT_NEAR(same.prime_radius, free.prime_radius, 1e-6 * free.prime_radius) << blunt;
    EXPECT_NEAR(std::hypot(same.center.x - free.center.x, same.center.y - free.center.y), 0.0, 1e-5 * free.pivot_distance) << blunt;
    for (double dd : {-0.002, 0.002, 0.01}) {
      spec.pivot_distance = free.pivot_distance + dd;
      const problems::CamDesign d = problems::design_cam(spec);
      if (!d.feasible()) {
        EXPECT_LT(dd, 0) << blunt << " " << dd << ": " << d.outcome.reason;  // only nearer the pivot may no cam exist
        continue;
      }
      EXPECT_NEAR(d.pivot_distance, spec.pivot_distance, 1e-12) << blunt << " " << dd;
      EXPECT_LE(d.max_pressure_angle, spec.alpha_max + 1e-7) << blunt << " " << dd;
      EXPECT_FALSE(d.undercut);
      EXPECT_GE(d.min_convex_pitch_rho, (1 + spec.undercut_margin_ratio) * d.roller_radius * (1 - 1e-6)) << blunt << " " << dd;
      EXPECT_GE(d.prime_radius, free.prime_radius * (1 - 1e-9)) << blunt << " " << dd;
    }
  }
}

TEST(CamDesign, InfeasibleLimitReportsTheSmallestFeasible) {
  const problems::CamSpec spec = cosine_spec(60.0, 29.0);
  const problems::CamDesign d = problems::design_cam(spec);
  EXPECT_FALSE(d.feasible());
  EXPECT_EQ(d.outcome.status, Status::kInfeasible);
  EXPECT_EQ(d.outcome.check, "alpha_max_deg");
  EXPECT_EQ(d.outcome.value, 29.0);
  EXPECT_GT(d.outcome.bound, 30.0);
  EXPECT_LT(d.outcome.bound, 30.2);
  EXPECT_NE(d.outcome.reason.find("smallest feasible"), std::string::npos);
}

TEST(CamAlphaChoice, SmallestLimitWhoseCamFitsTheBound) {
  problems::CamSpec spec = cosine_spec(60.0, 45.0);
  spec.cross_check = false;
  const double step = deg_to_rad(0.1), bound = 0.5;
  const problems::AlphaChoice c = problems::smallest_alpha_within(spec, bound, deg_to_rad(80), step);
  ASSERT_TRUE(c.outcome.solved()) << c.outcome.reason;
  EXPECT_GT(c.alpha, deg_to_rad(30));  // no cam at or below half the stroke
  EXPECT_NEAR(std::remainder(c.alpha, step), 0.0, 1e-12);
  spec.alpha_max = c.alpha;
  const problems::CamDesign at = problems::design_cam(spec);
  ASSERT_TRUE(at.feasible());
  EXPECT_LE(at.pivot_distance, bound);
  spec.alpha_max = c.alpha - step;  // one grid step below: no cam, or one too large
  const problems::CamDesign below = problems::design_cam(spec);
  EXPECT_TRUE(!below.feasible() || below.pivot_distance > bound) << below.pivot_distance;
  // A bound no cam meets is reported with the bound.
  const problems::AlphaChoice none = problems::smallest_alpha_within(spec, 0.01, deg_to_rad(80), step);
  EXPECT_EQ(none.outcome.status, Status::kInfeasible);
  EXPECT_NE(none.outcome.reason.find("pivot distance bound 0.01 m"), std::string::npos) << none.outcome.reason;
  EXPECT_EQ(none.outcome.check, "pivot_distance_m");
  EXPECT_EQ(none.outcome.bound, 0.01);
  EXPECT_GT(none.outcome.value, 0.01);  // the smallest cam at the top of the range
}

// --- the stage on the shipped linkage ---------------------------------------

TEST(CamSimulation, TheCamMakesTheTimingItWasDesignedFor) {
  const problems::TimingDocument t = fixture_timing();
  problems::CamSpec spec;
  spec.follower = problems::cam_profile(t, problems::CamProfile::Source::kTiming);
  spec.crank_direction = t.direction;
  spec.alpha_max = deg_to_rad(58);
  spec.cross_check = false;
  for (int dir : {-1, 1}) {
    spec.cam_direction = dir;
    const problems::CamDesign d = problems::design_cam(spec);
    ASSERT_TRUE(d.feasible()) << d.outcome.reason;
    const problems::CamSimulation s = problems::simulate_cam(t, spec, d, 0.015);
    EXPECT_LT(s.max_crank_error_deg, 0.05);
    EXPECT_LT(s.max_timing_error_deg, 0.05);
    EXPECT_LE(s.right.outside_band, s.linkage_outside_band);
    EXPECT_LE(s.left.outside_band, s.linkage_outside_band);
    EXPECT_EQ(s.right.ik_failures + s.left.ik_failures, 0);
    EXPECT_NEAR(s.phase_shift_percent, 50.0, 1.0);
    EXPECT_LT(s.right.max_ankle_error_m, 0.005);
  }
}

TEST(CamDesign, UndercutFreeCamIsFoundWhereTheRegionOptimumUndercuts) {
  // CCW on the shipped linkage's profile: from about 56 deg the smallest
  // pressure-feasible cam undercuts, and from the region optimum alone Ipopt
  // found no undercut-free cam at 62, 66, 68 and 70 deg.
  problems::CamSpec spec = fixture_ccw_spec();
  double previous = INFINITY;
  for (double alpha : {58.0, 62.0, 66.0, 70.0}) {
    spec.alpha_max = deg_to_rad(alpha);
    const problems::CamDesign d = problems::design_cam(spec);
    ASSERT_TRUE(d.feasible()) << alpha << " deg: " << d.outcome.reason;
    EXPECT_FALSE(d.undercut) << alpha;
    EXPECT_GE(d.min_convex_pitch_rho, d.roller_radius * (1 + spec.undercut_margin_ratio) * (1 - 1e-6)) << alpha;
    EXPECT_LE(d.max_pressure_angle, spec.alpha_max + deg_to_rad(0.01)) << alpha;
    // A larger limit admits every cam a smaller one did.
    EXPECT_LE(d.prime_radius, previous * (1 + 1e-6)) << alpha;
    previous = d.prime_radius;
  }
}

struct DxfReader : DL_CreationAdapter {
  std::map<std::string, std::vector<Point2>> polylines;
  std::vector<double> circles;
  std::string current;
  void addPolyline(const DL_PolylineData&) override { current = getAttributes().getLayer(); }
  void addVertex(const DL_VertexData& v) override { polylines[current].push_back({v.x / 1000, v.y / 1000}); }
  void addCircle(const DL_CircleData& c) override { circles.push_back(c.radius / 1000); }
};

TEST(CamDrawing, DxfReadsBackToTheProfile) {
  const problems::CamDesign d = problems::design_cam(cosine_spec(60.0, 40.0));
  ASSERT_TRUE(d.feasible());
  const std::string path = ::testing::TempDir() + "/cam_test.dxf";
  write_cam_dxf(path, d);
  DxfReader reader;
  DL_Dxf dxf;
  ASSERT_TRUE(dxf.in(path, &reader));
  ASSERT_EQ(reader.polylines["PROFILE"].size(), d.profile.size());
  for (size_t i = 0; i < d.profile.size(); ++i) {
    EXPECT_NEAR(reader.polylines["PROFILE"][i].x, d.profile[i].x, 1e-6);
    EXPECT_NEAR(reader.polylines["PROFILE"][i].y, d.profile[i].y, 1e-6);
  }
  ASSERT_EQ(reader.polylines["PITCH"].size(), d.pitch_curve.size());
  ASSERT_EQ(reader.circles.size(), 1u);
  EXPECT_NEAR(reader.circles[0], d.base_radius, 1e-6);
  std::remove(path.c_str());
}

// The DXF's (group code, value) pairs, values trimmed.
std::vector<std::pair<int, std::string>> dxf_pairs(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::pair<int, std::string>> out;
  std::string code, value;
  while (std::getline(in, code) && std::getline(in, value)) {
    auto trim = [](std::string v) {
      v.erase(0, v.find_first_not_of(" \r"));
      v.erase(v.find_last_not_of(" \r") + 1);
      return v;
    };
    out.emplace_back(std::stoi(trim(code)), trim(value));
  }
  return out;
}

// The dimension style names its text style by handle (group 340): it must
// be the handle of the STYLE record the drawing writes, not whatever the
// writer held before, so the same cam gives the same bytes on every run.
TEST(CamDrawing, TheDimensionStyleNamesTheWrittenTextStyle) {
  const problems::CamDesign d = problems::design_cam(cosine_spec(60.0, 40.0));
  ASSERT_TRUE(d.feasible());
  const std::string text = cam_dxf_text(d);
  const auto pairs = dxf_pairs(text);
  std::string style_handle, dimstyle_text_style, record;
  for (size_t i = 0; i < pairs.size(); ++i) {
    const auto& [code, value] = pairs[i];
    if (code == 100) record = value;
    if (record == "AcDbTextStyleTableRecord" && code == 2 && value == "Standard") {
      for (size_t k = i; k-- > 0;) {
        if (pairs[k].first == 5) {
          style_handle = pairs[k].second;
          break;
        }
      }
    }
    if (record == "AcDbDimStyleTableRecord" && code == 340) dimstyle_text_style = value;
  }
  ASSERT_FALSE(style_handle.empty()) << "no STYLE record named Standard";
  EXPECT_EQ(dimstyle_text_style, style_handle);
  EXPECT_EQ(cam_dxf_text(d), text);
}

}  // namespace
}  // namespace synth
