#include "geometry/ordered_match.h"

#include <gtest/gtest.h>

#include <cmath>

#include "common/units.h"
#include "geometry/crank_match.h"
#include "geometry/fourbar.h"

namespace synth::geometry {
namespace {

// A hairpin: two long strands 2 cm apart, joined by tight ends. Targets run
// once round it with an offset that puts many of them nearer the other strand.
struct Hairpin {
  std::vector<Point2> curve, targets;
  std::vector<bool> valid;
  std::vector<int> truth;  // curve sample each target was made from
};

Hairpin hairpin(int m, int n) {
  Hairpin h;
  auto at = [](double t) { return Point2{std::cos(t), 0.01 * std::sin(t)}; };
  for (int k = 0; k < m; ++k) h.curve.push_back(at(kTwoPi * k / m));
  h.valid.assign(static_cast<size_t>(m), true);
  for (int i = 0; i < n; ++i) {
    const int k = (i * m) / n;
    Point2 p = h.curve[static_cast<size_t>(k)];
    // In the middle of the upper strand, targets sag toward the lower strand
    // (1.2 cm down: 0.8 cm from the lower strand, 1.2 cm from their own).
    if (k > m / 8 && k < 3 * m / 8) p.y -= 0.012;
    h.targets.push_back(p);
    h.truth.push_back(k);
  }
  return h;
}

bool strictly_once_round(const std::vector<int>& s, int m, int dir) {
  long total = 0;
  for (size_t i = 1; i < s.size(); ++i) {
    const int step = ((dir * (s[i] - s[i - 1])) % m + m) % m;
    if (step == 0) return false;
    total += step;
  }
  return total < m;
}

TEST(OrderedMatch, NearestMatchingJumpsAcrossAFoldOrderedDoesNot) {
  const Hairpin h = hairpin(400, 40);
  const std::vector<int> nearest = match_nearest(h.curve, h.valid, h.targets);
  EXPECT_FALSE(strictly_once_round(nearest, 400, 1) || strictly_once_round(nearest, 400, -1));
  const OrderedMatch m = match_in_order(h.curve, h.valid, h.targets);
  ASSERT_TRUE(m.ok);
  EXPECT_EQ(m.direction, 1);
  EXPECT_TRUE(strictly_once_round(m.sample, 400, m.direction));
  for (size_t i = 0; i < h.truth.size(); ++i) {
    // Each target stays on its own strand, at the sample it came from.
    EXPECT_LE(std::abs(m.sample[i] - h.truth[i]), 2) << "target " << i;
  }
}

TEST(OrderedMatch, FindsReverseDirection) {
  Hairpin h = hairpin(360, 30);
  std::reverse(h.targets.begin(), h.targets.end());
  const OrderedMatch m = match_in_order(h.curve, h.valid, h.targets);
  ASSERT_TRUE(m.ok);
  EXPECT_EQ(m.direction, -1);
  EXPECT_TRUE(strictly_once_round(m.sample, 360, -1));
}

TEST(OrderedMatch, ExactOnCurvePointsAndOptimalAgainstBruteForce) {
  // Small instance: the DP cost equals the brute-force optimum over all ordered choices.
  std::vector<Point2> curve;
  for (int k = 0; k < 12; ++k) curve.push_back({std::cos(kTwoPi * k / 12), std::sin(kTwoPi * k / 12) * 0.5});
  const std::vector<bool> valid(12, true);
  const std::vector<Point2> targets{{1.0, 0.1}, {0.1, 0.6}, {-0.9, 0.0}, {0.2, -0.4}};
  const OrderedMatch m = match_in_order(curve, valid, targets);
  ASSERT_TRUE(m.ok);
  double best = 1e300;
  for (int dir : {1, -1})
    for (int a = 0; a < 12; ++a)
      for (int s1 = 1; s1 < 12; ++s1)
        for (int s2 = 1; s1 + s2 < 12; ++s2)
          for (int s3 = 1; s1 + s2 + s3 < 12; ++s3) {
            const int idx[4] = {a, a + dir * s1, a + dir * (s1 + s2), a + dir * (s1 + s2 + s3)};
            double c = 0;
            for (int i = 0; i < 4; ++i) {
              const Point2& p = curve[static_cast<size_t>(((idx[i] % 12) + 12) % 12)];
              c += std::pow(p.x - targets[static_cast<size_t>(i)].x, 2) + std::pow(p.y - targets[static_cast<size_t>(i)].y, 2);
            }
            best = std::min(best, c);
          }
  EXPECT_NEAR(m.cost, best, 1e-12);
}

TEST(OrderedMatch, SkipsInvalidSamplesAndFailsWhenTooFew) {
  std::vector<Point2> curve{{0, 0}, {1, 0}, {1, 1}, {0, 1}};
  std::vector<bool> valid{true, false, true, true};
  const std::vector<Point2> targets{{0, 0}, {1, 0}, {1, 1}};
  const OrderedMatch m = match_in_order(curve, valid, targets);
  ASSERT_TRUE(m.ok);
  for (int s : m.sample) EXPECT_NE(s, 1);
  const std::vector<Point2> too_many{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}};
  EXPECT_FALSE(match_in_order(curve, valid, too_many).ok);
}

// Targets on a linkage's own curve at known crank angles, visited both
// ways: the matched angles are the nearest samples' and go once round,
// one sample's step at a time, in the direction of travel.
TEST(CrankMatch, AnglesOfTheNearestSamplesUnwrappedOnceRound) {
  FourBar fb;
  fb.p = {0.25, -0.22, 0.12, 0.22, 0.30, 0.33, deg_to_rad(140.0), 0.69, deg_to_rad(42.0)};
  fb.branch = 1;
  const int m = 360;
  const std::vector<CurveSample> curve = sample_coupler_curve(fb, m);
  for (int dir : {1, -1}) {
    std::vector<double> truth;
    std::vector<Point2> targets;
    for (int i = 0; i < 12; ++i) {
      // Starts at 300 deg, so the travel crosses theta = 0 either way.
      const double th = deg_to_rad(300.0 + dir * (29.0 * i + 0.3));
      double x, y;
      ASSERT_TRUE(coupler_point(fb, th, &x, &y));
      targets.push_back({x, y});
      truth.push_back(th);
    }
    const CrankMatch c = match_crank_angles(curve, targets, 0);
    ASSERT_TRUE(c.ok);
    EXPECT_EQ(c.direction, dir);
    for (size_t i = 0; i < targets.size(); ++i) {
      EXPECT_NEAR(c.theta[i] - c.theta[0], truth[i] - truth[0], 1e-9) << i;
      EXPECT_NEAR(std::remainder(c.theta[i] - curve[static_cast<size_t>(c.sample[i])].theta, kTwoPi), 0.0, 1e-12);
      EXPECT_EQ(c.steps(i, m), 29 * static_cast<int>(i)) << i;
    }
  }
}

}  // namespace
}  // namespace synth::geometry
