#include "problems/machine/adjustable_machine.h"

#include <algorithm>
#include <cmath>
#include <functional>

#include <gtest/gtest.h>

#include "common/input_error.h"
#include "problems/machine/machine_family.h"
#include "problems/linkage/path_synthesis_search.h"
#include "synth/commands/linkage_command.h"
#include "tests/support/gait_problem.h"

namespace synth::problems {
namespace {

// One design of the plain (not cam-aware) search at 1.75 m, minimizing J.
const LinkageState& design_175() {
  static const LinkageState d = [] {
    SearchOptions o;
    o.starts = 20;
    o.objective = Objective::kSum;
    const SearchResult r = synthesize_path(gait_spec(1.75), o);
    EXPECT_TRUE(r.found());
    return r.design;
  }();
  return d;
}

AdjustableProblem problem_of(const std::vector<double>& heights, unsigned adjust) {
  AdjustableProblem p;
  p.heights = heights;
  p.adjust = adjust;
  for (double h : heights) p.specs.push_back(gait_spec(h));
  return p;
}

TEST(Adjustments, ParseAndName) {
  EXPECT_EQ(parse_adjustments("none", "--adjust"), kAdjustNone);
  EXPECT_EQ(parse_adjustments("hip,crank", "--adjust"), kAdjustHip | kAdjustCrank);
  EXPECT_EQ(adjustments_text(parse_adjustments("coupler-point,hip", "--adjust")), "hip,coupler-point");
  EXPECT_EQ(adjusted_parameters(kAdjustHip), (std::vector<int>{geometry::kPivotX, geometry::kPivotY}));
  EXPECT_EQ(adjusted_parameters(kAdjustHip | kAdjustCrank | kAdjustCouplerPoint).size(), 5u);
  for (const char* bad : {"hip,knee", "hip,hip", "", "hip,", "none,hip"}) {
    try {
      parse_adjustments(bad, "--adjust");
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.field(), "--adjust") << bad;
    }
  }
}

// A machine that is the optimum of its own one-height problem comes back
// unchanged; the solve from the search's design never makes J worse.
TEST(AdjustableMachine, OneHeightRecoversItsOptimum) {
  const AdjustableProblem p = problem_of({1.75}, kAdjustHip);
  const LinkageState& d = design_175();
  const double j0 = evaluate_linkage(p.specs[0], d).sum_distance;
  AdjustableMachine m{d};
  const AdjustableSolve first = solve_adjustable(p, false, &m);
  ASSERT_TRUE(first.feasible());
  EXPECT_LE(first.evaluations[0].sum_distance, j0 + 1e-12);
  EXPECT_EQ(m[0].theta, d.theta);  // the timing (and so the cam) is the design's
  AdjustableMachine again = m;
  const AdjustableSolve second = solve_adjustable(p, false, &again);
  EXPECT_NEAR(second.evaluations[0].sum_distance, first.evaluations[0].sum_distance, 1e-9);
  for (int k = 0; k < geometry::kNumFourBarParams; ++k) EXPECT_NEAR(again[0].linkage.p[k], m[0].linkage.p[k], 1e-9) << k;
}

// At neighbouring heights the hip-adjusted machine (its shape as designed)
// meets every condition, its hip setting near the scaled design's pivot,
// and fits worse the further the height is from the design's.
TEST(AdjustableMachine, HipSettingsFollowTheScaledDesign) {
  const std::vector<double> heights{1.73, 1.75, 1.77};
  const AdjustableProblem p = problem_of(heights, kAdjustHip);
  const LinkageState& d = design_175();
  AdjustableMachine m(heights.size(), d);
  const AdjustableSolve s = solve_adjustable_from(p, 1, 1, true, &m);
  ASSERT_TRUE(s.feasible()) << s.violations;
  for (size_t h = 0; h < heights.size(); ++h) {
    const LinkageState scaled = scaled_linkage(d, heights[h] / 1.75);
    const double dx = m[h].linkage.p[geometry::kPivotX] - scaled.linkage.p[geometry::kPivotX];
    const double dy = m[h].linkage.p[geometry::kPivotY] - scaled.linkage.p[geometry::kPivotY];
    EXPECT_LT(std::hypot(dx, dy), 0.01) << heights[h];  // m
    // The hip setting follows the ankle path: it moves as the targets' centroid does.
    const geometry::Point2 c = centroid(p.specs[h].targets), c0 = centroid(p.specs[1].targets);
    const double sx = m[h].linkage.p[geometry::kPivotX] - d.linkage.p[geometry::kPivotX];
    const double sy = m[h].linkage.p[geometry::kPivotY] - d.linkage.p[geometry::kPivotY];
    EXPECT_LT(std::hypot(sx - (c.x - c0.x), sy - (c.y - c0.y)), 0.003) << heights[h];  // m
    for (int k = geometry::kCrank; k < geometry::kNumFourBarParams; ++k) EXPECT_EQ(m[h].linkage.p[k], d.linkage.p[k]);
  }
  const double j = s.evaluations[1].sum_distance;
  EXPECT_GT(s.evaluations[0].sum_distance, j);
  EXPECT_GT(s.evaluations[2].sum_distance, j);
  // The whole machine free: the shared parameters stay shared, and the
  // settings-only machine is a feasible start it does not make worse.
  AdjustableMachine free = m;
  const AdjustableSolve f = solve_adjustable(p, false, &free);
  ASSERT_TRUE(f.feasible());
  EXPECT_LE(f.objective, s.objective * (1 + 1e-12));
  for (size_t h = 1; h < heights.size(); ++h) {
    for (int k = geometry::kCrank; k < geometry::kNumFourBarParams; ++k) {
      EXPECT_NEAR(free[h].linkage.p[k], free[0].linkage.p[k], 1e-9);
    }
  }
}

// No machine serves 1.70 and 1.80 m unadjusted, and Ipopt stops short of
// its tying equalities: what comes back is still one machine (every shared
// parameter the same at both heights), judged as it is.
TEST(AdjustableMachine, AnInfeasibleSolveStillReturnsOneMachine) {
  const AdjustableProblem p = problem_of({1.70, 1.80}, kAdjustNone);
  AdjustableMachine m(2, design_175());
  const AdjustableSolve s = solve_adjustable(p, false, &m, {0});
  EXPECT_FALSE(s.feasible());
  for (int k = 0; k < geometry::kNumFourBarParams; ++k) EXPECT_EQ(m[1].linkage.p[k], m[0].linkage.p[k]) << k;
  const AdjustableSolve again = evaluate_adjustable(p, m);
  EXPECT_EQ(again.violations, s.violations);
  EXPECT_EQ(again.objective, s.objective);
}

TEST(AdjustableMachine, SharedParametersTakeTheirMeanAndSettingsStay) {
  AdjustableMachine m(3, design_175());
  for (size_t h = 0; h < m.size(); ++h) {
    m[h].linkage.p[geometry::kRocker] += 0.003 * static_cast<double>(h);
    m[h].linkage.p[geometry::kPivotY] += 0.01 * static_cast<double>(h);
  }
  const double rocker = design_175().linkage.p[geometry::kRocker] + 0.003;
  share_parameters(kAdjustHip, &m);
  for (size_t h = 0; h < m.size(); ++h) {
    EXPECT_NEAR(m[h].linkage.p[geometry::kRocker], rocker, 1e-15);
    EXPECT_EQ(m[h].linkage.p[geometry::kPivotY], design_175().linkage.p[geometry::kPivotY] + 0.01 * static_cast<double>(h));
  }
  AdjustableMachine same(2, design_175());
  share_parameters(kAdjustNone, &same);
  for (int k = 0; k < geometry::kNumFourBarParams; ++k) EXPECT_EQ(same[1].linkage.p[k], design_175().linkage.p[k]);
}

TEST(MachineFamily, ScaledLinkageTracesTheScaledCurve) {
  const LinkageState& d = design_175();
  const LinkageState s = scaled_linkage(d, 1.1);
  for (double t : {0.0, 1.0, 2.5, 4.0}) {
    double x0, y0, x1, y1;
    ASSERT_TRUE(geometry::coupler_point(d.linkage, t, &x0, &y0));
    ASSERT_TRUE(geometry::coupler_point(s.linkage, t, &x1, &y1));
    EXPECT_NEAR(x1, 1.1 * x0, 1e-12);
    EXPECT_NEAR(y1, 1.1 * y0, 1e-12);
  }
  EXPECT_EQ(s.theta, d.theta);
}

// The fewest intervals by brute force (each interval [i, j] served when
// j - i < capacity[i]), against the greedy cover.
TEST(MachineFamily, GreedyCoverIsTheFewestWithNoGapOrOverlap) {
  for (const std::vector<int>& capacity : {std::vector<int>{3, 1, 5, 2, 2, 8, 1, 1, 4, 2, 6, 3, 3},
                                           std::vector<int>{13, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 1},
                                           std::vector<int>(13, 1), std::vector<int>(13, 4)}) {
    const int n = static_cast<int>(capacity.size());
    // Monotone in inclusion as the cover assumes: [i, j] served => [i', j'] inside it served.
    auto monotone = [&](int i, int j) {
      for (int a = 0; a <= i; ++a) {
        if (j - a < capacity[a]) return true;
      }
      return false;
    };
    std::vector<int> fewest(n + 1, n + 1);
    fewest[n] = 0;
    for (int i = n - 1; i >= 0; --i) {
      for (int j = i; j < n; ++j) {
        if (monotone(i, j)) fewest[i] = std::min(fewest[i], 1 + fewest[j + 1]);
      }
    }
    // A caller that only says served or not, and one that also names the
    // longest part of a failed interval it served.
    int asked = 0;
    auto yes_no = [&](int i, int j) {
      ++asked;
      return monotone(i, j) ? j : i - 1;
    };
    auto with_prefix = [&](int i, int j) {
      ++asked;
      while (j >= i && !monotone(i, j)) --j;
      return j;
    };
    int asked_yes_no = 0;
    for (const auto& served_through : {std::function<int(int, int)>(yes_no), std::function<int(int, int)>(with_prefix)}) {
      asked = 0;
      const SizeCover cover = greedy_cover(n, served_through);
      ASSERT_TRUE(cover.outcome.solved());
      const std::vector<SizeInterval>& sizes = cover.sizes;
      int next = 0;
      for (const SizeInterval& s : sizes) {
        EXPECT_EQ(s.first, next);
        EXPECT_GE(s.last, s.first);
        EXPECT_TRUE(monotone(s.first, s.last));
        next = s.last + 1;
      }
      EXPECT_EQ(next, n);
      EXPECT_EQ(static_cast<int>(sizes.size()), fewest[0]);
      if (asked_yes_no == 0) {
        asked_yes_no = asked;
      } else {
        EXPECT_LE(asked, asked_yes_no);  // what a failed interval served is not asked again
      }
    }
  }
  // Height 3 served by no size: infeasible there, the sizes below it kept.
  const SizeCover gap = greedy_cover(4, [](int i, int j) { return i == 2 ? i - 1 : std::min(j, i + 1); });
  EXPECT_EQ(gap.outcome.status, Status::kInfeasible);
  EXPECT_NE(gap.outcome.reason.find("height 3"), std::string::npos) << gap.outcome.reason;
  ASSERT_EQ(gap.sizes.size(), 1u);
  EXPECT_EQ(gap.sizes[0].first, 0);
  EXPECT_EQ(gap.sizes[0].last, 1);
}

}  // namespace
}  // namespace synth::problems
