// Pedalling motion model and the accelerometer error analysis.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "common/units.h"
#include "geometry/limb_accel.h"
#include "problems/sensing/pedalling_motion.h"
#include "problems/sensing/sensor_error.h"
#include "problems/sensing/sensor_study.h"

namespace synth::problems {
namespace {

TEST(PedallingMotion, ConsistentRatesAreTheDerivativesOfTheGeometry) {
  const PedallingSetup s = thesis_setup(0.2, MotionMode::kConsistent);
  const double h = 1e-5;
  for (double th = 0.1; th < kTwoPi; th += 0.4) {
    const auto a = pedalling_state(s, th - h), b = pedalling_state(s, th), c = pedalling_state(s, th + h);
    // d/dt = omega1 d/dtheta1 (constant crank speed).
    EXPECT_NEAR(b.omega3, s.crank_speed * (c.theta03 - a.theta03) / (2 * h), 1e-5);
    EXPECT_NEAR(b.omega4, s.crank_speed * (c.theta04 - a.theta04) / (2 * h), 1e-5);
    EXPECT_NEAR(b.alpha3, s.crank_speed * (c.omega3 - a.omega3) / (2 * h), 1e-4);
    EXPECT_NEAR(b.alpha4, s.crank_speed * (c.omega4 - a.omega4) / (2 * h), 1e-4);
  }
}

TEST(PedallingMotion, TheInverseModelFindsTheHipAtRestInTheConsistentModel) {
  const PedallingSetup s = thesis_setup(0.3, MotionMode::kConsistent);
  for (double th = 0.0; th < kTwoPi; th += 0.3) {
    const geometry::LimbState<double> st = pedalling_state(s, th);
    geometry::LimbSolution<double> sol;
    ASSERT_TRUE(geometry::limb_inverse(s.params, st.theta1, st.omega1, st.alpha1, st.theta2, st.omega2, st.alpha2,
                                       geometry::accelerometer_readings(s.params, st), &sol));
    EXPECT_NEAR(sol.thigh.proximal.x, 0.0, 1e-9);
    EXPECT_NEAR(sol.thigh.proximal.y, 0.0, 1e-9);
  }
  // The thesis's constant rates are not a motion of this linkage: its hip moves.
  const PedallingSetup t = thesis_setup(0.3, MotionMode::kThesis);
  const geometry::LimbState<double> st = pedalling_state(t, 1.0);
  geometry::LimbSolution<double> sol;
  geometry::limb_inverse(t.params, st.theta1, st.omega1, st.alpha1, st.theta2, st.omega2, st.alpha2,
                         geometry::accelerometer_readings(t.params, st), &sol);
  EXPECT_GT(std::hypot(sol.thigh.proximal.x, sol.thigh.proximal.y), 0.1);
}

TEST(PedallingMotion, OmegaSignRecoveredByContinuityThroughZero) {
  const PedallingSetup s = thesis_setup(0.3, MotionMode::kConsistent);
  // The starting signs are given (a single row does not carry them); continuity does the rest.
  const geometry::LimbState<double> start = pedalling_state(s, 0.0);
  geometry::OmegaContinuity calf(start.omega3 >= 0 ? 1 : -1), thigh(start.omega4 >= 0 ? 1 : -1);
  int sign_changes = 0;
  double previous = start.omega3;
  for (int i = 0; i < 720; ++i) {
    const geometry::LimbState<double> st = pedalling_state(s, kTwoPi * i / 720);
    geometry::LimbSolution<double> sol;
    geometry::limb_inverse(s.params, st.theta1, st.omega1, st.alpha1, st.theta2, st.omega2, st.alpha2,
                           geometry::accelerometer_readings(s.params, st), &sol);
    EXPECT_NEAR(calf.next(sol.calf.omega2), st.omega3, 1e-6) << "sample " << i;
    EXPECT_NEAR(thigh.next(sol.thigh.omega2), st.omega4, 1e-6) << "sample " << i;
    sign_changes += (st.omega3 >= 0) != (previous >= 0);
    previous = st.omega3;
  }
  EXPECT_GE(sign_changes, 2);  // the calf swings both ways in a revolution
}

TEST(SensorError, LinearAndMonteCarloAgreeAtOnePercent) {
  for (MotionMode mode : {MotionMode::kThesis, MotionMode::kConsistent}) {
    for (double sep : {0.2, 0.3}) {
      SensorErrorOptions o;
      o.precision = 0.01;
      o.crank_samples = 72;
      o.monte_carlo = 4000;
      const SensorError e = sensor_error(thesis_setup(sep, mode), o);
      EXPECT_NEAR(e.calf.max_monte_carlo, e.calf.max_linear, 0.10 * e.calf.max_linear);
      EXPECT_NEAR(e.thigh.max_monte_carlo, e.thigh.max_linear, 0.10 * e.thigh.max_linear);
      EXPECT_NEAR(e.calf.mean_monte_carlo, e.calf.mean_linear, 0.10 * e.calf.mean_linear);
      EXPECT_LE(e.calf.max_linear, e.calf.max_bound + 1e-12);  // RSS never exceeds the sum
    }
  }
}

TEST(SensorError, ScalesWithPrecisionAndFallsWithSeparation) {
  SensorErrorOptions o;
  o.monte_carlo = 0;
  o.crank_samples = 90;
  o.precision = 0.01;
  const SensorError one = sensor_error(thesis_setup(0.2, MotionMode::kThesis), o);
  o.precision = 0.05;
  const SensorError five = sensor_error(thesis_setup(0.2, MotionMode::kThesis), o);
  const SensorError wide = sensor_error(thesis_setup(0.3, MotionMode::kThesis), o);
  EXPECT_NEAR(five.calf.max_linear, 5 * one.calf.max_linear, 1e-9);
  EXPECT_LT(wide.calf.max_linear, five.calf.max_linear);
  EXPECT_LT(wide.thigh.max_linear, five.thigh.max_linear);
}

TEST(SensorError, RejectsZeroSeparationAndPrecision) {
  SensorErrorOptions o;
  EXPECT_THROW(sensor_error(thesis_setup(0.0, MotionMode::kThesis), o), InputError);
  o.precision = 0.0;
  EXPECT_THROW(sensor_error(thesis_setup(0.2, MotionMode::kThesis), o), InputError);
}

TEST(SensorError, DeterministicForASeed) {
  SensorErrorOptions o;
  o.crank_samples = 12;
  o.monte_carlo = 500;
  o.seed = 9;
  const SensorError a = sensor_error(thesis_setup(0.2, MotionMode::kThesis), o);
  const SensorError b = sensor_error(thesis_setup(0.2, MotionMode::kThesis), o);
  EXPECT_EQ(a.calf.monte_carlo_deg, b.calf.monte_carlo_deg);
}

}  // namespace
}  // namespace synth::problems

