#include "geometry/fourbar.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/units.h"
#include "tests/support/sample_linkage.h"

namespace synth::geometry {
namespace {

TEST(FourBar, LoopClosesWithLinkLengths) {
  const FourBar fb = sample_linkage();
  for (int k = 0; k < 36; ++k) {
    const double th = kTwoPi * k / 36;
    FourBarPose<double> p;
    ASSERT_TRUE(fourbar_pose(fb.p.data(), fb.branch, th, &p));
    EXPECT_NEAR(std::hypot(p.bx - fb.pivot_x(), p.by - fb.pivot_y()), fb.crank(), 1e-12);
    EXPECT_NEAR(std::hypot(p.cx - p.bx, p.cy - p.by), fb.coupler(), 1e-12);
    EXPECT_NEAR(std::hypot(p.cx - fb.rocker_pivot_x(), p.cy - fb.rocker_pivot_y()), fb.rocker(), 1e-12);
    EXPECT_NEAR(std::hypot(p.px - p.bx, p.py - p.by), fb.p[kPointDistance], 1e-12);
  }
}

TEST(FourBar, ParallelogramKeepsCouplerParallelToFrame) {
  // a = c, b = d: a change-point linkage. For 0 < theta < pi the branch with C
  // to the left of B->D is the parallelogram, C = B + (D - A).
  FourBar fb;
  fb.p = {0.0, 0.0, 0.1, 0.3, 0.1, 0.3, 0.0, 0.15, 0.0};
  fb.branch = 1;
  for (double th : {0.3, 1.0, 2.0, 2.8}) {
    FourBarPose<double> p;
    ASSERT_TRUE(fourbar_pose(fb.p.data(), fb.branch, th, &p));
    EXPECT_NEAR(p.cx, p.bx + 0.3, 1e-12);
    EXPECT_NEAR(p.cy, p.by, 1e-12);
    EXPECT_NEAR(p.px, 0.1 * std::cos(th) + 0.15, 1e-12);  // P translates with B
    EXPECT_NEAR(p.py, 0.1 * std::sin(th), 1e-12);
  }
}

TEST(FourBar, CouplerDerivativeMatchesFiniteDifference) {
  const FourBar fb = sample_linkage();
  const double h = 1e-6;
  for (int k = 0; k < 24; ++k) {
    const double th = kTwoPi * k / 24 + 0.1;
    double x, y, dx, dy, xp, yp, xm, ym;
    ASSERT_TRUE(coupler_point(fb, th, &x, &y, &dx, &dy));
    ASSERT_TRUE(coupler_point(fb, th + h, &xp, &yp));
    ASSERT_TRUE(coupler_point(fb, th - h, &xm, &ym));
    EXPECT_NEAR(dx, (xp - xm) / (2 * h), 1e-7);
    EXPECT_NEAR(dy, (yp - ym) / (2 * h), 1e-7);
  }
}

TEST(FourBar, CouplerDerivativeMatchesEq219) {
  // Dissertation Eq. 2.18 and Eq. 2.19 in the frame-aligned coordinates (A at the origin, D on +x).
  FourBar fb = sample_linkage();
  fb.p[kPivotX] = fb.p[kPivotY] = 0.0;
  fb.p[kFrameAngle] = 0.0;
  const double a = fb.crank(), b = fb.coupler(), d = fb.frame(), e = fb.p[kPointDistance], g = fb.p[kPointAngle];
  for (double th : {0.2, 1.3, 2.9, 4.4}) {
    FourBarPose<double> p;
    ASSERT_TRUE(fourbar_pose(fb.p.data(), fb.branch, th, &p));
    const double phi = std::atan2(p.cy - p.by, p.cx - p.bx);
    const double dphi = (a * b * std::sin(phi - th) + a * d * std::sin(th)) / (a * b * std::sin(phi - th) - b * d * std::sin(phi));
    double x, y, dx, dy;
    ASSERT_TRUE(coupler_point(fb, th, &x, &y, &dx, &dy));
    EXPECT_NEAR(dx, -a * std::sin(th) - e * std::sin(phi + g) * dphi, 1e-10);
    EXPECT_NEAR(dy, a * std::cos(th) + e * std::cos(phi + g) * dphi, 1e-10);
  }
}

TEST(FourBar, TransmissionRangeMatchesDenseSampling) {
  const FourBar fb = sample_linkage();
  double lo, hi;
  ASSERT_TRUE(transmission_range(fb, &lo, &hi));
  double slo = 10, shi = -10;
  for (int k = 0; k < 20000; ++k) {
    const double mu = transmission_angle(fb, kTwoPi * k / 20000);
    slo = std::min(slo, mu);
    shi = std::max(shi, mu);
  }
  EXPECT_NEAR(lo, slo, 1e-6);
  EXPECT_NEAR(hi, shi, 1e-6);
  EXPECT_LT(lo, hi);
}

TEST(FourBar, LoopFailsToCloseWhenTooShort) {
  FourBar fb;
  fb.p = {0, 0, 0.5, 0.1, 0.1, 1.0, 0, 0.1, 0};  // coupler + rocker cannot span |BD| >= 0.5
  FourBarPose<double> p;
  EXPECT_FALSE(fourbar_pose(fb.p.data(), 1, 0.0, &p));
  double lo, hi;
  EXPECT_FALSE(transmission_range(fb, &lo, &hi));
}

TEST(Grashof, Classification) {
  EXPECT_EQ(grashof_class(1, 3, 2.5, 3), GrashofClass::kCrankRocker);
  EXPECT_EQ(grashof_class(3, 3, 2.5, 1), GrashofClass::kDoubleCrank);
  EXPECT_EQ(grashof_class(3, 3, 1, 2.5), GrashofClass::kRockerCrank);
  EXPECT_EQ(grashof_class(3, 1, 3, 2.5), GrashofClass::kDoubleRockerGrashof);
  EXPECT_EQ(grashof_class(1, 2, 2, 1), GrashofClass::kChangePoint);  // parallelogram: s + l = p + q
  EXPECT_EQ(grashof_class(2, 3, 3, 4.5), GrashofClass::kNonGrashof);  // 2 + 4.5 > 3 + 3
}

TEST(Grashof, CrankRockerTurnsFullyNonGrashofDoesNot) {
  FourBar ok;
  ok.p = {0, 0, 1, 3, 2.5, 3, 0, 1, 0};
  for (const CurveSample& s : sample_coupler_curve(ok, 720)) EXPECT_TRUE(s.valid);
  FourBar bad;
  bad.p = {0, 0, 2, 3, 3, 4.5, 0, 1, 0};
  int invalid = 0;
  for (const CurveSample& s : sample_coupler_curve(bad, 720)) invalid += s.valid ? 0 : 1;
  EXPECT_GT(invalid, 0);
}

}  // namespace
}  // namespace synth::geometry
