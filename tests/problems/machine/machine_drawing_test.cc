// The machine as the report draws it: at every frame the roller rides on
// the cam where the carrier has put it, the arm is the follower length
// along the crank, the gears mesh, and the footprint holds every part.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/units.h"
#include "problems/cam/cam_design.h"
#include "problems/cam/cam_simulation.h"
#include "problems/timing/gear_train.h"
#include "problems/machine/machine_extent.h"
#include "problems/machine/machine_layout.h"
#include "synth/report/machine_figure.h"
#include "tests/support/timing_fixture.h"

namespace synth {
namespace {

using geometry::Point2;

double distance(Point2 a, Point2 b) { return std::hypot(a.x - b.x, a.y - b.y); }

// Distance from p to the closed polyline through `pts`.
double to_polyline(Point2 p, const std::vector<Point2>& pts) {
  double best = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < pts.size(); ++i) {
    const Point2 a = pts[i], b = pts[(i + 1) % pts.size()];
    const double dx = b.x - a.x, dy = b.y - a.y, len2 = dx * dx + dy * dy;
    const double t = len2 > 0 ? std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y));
  }
  return best;
}

Point2 point(const nlohmann::json& j) { return {j.at("x").get<double>(), j.at("y").get<double>()}; }

// Every option, several modules and pivot distances: the train is whole
// teeth of the module, its centres (rebuilt in the carrier frame of a cam
// at some angle) are each mesh's standard centre distance apart, the
// planet is on the cam centre, the ratio is Table 3.4's exactly, and no
// tips touch.
TEST(GearTrain, WholeTeethHoldThePivotDistanceAndTheRatio) {
  for (int crank : {1, -1}) {
    for (const problems::GearOption& g : problems::gear_options(crank)) {
      for (double module : {1e-3, 2e-3, 2.5e-3, 4e-3}) {
        for (double free : {0.29, 0.2833, 0.1517}) {
          const double d = problems::train_pivot_distance(g, free, module);
          EXPECT_LE(std::abs(d - free), g.ns_over_np > 0 ? 0.0 : 0.5 * module + 1e-15);
          const problems::GearTrain t = problems::gear_train(g, d, module, "module");
          ASSERT_EQ(t.gears.size(), g.ns_over_np > 0 ? 3u : 2u);
          EXPECT_EQ(t.gears.front().name, "sun");
          EXPECT_EQ(t.gears.back().name, "planet");
          EXPECT_EQ(t.gears.front().teeth, t.gears.back().teeth);
          for (double angle : {0.0, 2.1}) {
            const Point2 cam{d * std::cos(angle), d * std::sin(angle)};
            const problems::GearTrainFit f = problems::gear_train_fit(t, g, cam);
            EXPECT_LT(f.mesh_error, 1e-12);
            EXPECT_LT(f.planet_offset, 1e-12);
            EXPECT_EQ(f.ratio_error, 0.0);
            EXPECT_GE(f.min_teeth, problems::kMinGearTeeth);
            EXPECT_GT(f.tip_clearance, 0.0);
            const Point2 sun = problems::gear_centre(t.gears.front(), cam);
            EXPECT_NEAR(std::hypot(sun.x, sun.y), 0.0, 1e-15);  // on the input shaft
            for (size_t k = 0; k + 1 < t.gears.size(); ++k) {
              const Point2 a = problems::gear_centre(t.gears[k], cam), b = problems::gear_centre(t.gears[k + 1], cam);
              EXPECT_NEAR(std::hypot(b.x - a.x, b.y - a.y), 0.5 * module * (t.gears[k].teeth + t.gears[k + 1].teeth), 1e-12);
            }
          }
          for (const problems::TrainGear& gear : t.gears) {
            EXPECT_NEAR(gear.pitch_radius, 0.5 * module * gear.teeth, 1e-15);
            EXPECT_NEAR(gear.tip_radius - gear.root_radius, 2.25 * module, 1e-15);
          }
        }
      }
      // A distance that is not whole teeth is refused in direct mesh; an idler holds it.
      if (g.ns_over_np < 0) {
        EXPECT_THROW(problems::gear_train(g, 0.2833, 2e-3, "module"), InfeasibleError);
      } else {
        EXPECT_EQ(problems::gear_train(g, 0.2833, 2e-3, "module").placement, "idler off the line of centres");
        EXPECT_EQ(problems::gear_train(g, 0.284, 2e-3, "module").placement, "idler on the line of centres");
      }
      EXPECT_THROW(problems::gear_train(g, 0.29, 2.2e-3, "module"), InputError);  // not ISO 54
      EXPECT_THROW(problems::gear_train(g, 0.02, 2e-3, "module"), InfeasibleError);  // fewer than 17 teeth
    }
  }
}