#include "problems/sensing/sensor_placement.h"

namespace synth::problems {
namespace {

TEST(SensorPlacement, NoWorseThanTheThesisAndNoGridPointBeatsIt) {
  const PedallingSetup setup = thesis_setup(0.30, MotionMode::kThesis);
  PlacementOptions o;
  o.error.precision = 0.03;
  o.crank_samples = 36;
  o.starts = 3;
  const Placement p = optimize_placement(setup, o);
  EXPECT_LE(p.max_deg, p.reference_max_deg + 1e-9);
  // Brute force over positions along the calf at the allowed offsets.
  double grid_best = INFINITY;
  for (double x1 = 0.0; x1 >= -0.4001; x1 -= 0.1) {
    for (double x2 = 0.0; x2 >= -0.4001; x2 -= 0.1) {
      for (double y : {-0.07, -0.05, -0.03}) {
        if (std::abs(x1 - x2) < 0.05) continue;
        PedallingSetup s = setup;
        s.params.rc1 = {x1, y};
        s.params.rc2 = {x2, y};
        double worst = 0;
        for (int i = 0; i < 360; ++i) worst = std::max(worst, rad_to_deg(linear_uncertainty(s, kTwoPi * i / 360, o.error).calf));
        grid_best = std::min(grid_best, worst);
      }
    }
  }
  EXPECT_LE(p.max_deg, grid_best + 1e-6);
  EXPECT_GE(p.r1.y, o.y_min - 1e-12);
  EXPECT_LE(p.r1.y, o.y_max + 1e-12);
}

TEST(SensorPlacement, RejectsImpossibleBounds) {
  PlacementOptions o;
  o.joint_margin = 0.3;  // nothing left of a 0.40 m calf
  EXPECT_THROW(optimize_placement(thesis_setup(0.3, MotionMode::kThesis), o), InputError);
}

}  // namespace
}  // namespace synth::problems

