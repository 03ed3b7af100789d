#include "problems/dynamics/cam_closure.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "common/units.h"
#include "problems/dynamics/drive_dynamics.h"
#include "tests/support/timing_fixture.h"

namespace synth::problems {
namespace {

struct Fixture {
  TimingDocument timing = fixture_timing();
  CamSpec spec;
  CamDesign design;
  DriveDynamics drive;
  Fixture() {
    spec.follower = cam_profile(timing, CamProfile::Source::kTiming);
    spec.crank_direction = timing.direction;
    spec.cam_direction = -1;
    spec.alpha_max = deg_to_rad(58);
    spec.cross_check = false;
    design = design_cam(spec);
    DriveSpec d;
    d.linkage = geometry::transformed(timing.context.linkage, 0.998, 0.0);
    d.leg = timing.context.leg;
    d.inertia = leg_inertia(75.0, 1.75, d.leg);
    d.crank = crank_of_cam(timing, spec);
    d.cycle_time_s = 1.2;
    d.instants = 720;
    drive = drive_dynamics(d);
  }
};

// The follower's balance about its pivot: the contact's moment F L cos(alpha)
// less the spring's is the torque the crank needs against its travel.
TEST(CamClosure, TheDesignedSpringKeepsTheRollerOnTheCamAndHalfItsPreloadDoesNot) {
  const Fixture f;
  ASSERT_TRUE(f.design.feasible()) << f.design.outcome.reason;
  const std::vector<double>& x = f.drive.leg.x_deg;
  const std::vector<double>& torque = f.drive.leg.crank_torque;
  const CamClosure c = cam_closure(f.spec, f.design, x, torque, ClosureOptions{});
  EXPECT_GT(c.min_margin, 0.0);
  EXPECT_GT(c.spring.rate, 0.0);
  EXPECT_NEAR(c.spring.preload, c.spring.rate * kPi, 1e-12);
  double largest_drive = 0;
  for (size_t k = 0; k < x.size(); ++k) {
    const CamContact at = cam_contact(f.spec, f.design, x[k]);
    EXPECT_GE(c.contact_force[k], 0.0) << x[k];
    EXPECT_NEAR(c.contact_force[k] * f.spec.follower_length * std::cos(at.pressure_angle) - c.spring_torque[k], -torque[k],
                1e-9 * (1 + c.spring_torque[k]));
    // The spring's torque is at least 1.25 times the drive's wherever the crank needs driving.
    if (torque[k] > 0) {
      EXPECT_GE(c.spring_torque[k], 1.25 * torque[k] - 1e-9);
    }
    largest_drive = std::max(largest_drive, torque[k]);
  }
  EXPECT_GT(largest_drive, 1.0);
  TorsionSpring half = c.spring;
  half.preload /= 2;
  const CamClosure weak = cam_closure_with(f.spec, f.design, x, torque, half, 0.02);
  EXPECT_LT(weak.min_margin, 0.0);
}

// The gears turn the cam with the contact force's moment about the cam
// centre: the force on the common normal, which passes through the roller
// centre and the instant centre I = C / (1 - k) (SPEC).
TEST(CamClosure, TheCamTorqueIsTheContactForcesMomentAboutTheCamCentre) {
  const Fixture f;
  ASSERT_TRUE(f.design.feasible());
  const CamClosure c = cam_closure(f.spec, f.design, f.drive.leg.x_deg, f.drive.leg.crank_torque, ClosureOptions{});
  const double L = f.spec.follower_length;
  const geometry::Point2 C = f.design.center_design;
  for (size_t k = 0; k < c.cam_torque.size(); k += 7) {
    const CamContact at = cam_contact(f.spec, f.design, f.drive.leg.x_deg[k]);
    const double kk = f.design.sigma_design * at.dpsi;
    const geometry::Point2 B{L * std::cos(at.psi), L * std::sin(at.psi)}, I{C.x / (1 - kk), C.y / (1 - kk)};
    const double ux = I.x - B.x, uy = I.y - B.y, n = std::hypot(ux, uy);
    const double arm = std::abs((C.x - B.x) * uy / n - (C.y - B.y) * ux / n);
    EXPECT_NEAR(std::abs(c.cam_torque[k]), c.contact_force[k] * arm, 1e-9 * (1 + std::abs(c.cam_torque[k]))) << k;
  }
  EXPECT_GT(c.max_cam_torque, 1.0);
}

// Hertz line contact against its half-width form: b = sqrt(4 F R* / (pi w E*)),
// p0 = 2 F / (pi b w).
TEST(CamClosure, HertzStressIsTheLineContactsPeakPressure) {
  const double force = 1000, width = 0.01, r1 = 0.05, r2 = 0.02;
  const double e_star = 207e9 / (2 * (1 - 0.28 * 0.28)), rs = 1 / (1 / r1 + 1 / r2);
  const double b = std::sqrt(4 * force * rs / (kPi * width * e_star));
  EXPECT_NEAR(hertz_line_stress(force, r1, r2, width), 2 * force / (kPi * b * width), 1.0);
  // A concave profile wider than the roller conforms more: lower stress; tighter, it cannot hold the roller.
  EXPECT_LT(hertz_line_stress(force, -0.05, r2, width), hertz_line_stress(force, 1e9, r2, width));
  EXPECT_TRUE(std::isinf(hertz_line_stress(force, -0.01, r2, width)));
}

}  // namespace
}  // namespace synth::problems