// ISO/TR 10064-2's least backlash, j = 2/3 (0.06 + 0.0005 a + 0.03 m) mm:
// 0.11333 mm at a = 100 mm, m = 2 mm; the cam's play is each mesh's
// transverse backlash over the planet's pitch radius.
TEST(GearTrain, BacklashAndTheCamPlayItGives) {
  const problems::GearOption direct = problems::gear_options(1)[0];
  ASSERT_LT(direct.ns_over_np, 0);
  const problems::GearTrain t = problems::gear_train(direct, 0.1, 2e-3, "module");
  ASSERT_EQ(t.min_backlash.size(), 1u);
  EXPECT_NEAR(t.min_backlash[0], 0.11333333e-3, 1e-11);
  EXPECT_NEAR(t.cam_play_deg, rad_to_deg(t.min_backlash[0] / std::cos(deg_to_rad(20.0)) / 0.05), 1e-12);
}

// The shipped linkage's cam turning either way relative to the carrier, simulated and laid out.
class MachineDrawing : public ::testing::TestWithParam<int> {
 protected:
  void SetUp() override {
    const problems::TimingDocument t = fixture_timing();
    spec.follower = problems::cam_profile(t, problems::CamProfile::Source::kTiming);
    spec.crank_direction = t.direction;
    spec.cam_direction = GetParam();
    spec.alpha_max = deg_to_rad(58);
    spec.cross_check = false;
    // At a distance of whole teeth of 2 mm, as the cam stage makes it.
    const problems::CamSpec free = spec;
    d = problems::cam_on_gears(free, problems::design_cam(free), 2e-3, 1.0, &spec);
    ASSERT_TRUE(d.feasible()) << d.outcome.reason;
    sim = problems::simulate_cam(t, spec, d, 0.015);
    m = problems::machine_layout(t, spec, d, 0.015, 2e-3, "module");
  }
  problems::CamSpec spec;
  problems::CamDesign d;
  problems::CamSimulation sim;
  problems::MachineLayout m;
};

TEST_P(MachineDrawing, EveryFrameIsTheMechanismTheSimulationRan) {
  const geometry::FourBar& fb = m.linkage;
  const Point2 pivot{fb.pivot_x(), fb.pivot_y()};
  double cam_speed = NAN;  // absolute, in carrier turns
  for (const problems::GearOption& g : problems::gear_options(spec.crank_direction)) {
    if (g.cam_relative == spec.cam_direction) cam_speed = g.cam_speed;
  }
  const size_t steps = sim.crank_deg.size() - 1;
  double previous_angle = NAN, previous_x = NAN;
  for (int fr = 0; fr < kAnimationFrames; ++fr) {
    for (int side = 0; side < 2; ++side) {
      const size_t k = animation_step(fr, side, steps);
      const double crank = deg_to_rad(sim.crank_deg[k]);
      const problems::MachinePose p = problems::machine_pose(m, sim.x_deg[k], crank);
      // The roller centre on the pitch curve and the roller touching the profile, both turned into the hip frame.
      std::vector<Point2> pitch, profile;
      for (const Point2& q : d.pitch_curve) pitch.push_back(problems::cam_point(p, q));
      for (const Point2& q : d.profile) profile.push_back(problems::cam_point(p, q));
      EXPECT_LT(to_polyline(p.roller, pitch), 2e-5) << "frame " << fr << " side " << side;
      EXPECT_NEAR(to_polyline(p.roller, profile), d.roller_radius, 2e-5) << "frame " << fr << " side " << side;
      // The arm: the follower length from the crank pivot, along the crank towards B.
      geometry::FourBarPose<double> pose;
      ASSERT_TRUE(geometry::fourbar_pose(fb.p.data(), fb.branch, crank, &pose));
      EXPECT_NEAR(distance(p.roller, pivot), spec.follower_length, 1e-12);
      const double ux = pose.bx - pivot.x, uy = pose.by - pivot.y, vx = p.roller.x - pivot.x, vy = p.roller.y - pivot.y;
      EXPECT_NEAR(ux * vy - uy * vx, 0.0, 1e-12);
      EXPECT_GT(ux * vx + uy * vy, 0.0);
      // The carrier holds the cam centre at the pivot distance; the sun sits
      // on the input shaft, the planet under the cam; neighbours mesh.
      EXPECT_NEAR(distance(p.cam_centre, pivot), d.pivot_distance, 1e-12);
      ASSERT_EQ(p.gears.size(), m.gears.gears.size());
      EXPECT_NEAR(distance(p.gears.front().centre, pivot), 0.0, 1e-12);
      EXPECT_NEAR(distance(p.gears.back().centre, p.cam_centre), 0.0, 1e-12);
      for (size_t i = 0; i + 1 < p.gears.size(); ++i) {
        EXPECT_NEAR(distance(p.gears[i].centre, p.gears[i + 1].centre), p.gears[i].radius + p.gears[i + 1].radius, 1e-12);
      }
    }
    // The cam turns at the gear train's absolute speed (Table 3.4: 0 keeps its orientation, 2 twice the carrier).
    const size_t k = animation_step(fr, 0, steps);
    const double angle = problems::machine_pose(m, sim.x_deg[k], 0.0).cam_angle;
    if (fr > 0) {
      const double expected = cam_speed * deg_to_rad(sim.x_deg[k] - previous_x);
      EXPECT_NEAR(std::remainder(angle - previous_angle - expected, kTwoPi), 0.0, 1e-12);
    }
    previous_angle = angle;
    previous_x = sim.x_deg[k];
  }
}

