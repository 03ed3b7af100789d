#include "problems/machine/hip_window.h"

#include <gtest/gtest.h>

#include <cmath>

namespace synth::problems {
namespace {

// The ankle on a circle of radius rho about c, the same annulus at every
// instant: the discs' intersection is the disc of radius r_hi - rho about
// c, the smaller discs' union the annulus rho +- r_lo about c, so the
// window is the disc of radius min(r_hi - rho, rho - r_lo) about c.
std::vector<LegAnnulus> circle_path(geometry::Point2 c, double rho, double r_lo, double r_hi, int n = 3600) {
  std::vector<LegAnnulus> path;
  for (int k = 0; k < n; ++k) {
    const double a = 2 * M_PI * k / n;
    path.push_back({{c.x + rho * std::cos(a), c.y + rho * std::sin(a)}, r_lo, r_hi, 360.0 * k / n});
  }
  return path;
}

TEST(HipWindow, CirclePathCentredOnTheHipGivesTheExactDisc) {
  // Reach side binding: r_hi - rho = 0.004 < rho - r_lo = 0.1.
  HipWindow w = hip_window(circle_path({0, 0}, 0.2, 0.1, 0.204));
  ASSERT_TRUE(w.contains_design);
  // The polygon of 3600 points lies inside the circle: its window is larger by at most rho (1 - cos(pi / n)).
  const double slack = 0.2 * (1 - std::cos(M_PI / 3600));
  for (const WindowSide& s : {w.forward, w.back, w.up, w.down}) {
    EXPECT_NEAR(s.extent, 0.004, slack + 2e-7);
    EXPECT_EQ(s.bound, "full reach");
  }
  EXPECT_NEAR(w.box_half_width, 0.004 / std::sqrt(2.0), 1e-6);
  // Knee side binding: rho - r_lo = 0.003 < r_hi - rho = 0.05.
  w = hip_window(circle_path({0, 0}, 0.2, 0.197, 0.25));
  for (const WindowSide& s : {w.forward, w.back, w.up, w.down}) {
    EXPECT_NEAR(s.extent, 0.003, slack + 2e-7);
    EXPECT_EQ(s.bound, "knee band upper edge");
  }
}

TEST(HipWindow, OffsetCirclePathGivesTheDiscAboutItsCentre) {
  const geometry::Point2 c{0.001, -0.0005};
  const double R = 0.003;  // min(0.203 - 0.2, 0.2 - 0.19)
  const HipWindow w = hip_window(circle_path(c, 0.2, 0.19, 0.203));
  ASSERT_TRUE(w.contains_design);
  EXPECT_NEAR(w.forward.extent, c.x + std::sqrt(R * R - c.y * c.y), 1e-6);
  EXPECT_NEAR(w.back.extent, -c.x + std::sqrt(R * R - c.y * c.y), 1e-6);
  EXPECT_NEAR(w.up.extent, c.y + std::sqrt(R * R - c.x * c.x), 1e-6);
  EXPECT_NEAR(w.down.extent, -c.y + std::sqrt(R * R - c.x * c.x), 1e-6);
  // Every ray's end is on the disc's edge.
  for (size_t k = 0; k < w.rays.size(); ++k) {
    const double x = w.rays[k].extent * std::cos(w.ray_angle[k]), y = w.rays[k].extent * std::sin(w.ray_angle[k]);
    EXPECT_NEAR(std::hypot(x - c.x, y - c.y), R, 1e-6) << k;
  }
}

TEST(HipWindow, KneeBandLowerEdgeNamedWhenItIsTighterThanFullReach) {
  std::vector<LegAnnulus> path = circle_path({0, 0}, 0.2, 0.1, 0.21);
  for (LegAnnulus& a : path) {
    if (a.x_deg >= 90 && a.x_deg < 91) a.r_hi = 0.202;  // the knee's lower edge, tighter there
  }
  const HipWindow w = hip_window(path);
  EXPECT_NEAR(w.down.extent, 0.002, 1e-6);
  EXPECT_EQ(w.down.bound, "knee band lower edge");
  EXPECT_GE(w.down.x_deg, 90.0);
  EXPECT_LT(w.down.x_deg, 91.0);
  EXPECT_EQ(w.up.bound, "full reach");
}

TEST(HipWindow, DesignPositionOutsideGivesAnEmptyWindow) {
  const HipWindow w = hip_window(circle_path({0, 0}, 0.2, 0.1, 0.199));
  EXPECT_FALSE(w.contains_design);
  EXPECT_LT(w.slack_at_design, 0.0);
  EXPECT_EQ(w.box_half_width, 0.0);
  EXPECT_EQ(w.forward.extent, 0.0);
}

}  // namespace
}  // namespace synth::problems
