// Ergometer recordings: integrity checks, the differentiator, end to end.
#include <cmath>
#include <optional>

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "common/units.h"
#include "problems/sensing/pedalling_motion.h"
#include "problems/sensing/recording.h"

namespace synth::problems {
namespace {

std::vector<RecordingSample> recording(double noise, double rate = 200) {
  SimulatedRecordingOptions o;
  o.noise = noise;
  o.rate = rate;
  o.seconds = 3;
  return simulate_recording(thesis_setup(0.2, MotionMode::kConsistent), o);
}

TEST(Recording, DifferentiatorIsExactForQuadraticsAtUnevenTimes) {
  std::vector<double> t, v;
  for (int i = 0; i < 200; ++i) {
    t.push_back(0.01 * i + 0.003 * std::sin(i));
    v.push_back(1.5 - 2.0 * t.back() + 3.5 * t.back() * t.back());
  }
  std::vector<double> d1, d2;
  smooth_derivatives(t, v, 0.05, &d1, &d2);
  for (size_t i = 0; i < t.size(); ++i) {
    EXPECT_NEAR(d1[i], -2.0 + 7.0 * t[i], 1e-9);
    EXPECT_NEAR(d2[i], 7.0, 1e-8);
  }
}

TEST(Recording, GapsAndEncoderJumpsAreFoundAndFilled) {
  std::vector<RecordingSample> s = recording(0.0);
  const size_t n = s.size();
  s.erase(s.begin() + 100, s.begin() + 103);  // three lost samples: the gap ends at sample 101
  s[300].crank += 0.5;                         // a jump at sample 301
  IntegrityOptions o;
  const std::vector<IntegrityIssue> issues = check_integrity(s, o);
  bool gap = false, jump = false;
  for (const IntegrityIssue& i : issues) {
    gap |= i.kind == "time_gap" && i.sample == 101;
    jump |= i.kind == "encoder_jump" && (i.sample == 301 || i.sample == 302);
  }
  EXPECT_TRUE(gap);
  EXPECT_TRUE(jump);
  const std::vector<RecordingSample> filled = fill_gaps(s, issues, o);
  EXPECT_EQ(filled.size(), n);
  EXPECT_TRUE(check_integrity(filled, o).empty());
}

TEST(Recording, AGapLongerThanTheRecordingIsRefusedNotFilled) {
  // Found by fuzz_recording: one gap of a million periods asked for 2 GB.
  std::vector<RecordingSample> s = recording(0.0);
  const double period = s[1].time - s[0].time;
  for (size_t i = 200; i < s.size(); ++i) s[i].time += 1e6 * period;
  IntegrityOptions o;
  const std::vector<IntegrityIssue> issues = check_integrity(s, o);
  ASSERT_FALSE(issues.empty());
  try {
    fill_gaps(s, issues, o);
    FAIL() << "a gap of a million periods was filled";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("sample 201"), std::string::npos) << e.what();
  }
  // A gap the allowance covers is still filled.
  std::vector<RecordingSample> t = recording(0.0);
  const size_t n = t.size();
  t.erase(t.begin() + 100, t.begin() + 150);
  EXPECT_EQ(fill_gaps(t, check_integrity(t, o), o).size(), n);
}

TEST(Recording, NonMonotoneTimeIsAnError) {
  std::vector<RecordingSample> s = recording(0.0);
  s[10].time = s[9].time;
  EXPECT_THROW(check_integrity(s, IntegrityOptions{}), InputError);
}

// Angle errors wrap (a whole turn off is no error), samples without the
// truth are left out, and without any there are no figures.
TEST(Recording, TruthErrorsAreTheRmsOverTheSamplesWithTruth) {
  std::vector<RecordingSample> s(3);
  std::vector<KinematicsSample> k(3);
  s[0].has_truth = s[1].has_truth = true;
  k[0].theta03 = 0.3;
  k[1].theta03 = kTwoPi - 0.1;  // -0.1 off
  k[0].omega3 = 1.0;
  k[1].omega3 = -3.0;
  k[1].theta04 = 0.2;
  k[2].theta03 = k[2].omega3 = 100.0;  // no truth: ignored
  const std::optional<TruthErrors> e = truth_errors(s, k);
  ASSERT_TRUE(e.has_value());
  EXPECT_EQ(e->samples, 2);
  EXPECT_NEAR(e->theta03, std::sqrt((0.09 + 0.01) / 2), 1e-12);
  EXPECT_NEAR(e->theta04, std::sqrt(0.04 / 2), 1e-12);
  EXPECT_NEAR(e->omega3, std::sqrt((1.0 + 9.0) / 2), 1e-12);
  EXPECT_EQ(e->omega4, 0.0);
  s[0].has_truth = s[1].has_truth = false;
  EXPECT_FALSE(truth_errors(s, k).has_value());
}

TEST(Recording, EndToEndOrientationError) {
  const PedallingSetup setup = thesis_setup(0.2, MotionMode::kConsistent);
  for (double rate : {200.0, 1000.0}) {
    const std::vector<RecordingSample> s = recording(0.005, rate);
    const std::vector<KinematicsSample> k = process_recording(setup.params, s, 0.1);
    double sq_omega = 0;
    int nw = 0;
    for (size_t i = 0; i < k.size(); ++i) {
      const double w = pedalling_state(setup, setup.crank_speed * s[i].time).omega3;
      if (std::abs(w) > 0.5) {  // away from the sign changes
        sq_omega += std::pow(k[i].omega3 - w, 2);
        ++nw;
      }
    }
    const std::optional<TruthErrors> e = truth_errors(s, k);
    ASSERT_TRUE(e.has_value());
    EXPECT_EQ(e->samples, static_cast<int>(k.size()));
    EXPECT_LT(rad_to_deg(e->theta03), 0.5) << "rate " << rate;
    EXPECT_LT(std::sqrt(sq_omega / nw), 0.3) << "rate " << rate;
  }
}

}  // namespace
}  // namespace synth::problems