TEST_P(MachineDrawing, TheFootprintHoldsEveryDrawnPointAndNoMore) {
  problems::MachineExtent e;
  ASSERT_TRUE(problems::machine_extent(m, 3600, &e));
  EXPECT_DOUBLE_EQ(e.cam_max_radius, d.max_profile_radius);
  // The drawn outline keeps every profile point within 0.1 mm, with far fewer points.
  const std::vector<Point2> outline = cam_outline(d.profile);
  EXPECT_LT(outline.size(), d.profile.size() / 4);
  double worst = 0;
  for (const Point2& q : d.profile) worst = std::max(worst, to_polyline(q, outline));
  EXPECT_LE(worst, 1e-4 + 1e-12);
  const nlohmann::json fig = machine_figure(m, sim, e, {{0.0, 0.0}});
  ASSERT_EQ(fig.at("frames").size(), static_cast<size_t>(kAnimationFrames));
  auto inside = [&](Point2 q, const std::string& what) {
    const double tol = 2e-5;  // the footprint samples the cycle; the page's points are rounded to 1e-5 m
    EXPECT_TRUE(q.x >= e.x_min - tol && q.x <= e.x_max + tol && q.y >= e.y_min - tol && q.y <= e.y_max + tol)
        << what << " at (" << q.x << ", " << q.y << ")";
  };
  for (const auto& frame : fig.at("frames")) {
    for (const char* side : {"right", "left"}) {
      const nlohmann::json& s = frame.at(side);
      for (const char* part : {"cam", "cam_mark", "carrier", "arm", "roller", "gears"}) {
        for (const auto& q : s.at(part)) {
          if (!q.at("x").is_null()) inside(point(q), std::string(side) + " " + part);
        }
      }
      // The drawn roller is R_r about its centre, and it touches the drawn cam.
      const Point2 c = point(s.at("roller_centre"));
      for (const auto& q : s.at("roller")) EXPECT_NEAR(distance(point(q), c), d.roller_radius, 2e-5);
      std::vector<Point2> cam;
      for (const auto& q : s.at("cam")) cam.push_back(point(q));
      EXPECT_NEAR(to_polyline(c, cam), d.roller_radius, 2e-4);
    }
  }
  // No more than what moves: the cam, roller and gears at gait times between
  // the footprint's samples, with the linkage, reach every side of it.
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  auto reach = [&](Point2 q, double r) {
    x0 = std::min(x0, q.x - r);
    x1 = std::max(x1, q.x + r);
    y0 = std::min(y0, q.y - r);
    y1 = std::max(y1, q.y + r);
  };
  for (int k = 0; k < 997; ++k) {
    const double theta = kTwoPi * (k + 0.37) / 997;
    const problems::MachinePose p = problems::machine_pose(m, 360.0 * (k + 0.37) / 997, theta);
    for (const Point2& q : d.profile) reach(problems::cam_point(p, q), 0.0);
    for (const problems::Circle& g : p.gears) reach(g.centre, g.radius);
    reach(p.roller, d.roller_radius);
    geometry::FourBarPose<double> pose;
    ASSERT_TRUE(geometry::fourbar_pose(m.linkage.p.data(), m.linkage.branch, theta, &pose));
    for (Point2 q : {Point2{pose.bx, pose.by}, Point2{pose.cx, pose.cy}, Point2{pose.px, pose.py}}) reach(q, 0.0);
  }
  reach({m.linkage.rocker_pivot_x(), m.linkage.rocker_pivot_y()}, 0.0);
  EXPECT_NEAR(x0, e.x_min, 1e-4);
  EXPECT_NEAR(x1, e.x_max, 1e-4);
  EXPECT_NEAR(y0, e.y_min, 1e-4);
  EXPECT_NEAR(y1, e.y_max, 1e-4);
  // The cam is placed at 3600 gait times: turning up to 0.2 deg between
  // them, a point 0.6 m out reaches R d^2 / 8 ~ 1e-6 m further between samples.
  EXPECT_GE(x0, e.x_min - 1e-6) << x0 - e.x_min;
  EXPECT_LE(x1, e.x_max + 1e-6) << x1 - e.x_max;
}

INSTANTIATE_TEST_SUITE_P(BothCamDirections, MachineDrawing, ::testing::Values(-1, 1));

}  // namespace
}  // namespace synth
