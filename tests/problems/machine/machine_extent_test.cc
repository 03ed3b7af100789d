// The room a mechanism takes: every part it moves stays inside, and the
// box is the smallest that holds them.
#include <cmath>

#include <gtest/gtest.h>

#include "common/units.h"
#include "problems/machine/machine_extent.h"

namespace synth::problems {
namespace {

geometry::FourBar crank_rocker() {
  geometry::FourBar fb;
  fb.p = {0.05, -0.62, 0.11, 0.26, 0.24, 0.31, deg_to_rad(25.0), 0.52, deg_to_rad(-30.0)};
  fb.branch = 1;
  return fb;
}

// The linkage alone: no cam, arm, roller, gears or shaft.
MachineLayout bare(const geometry::FourBar& fb) {
  MachineLayout m;
  m.linkage = fb;
  return m;
}

// A round cam of radius r whose centre the carrier holds at distance d,
// the cam keeping its orientation (carrier CCW, cam CW relative to it).
MachineLayout round_cam(const geometry::FourBar& fb, double d, double r) {
  MachineLayout m = bare(fb);
  m.motion.direction = 1;
  m.motion.cam_direction = -1;
  m.cam_centre = {d, 0.0};
  for (int k = 0; k < 3600; ++k) m.cam_profile.push_back({r * std::cos(kTwoPi * k / 3600), r * std::sin(kTwoPi * k / 3600)});
  return m;
}

TEST(MachineExtent, HoldsEveryMovingPartAndNoMore) {
  const geometry::FourBar fb = crank_rocker();
  MachineExtent e;
  ASSERT_TRUE(machine_extent(bare(fb), 3600, &e));
  // Every part at crank angles between the box's samples stays inside (to the sampling).
  double x_min = INFINITY, x_max = -INFINITY, y_min = INFINITY, y_max = -INFINITY;
  for (int k = 0; k < 7919; ++k) {
    geometry::FourBarPose<double> p;
    ASSERT_TRUE(geometry::fourbar_pose(fb.p.data(), fb.branch, kTwoPi * (k + 0.37) / 7919, &p));
    for (auto [x, y] : {std::pair{p.bx, p.by}, std::pair{p.cx, p.cy}, std::pair{p.px, p.py}}) {
      EXPECT_GE(x, e.x_min - 1e-4);
      EXPECT_LE(x, e.x_max + 1e-4);
      EXPECT_GE(y, e.y_min - 1e-4);
      EXPECT_LE(y, e.y_max + 1e-4);
      x_min = std::min(x_min, x);
      x_max = std::max(x_max, x);
      y_min = std::min(y_min, y);
      y_max = std::max(y_max, y);
    }
  }
  for (auto [x, y] : {std::pair{fb.pivot_x(), fb.pivot_y()}, std::pair{fb.rocker_pivot_x(), fb.rocker_pivot_y()}}) {
    x_min = std::min(x_min, x);
    x_max = std::max(x_max, x);
    y_min = std::min(y_min, y);
    y_max = std::max(y_max, y);
  }
  // ... and the box is no larger than what they reach.
  EXPECT_NEAR(e.x_min, x_min, 1e-4);
  EXPECT_NEAR(e.x_max, x_max, 1e-4);
  EXPECT_NEAR(e.y_min, y_min, 1e-4);
  EXPECT_NEAR(e.y_max, y_max, 1e-4);
  // The crank joint circles the crank pivot at the crank's length.
  EXPECT_GE(e.width(), 2 * fb.crank() - 1e-9);
  EXPECT_GE(e.height(), 2 * fb.crank() - 1e-9);
}

TEST(MachineExtent, ARoundCamSweepsADiscAboutTheCrankPivot) {
  const geometry::FourBar fb = crank_rocker();
  MachineExtent small, large;
  ASSERT_TRUE(machine_extent(bare(fb), 3600, &small));
  ASSERT_TRUE(machine_extent(round_cam(fb, 1.5, 0.5), 3600, &large));
  EXPECT_NEAR(large.cam_swept_radius, 2.0, 1e-12);
  EXPECT_NEAR(large.cam_max_radius, 0.5, 1e-12);
  // The disc of radius 2 about the crank pivot outgrows the linkage on every side.
  EXPECT_NEAR(large.x_min, fb.pivot_x() - 2.0, 1e-6);
  EXPECT_NEAR(large.x_max, fb.pivot_x() + 2.0, 1e-6);
  EXPECT_NEAR(large.y_min, fb.pivot_y() - 2.0, 1e-6);
  EXPECT_NEAR(large.y_max, fb.pivot_y() + 2.0, 1e-6);
  EXPECT_LT(small.width(), large.width());
}

TEST(MachineExtent, HoldsTheRollerTheShaftAndTheGears) {
  const geometry::FourBar fb = crank_rocker();
  MachineExtent bare_box;
  ASSERT_TRUE(machine_extent(bare(fb), 3600, &bare_box));
  // A roller of 0.1 m at 0.9 m along the crank: it circles the pivot out to 1 m.
  MachineLayout m = bare(fb);
  m.follower_length = 0.9;
  m.roller_radius = 0.1;
  MachineExtent e;
  ASSERT_TRUE(machine_extent(m, 3600, &e));
  EXPECT_NEAR(e.x_min, fb.pivot_x() - 1.0, 1e-6);
  EXPECT_NEAR(e.x_max, fb.pivot_x() + 1.0, 1e-6);
  EXPECT_NEAR(e.y_min, fb.pivot_y() - 1.0, 1e-6);
  EXPECT_NEAR(e.y_max, fb.pivot_y() + 1.0, 1e-6);
  // A planet of 0.4 m pitch radius carried at 1.2 m: out to 1.6 m.
  m = bare(fb);
  m.cam_centre = {0.0, 1.2};
  m.gears.gears = {{"sun", 1, 0.8, 0.8, 0.8, 0.0, 0.0}, {"planet", 1, 0.4, 0.4, 0.4, 1.2, 0.0}};
  ASSERT_TRUE(machine_extent(m, 3600, &e));
  EXPECT_NEAR(e.x_max, fb.pivot_x() + 1.6, 1e-6);
  EXPECT_NEAR(e.y_min, fb.pivot_y() - 1.6, 1e-6);
  // A shaft larger than the linkage.
  m = bare(fb);
  m.shaft_radius = 3.0;
  ASSERT_TRUE(machine_extent(m, 360, &e));
  EXPECT_DOUBLE_EQ(e.x_max, fb.pivot_x() + 3.0);
  EXPECT_DOUBLE_EQ(e.y_min, fb.pivot_y() - 3.0);
}

}  // namespace
}  // namespace synth::problems
