#include "problems/linkage/linkage_tolerance.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "common/read_file.h"
#include "common/units.h"
#include "geometry/coupler_reach.h"
#include "problems/linkage/linkage_evaluation.h"
#include "trainer/timing_stage.h"
#include "trainer/linkage_stage.h"

namespace synth::problems {
namespace {

// The shipped H = 1.75 m linkage (tests/data) with its own crank angles,
// and the problem it was made for: the knee margin of 0.5 deg checked at
// the gait samples only, no reach margin.
struct Fixture {
  SynthesisSpec spec;
  LinkageState design;
};
Fixture fixture(double reach_margin_m) {
  const std::string path = std::string(SYNTH_TEST_DATA) + "/linkage-H1.75.json";
  const TimingContext ctx = timing_context_from_linkage(read_text_file(path, "fixture"), path, "", nullptr);
  LinkageStageOptions o;
  o.height_m = 1.75;
  o.reach_margin_m = reach_margin_m;
  Fixture f{linkage_spec(o, nullptr), {}};
  f.design.linkage = ctx.linkage;
  f.design.theta = ctx.design_theta;
  f.design.direction = ctx.design_direction;
  return f;
}

double full_reach(const SynthesisSpec& s) { return s.leg->leg.thigh + s.leg->leg.shank; }

TEST(LegReach, SafeAtTheSamplesButOverreachingBetweenThemIsRefused) {
  const Fixture f = fixture(0.0);
  const LinkageEvaluation ev = evaluate_linkage(f.spec, f.design);
  // Every gait sample is inside the leg's reach and its bands ...
  EXPECT_EQ(ev.ik_failures, 0);
  EXPECT_EQ(ev.outside_band, 0);
  for (const geometry::Point2& p : ev.matched) EXPECT_LT(std::hypot(p.x, p.y), full_reach(f.spec));
  // ... but between two of them the coupler curve passes beyond thigh + shank.
  ASSERT_FALSE(ev.feasible());
  const auto v = std::find_if(ev.violations.begin(), ev.violations.end(),
                              [](const Violation& x) { return x.check == "reach_margin_m"; });
  ASSERT_NE(v, ev.violations.end());
  EXPECT_LT(v->value, 0.0);  // beyond full extension
  EXPECT_NEAR(ev.reach_margin, full_reach(f.spec) - ev.reach.farthest, 1e-15);
  // An independent scan at every 0.1 deg of crank finds the same overreach.
  double scan = 0;
  for (int k = 0; k < 3600; ++k) {
    double x = 0, y = 0;
    ASSERT_TRUE(geometry::coupler_point(f.design.linkage, kTwoPi * k / 3600, &x, &y));
    scan = std::max(scan, std::hypot(x, y));
  }
  EXPECT_GT(scan, full_reach(f.spec));
  EXPECT_NEAR(scan, ev.reach.farthest, 1e-6);
  EXPECT_GE(ev.reach.farthest, scan);
}

TEST(LegReach, ReachMarginTightensTheKneeFloor) {
  const Fixture f = fixture(1e-3);
  const LegConditions& L = *f.spec.leg;
  EXPECT_NEAR(L.max_reach(), full_reach(f.spec) - 1e-3, 1e-15);
  // At 1 mm inside full reach a 0.43 m thigh and shank flex the knee by about 5.5 deg.
  EXPECT_NEAR(rad_to_deg(L.knee_floor()), 5.53, 0.01);
  EXPECT_NEAR(std::sqrt(geometry::reach2_at_knee(L.leg, L.knee_floor())), L.max_reach(), 1e-12);
}

TEST(LinkageTolerance, SensitivitiesEqualCentralDifferencesOfTheExactFigures) {
  const Fixture f = fixture(0.0);
  ToleranceOptions o;
  o.machines = 0;
  const ToleranceResult r = linkage_tolerance(*f.spec.leg, f.spec.targets, f.design, o);
  ASSERT_EQ(r.sensitivity.size(), static_cast<size_t>(kNumDrawingDims));
  const DrawingDims q0 = drawing_dims(f.design.linkage);
  const double full = full_reach(f.spec);
  for (int k = 0; k < kNumDrawingDims; ++k) {
    constexpr double h = 1e-6;
    DrawingDims qp = q0, qm = q0;
    qp[static_cast<size_t>(k)] += h;
    qm[static_cast<size_t>(k)] -= h;
    // The margin's derivative is its partial at the farthest angle (the
    // envelope theorem): the exact margins of the two machines differenced.
    const double mp = full - geometry::coupler_reach(from_drawing_dims(qp, 1), {0, 0}).farthest;
    const double mm = full - geometry::coupler_reach(from_drawing_dims(qm, 1), {0, 0}).farthest;
    EXPECT_NEAR(r.sensitivity[static_cast<size_t>(k)].reach_margin, (mp - mm) / (2 * h), 1e-4) << r.sensitivity[k].name;
    // The ankle's largest derivative over the samples.
    double largest = 0;
    for (double theta : f.design.theta) {
      double xp = 0, yp = 0, xm = 0, ym = 0;
      geometry::coupler_point(from_drawing_dims(qp, 1), theta, &xp, &yp);
      geometry::coupler_point(from_drawing_dims(qm, 1), theta, &xm, &ym);
      largest = std::max(largest, std::hypot(xp - xm, yp - ym) / (2 * h));
    }
    EXPECT_NEAR(r.sensitivity[static_cast<size_t>(k)].ankle, largest, 1e-6) << r.sensitivity[k].name;
  }
}

TEST(LinkageTolerance, LinearizedWorstCaseBoundsTheMonteCarloAndIsAttainedAtItsCorner) {
  const Fixture f = fixture(0.0);
  ToleranceOptions o;
  o.machines = 1000;
  const ToleranceResult r = linkage_tolerance(*f.spec.leg, f.spec.targets, f.design, o);
  EXPECT_EQ(r.machines, 1000);
  const double full = full_reach(f.spec);
  EXPECT_LT(r.worst_reach_margin, r.reach_margin);
  EXPECT_GE(r.mc_min_reach_margin, r.worst_reach_margin - 1e-5);  // second order at 0.5 mm
  EXPECT_LE(r.mc_min_reach_margin, r.mc_p05_reach_margin);
  EXPECT_GE(r.mc_max_path_error, r.max_path_error - 1e-3);
  EXPECT_LE(r.mc_max_path_error, r.worst_path_error + 1e-5);
  // The machine at the corner the derivatives point to, judged exactly.
  DrawingDims q = drawing_dims(f.design.linkage);
  std::array<double, kNumDrawingDims> dx, dy;
  double x = 0, y = 0;
  ASSERT_TRUE(geometry::coupler_point_sensitivity(f.design.linkage.p.data(), 1, r.worst_reach_theta, &x, &y, &dx, &dy));
  for (int k = 0; k < kNumDrawingDims; ++k) {
    const double dr = (x * dx[static_cast<size_t>(k)] + y * dy[static_cast<size_t>(k)]) / std::hypot(x, y);
    q[static_cast<size_t>(k)] += dr > 0 ? o.length : -o.length;
  }
  const double corner = full - geometry::coupler_reach(from_drawing_dims(q, 1), {0, 0}).farthest;
  EXPECT_NEAR(corner, r.worst_reach_margin, 2e-5);
  EXPECT_LE(corner, r.worst_reach_margin + 2e-5);
  // Deterministic for a seed.
  const ToleranceResult again = linkage_tolerance(*f.spec.leg, f.spec.targets, f.design, o);
  EXPECT_EQ(again.mc_min_reach_margin, r.mc_min_reach_margin);
  EXPECT_EQ(again.overreaching, r.overreaching);
  o.seed = 2;
  EXPECT_NE(linkage_tolerance(*f.spec.leg, f.spec.targets, f.design, o).mc_min_reach_margin, r.mc_min_reach_margin);
}

TEST(LinkageTolerance, NoToleranceNoWorseThanNominal) {
  const Fixture f = fixture(0.0);
  ToleranceOptions o;
  o.length = 0.0;
  o.machines = 10;
  const ToleranceResult r = linkage_tolerance(*f.spec.leg, f.spec.targets, f.design, o);
  EXPECT_NEAR(r.worst_reach_margin, r.reach_margin, 1e-7);  // the 0.1 deg grid against the refined extremum
  EXPECT_NEAR(r.mc_min_reach_margin, r.reach_margin, 1e-15);
  EXPECT_NEAR(r.worst_path_error, r.max_path_error, 1e-15);
  EXPECT_NEAR(r.worst_knee_band_margin, r.knee_band_margin, 1e-15);
}

}  // namespace
}  // namespace synth::problems