namespace synth::problems {
namespace {

TEST(SensorError, NearSingularPlacementGivesALargeFiniteError) {
  SensorErrorOptions o;
  o.crank_samples = 36;
  o.monte_carlo = 0;
  const SensorError normal = sensor_error(thesis_setup(0.2, MotionMode::kThesis), o);
  const SensorError tiny = sensor_error(thesis_setup(1e-5, MotionMode::kThesis), o);
  EXPECT_TRUE(std::isfinite(tiny.calf.max_linear));
  EXPECT_GT(tiny.calf.max_linear, 1000 * normal.calf.max_linear);
}

// Two precisions, one segment, a coarse cycle, no Monte Carlo.
SensorStudyOptions small_study(const char* segment) {
  SensorStudyOptions o;
  o.precision_percent = {1, 5};
  o.calf = std::string(segment) == "calf";
  o.thigh = !o.calf;
  o.error.monte_carlo = 0;
  o.error.crank_samples = 36;
  return o;
}

// The study is the error analysis of each separation and precision, in
// that order, for the segments asked for; each step is announced first.
TEST(SensorStudy, RowsAreTheErrorOfEachSeparationAndPrecision) {
  const SensorStudyOptions o = small_study("calf");
  const std::vector<SeparatedSetup> setups = {{0.2, thesis_setup(0.2, MotionMode::kThesis)},
                                              {0.3, thesis_setup(0.3, MotionMode::kThesis)}};
  std::vector<std::string> steps;
  const SensorStudy study = sensor_study(setups, o, [&](const std::string& step) { steps.push_back(step); });
  ASSERT_EQ(study.errors.size(), 4u);
  EXPECT_TRUE(study.placements.empty());
  EXPECT_EQ(steps.front(), "separation 0.2 m, precision 1 %");
  EXPECT_EQ(steps.back(), "separation 0.3 m, precision 5 %");
  for (size_t i = 0; i < study.errors.size(); ++i) {
    const SensorErrorRow& r = study.errors[i];
    EXPECT_EQ(r.segment, "calf");
    EXPECT_EQ(r.separation, i < 2 ? 0.2 : 0.3);
    EXPECT_EQ(r.precision_percent, i % 2 ? 5.0 : 1.0);
    SensorErrorOptions e = o.error;
    e.precision = r.precision_percent / 100;
    EXPECT_EQ(r.error.max_linear, sensor_error(thesis_setup(r.separation, MotionMode::kThesis), e).calf.max_linear);
  }
}

// The placement is optimized at the largest precision, against the last
// (widest) separation's own placement.
TEST(SensorStudy, PlacementIsAgainstTheWidestSeparation) {
  SensorStudyOptions o = small_study("thigh");
  o.optimize_placement = true;
  o.placement.starts = 1;
  o.placement.crank_samples = 24;
  const PedallingSetup wide = thesis_setup(0.3, MotionMode::kThesis);
  const SensorStudy study = sensor_study({{0.2, thesis_setup(0.2, MotionMode::kThesis)}, {0.3, wide}}, o);
  ASSERT_EQ(study.placements.size(), 1u);
  const PlacementRow& p = study.placements[0];
  EXPECT_EQ(p.placement.segment, "thigh");
  EXPECT_EQ(p.precision_percent, 5.0);
  EXPECT_EQ(p.reference_separation, 0.3);
  EXPECT_NEAR(p.separation, std::hypot(p.placement.r2.x - p.placement.r1.x, p.placement.r2.y - p.placement.r1.y), 1e-15);
  SensorErrorOptions e = o.error;
  e.precision = 0.05;
  PlacementOptions po = o.placement;
  po.segment = "thigh";
  po.error = e;
  EXPECT_EQ(p.placement.reference_max_deg, optimize_placement(wide, po).reference_max_deg);
}

}  // namespace
}  // namespace synth::problems
