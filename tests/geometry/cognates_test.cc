#include "geometry/cognates.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/units.h"

namespace synth::geometry {
namespace {

FourBar design() {
  FourBar fb;
  fb.p = {0.2546, -0.2199, 0.1195, 0.2225, 0.2980, 0.3267, deg_to_rad(140.84), 0.6919, deg_to_rad(42.39)};
  fb.branch = 1;
  return fb;
}

class CognateCurves : public ::testing::TestWithParam<int> {};

TEST_P(CognateCurves, TraceTheSameCoupler) {
  FourBar fb = design();
  fb.branch = GetParam();
  const CognatePair pair = roberts_cognates(fb, 0.3);
  for (const Cognate* c : {&pair.crank_cognate, &pair.coupler_cognate}) {
    for (int k = 0; k < 360; ++k) {
      const double th = kTwoPi * k / 360;
      double x, y, input;
      ASSERT_TRUE(coupler_point(fb, th, &x, &y));
      ASSERT_TRUE(cognate_input_angle(fb, *c, th, &input));
      // The crank cognate keeps its branch over the turn. The coupler cognate's input
      // oscillates, and at each end of its swing it passes onto its other branch.
      double err = 1e300;
      for (int branch : {c->linkage.branch, -c->linkage.branch}) {
        FourBar cog = c->linkage;
        cog.branch = branch;
        double cx, cy;
        if (coupler_point(cog, input, &cx, &cy)) err = std::min(err, std::hypot(cx - x, cy - y));
        if (c->follows_crank) break;
      }
      EXPECT_LT(err, 1e-9) << (c->follows_crank ? "crank" : "coupler") << " cognate at " << k;
    }
  }
}
INSTANTIATE_TEST_SUITE_P(BothBranches, CognateCurves, ::testing::Values(1, -1));

TEST(Cognates, CrankCognateOfCrankRockerIsCrankRockerCouplerCognateIsNot) {
  const CognatePair pair = roberts_cognates(design(), 0.0);
  const FourBar& k = pair.crank_cognate.linkage;
  const FourBar& c = pair.coupler_cognate.linkage;
  EXPECT_EQ(grashof_class(k.crank(), k.coupler(), k.rocker(), k.frame()), GrashofClass::kCrankRocker);
  EXPECT_NE(grashof_class(c.crank(), c.coupler(), c.rocker(), c.frame()), GrashofClass::kCrankRocker);
  // The three fixed pivots: A and D shared, the third O common to both cognates.
  EXPECT_NEAR(k.pivot_x(), c.rocker_pivot_x(), 1e-12);
  EXPECT_NEAR(k.pivot_y(), c.rocker_pivot_y(), 1e-12);
  EXPECT_NEAR(k.rocker_pivot_x(), design().rocker_pivot_x(), 1e-12);
  EXPECT_NEAR(c.pivot_x(), design().pivot_x(), 1e-12);
}

TEST(Cognates, CognateOfCognateRecoversTheOriginalCurve) {
  const FourBar fb = design();
  const CognatePair first = roberts_cognates(fb, 0.0);
  const CognatePair second = roberts_cognates(first.crank_cognate.linkage, first.crank_cognate.phase);
  double x, y, in1, cx, cy;
  for (double th : {0.1, 1.7, 3.3, 5.0}) {
    ASSERT_TRUE(coupler_point(fb, th, &x, &y));
    in1 = th + first.crank_cognate.phase + second.crank_cognate.phase;
    ASSERT_TRUE(coupler_point(second.crank_cognate.linkage, in1, &cx, &cy));
    EXPECT_NEAR(cx, x, 1e-9);
    EXPECT_NEAR(cy, y, 1e-9);
  }
}

}  // namespace
}  // namespace synth::geometry
