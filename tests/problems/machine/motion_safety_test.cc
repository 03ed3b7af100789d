#include "problems/machine/motion_safety.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/units.h"
#include "geometry/leg.h"
#include "problems/linkage/linkage_evaluation.h"
#include "tests/support/timing_fixture.h"
#include "trainer/linkage_stage.h"

namespace synth::problems {
namespace {

LegConditions leg_of_fixture() {
  LinkageStageOptions o;
  o.height_m = 1.75;
  return *linkage_spec(o, nullptr).leg;
}

TEST(BandEdges, EqualTheSamplesAtTheirTimesAndInterpolateLinearlyBetween) {
  const LegConditions L = leg_of_fixture();
  const size_t n = L.hip_mean.size();
  for (size_t i = 0; i < n; ++i) {
    const BandEdges b = band_edges_at(L, 360.0 * i / n);
    EXPECT_NEAR(b.hip_lo, L.hip_mean[i] - L.band_sd * L.hip_sd[i], 1e-12);
    EXPECT_NEAR(b.knee_hi, L.knee_mean[i] + L.band_sd * L.knee_sd[i], 1e-12);
    const size_t j = (i + 1) % n;
    const BandEdges mid = band_edges_at(L, 360.0 * (i + 0.25) / n);
    EXPECT_NEAR(mid.knee_lo, 0.75 * (L.knee_mean[i] - L.knee_sd[i]) + 0.25 * (L.knee_mean[j] - L.knee_sd[j]), 1e-12);
  }
  // Periodic.
  EXPECT_NEAR(band_edges_at(L, 367.2).hip_hi, band_edges_at(L, 7.2).hip_hi, 1e-12);
  EXPECT_NEAR(band_edges_at(L, -7.2).hip_hi, band_edges_at(L, 352.8).hip_hi, 1e-12);
}

// The least margins over gait time by an independent scan at every 0.01 deg.
struct Scan {
  double hip = 1e9, knee = 1e9;
  int unreached = 0;
};
Scan scan_bands(const LegConditions& L, const geometry::FourBar& fb, const TimingDocument& t) {
  Scan s;
  for (int k = 0; k < 36000; ++k) {
    const double x = 0.01 * k;
    double px = 0, py = 0, hip = 0, knee = 0;
    EXPECT_TRUE(geometry::coupler_point(fb, t.theta_ref + t.direction * deg_to_rad(t.timing(x)), &px, &py));
    if (!geometry::leg_inverse(L.leg, px, py, &hip, &knee)) {
      ++s.unreached;
      continue;
    }
    const BandEdges b = band_edges_at(L, x);
    s.hip = std::min({s.hip, hip - b.hip_lo, b.hip_hi - hip});
    s.knee = std::min({s.knee, knee - b.knee_lo, b.knee_hi - knee});
  }
  return s;
}

TEST(MotionSafety, LeastBandMarginsEqualAFinerIndependentScan) {
  const TimingDocument t = fixture_timing();
  const LegConditions L = leg_of_fixture();
  // The fixture's linkage shrunk by 0.2 % about the hip: its ankle stays
  // inside the leg's reach at every instant.
  const geometry::FourBar fb = geometry::transformed(t.context.linkage, 0.998, 0.0);
  const MotionSafety s = motion_safety(L, fb, t);
  EXPECT_EQ(s.bands.instants, 3600);
  EXPECT_EQ(s.bands.out_of_reach, 0);
  const Scan scan = scan_bands(L, fb, t);
  EXPECT_EQ(scan.unreached, 0);
  EXPECT_LE(s.bands.hip_margin, scan.hip + 1e-12);
  EXPECT_LE(s.bands.knee_margin, scan.knee + 1e-12);
  EXPECT_NEAR(s.bands.hip_margin, scan.hip, 1e-6);
  EXPECT_NEAR(s.bands.knee_margin, scan.knee, 1e-6);
  // The reach over the whole turn is the linkage evaluation's.
  const double full = L.leg.thigh + L.leg.shank;
  EXPECT_NEAR(s.reach_margin, full - geometry::coupler_reach(fb, {0, 0}).farthest, 1e-15);
  EXPECT_GT(s.reach_margin, 0.0);
  for (double m : s.reach_margin_at) EXPECT_GE(m, s.reach_margin - 1e-12);
  ASSERT_EQ(s.annuli.size(), 3600u);
  for (const LegAnnulus& a : s.annuli) {
    EXPECT_LE(a.r_hi, full + 1e-15);
    EXPECT_LT(a.r_lo, a.r_hi);
  }
}

TEST(MotionSafety, OverreachBetweenTheSamplesIsCountedOutOfReach) {
  // The fixture's linkage, made before the reach was judged between the
  // samples, overreaches for a while; its knee leaves the band between two samples too.
  const TimingDocument t = fixture_timing();
  const LegConditions L = leg_of_fixture();
  const MotionSafety s = motion_safety(L, t.context.linkage, t);
  const Scan scan = scan_bands(L, t.context.linkage, t);
  EXPECT_GT(scan.unreached, 0);
  EXPECT_GT(s.bands.out_of_reach, 0);
  EXPECT_GE(s.bands.instants_outside, s.bands.out_of_reach);
  EXPECT_LT(s.reach_margin, 0.0);
  // Near the edge of reach the knee's slope is unbounded: the refined
  // minimum may lie below the scan's, never above it.
  EXPECT_LE(s.bands.knee_margin, scan.knee + 1e-12);
  EXPECT_LT(s.bands.knee_margin, 0.0);
}

}  // namespace
}  // namespace synth::problems
