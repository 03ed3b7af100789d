#include "problems/dynamics/drive_dynamics.h"

#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "common/units.h"
#include "geometry/rotate.h"
#include "problems/cam/cam_design.h"
#include "problems/dynamics/machine_masses.h"
#include "problems/machine/machine_layout.h"
#include "geometry/fourbar.h"
#include "geometry/leg.h"
#include "problems/dynamics/planar_dynamics.h"
#include "problems/dynamics/segment_table.h"
#include "problems/dynamics/trainer_bodies.h"
#include "tests/support/timing_fixture.h"

namespace synth::problems {
namespace {

using geometry::Point2;

// A crank turning with constant angular acceleration from theta0.
CrankState crank_at(double t, double theta0 = 0.4, double omega0 = 3.0, double alpha = 1.7) {
  return {theta0 + omega0 * t + 0.5 * alpha * t * t, omega0 + alpha * t, alpha};
}

// The shipped H = 1.75 m linkage shrunk by 0.2 % about the hip (inside the
// leg's reach at every instant) and its timing function.
struct Trainer {
  TimingDocument timing = fixture_timing();
  geometry::FourBar linkage = geometry::transformed(timing.context.linkage, 0.998, 0.0);
  geometry::LegLengths leg = timing.context.leg;
  TrainerInertia inertia = leg_inertia(75.0, 1.75, timing.context.leg);
};

// A smooth periodic crank motion, always forward: theta0 + d (x + 0.3 sin x + 0.1 cos 2x), x in rad.
CrankOfGait smooth_crank(double theta0, int d) {
  CrankOfGait c;
  c.direction = d;
  c.angle = [theta0, d](double x_deg, int order) {
    const double x = deg_to_rad(x_deg), r = deg_to_rad(1.0);
    switch (order) {
      case 0: return theta0 + d * (x + 0.3 * std::sin(x) + 0.1 * std::cos(2 * x));
      case 1: return d * r * (1 + 0.3 * std::cos(x) - 0.2 * std::sin(2 * x));
      default: return d * r * r * (-0.3 * std::sin(x) - 0.4 * std::cos(2 * x));
    }
  };
  return c;
}

DriveSpec drive_spec(const Trainer& t, double cycle_time) {
  DriveSpec s;
  s.linkage = t.linkage;
  s.leg = t.leg;
  s.inertia = t.inertia;
  s.crank = crank_of_timing(t.timing);
  s.cycle_time_s = cycle_time;
  return s;
}

// The bodies' kinetic and potential energy (J) from their positions alone,
// at crank angle theta, its velocity from central differences of the
// positions over +-h in time.
struct Energy {
  double kinetic = 0, potential = 0;
};
bool positions(const Trainer& t, double theta, std::vector<Point2>* com, std::vector<double>* angle) {
  Mechanism m;
  if (!trainer_mechanism(t.linkage, t.leg, t.inertia, {theta, 0, 0}, {0, 0}, &m)) return false;
  com->clear();
  angle->clear();
  for (const BodyState& b : m.bodies) {
    com->push_back(b.com.p);
    angle->push_back(b.angle.phi);
  }
  return true;
}

TEST(PlanarDynamics, APendulumNeedsItsClosedFormTorque) {
  const double mass = 2.0, r = 0.3, ic = 0.05;
  for (double t : {0.0, 0.3, 0.9}) {
    const CrankState s = crank_at(t);
    Mechanism m;
    BodyState b;
    b.mass = mass;
    b.inertia = ic;
    const geometry::PointMotion pivot{{0, 0}, {0, 0}, {0, 0}};
    b.com = geometry::point_on_body(pivot, s, {r * std::cos(s.phi), r * std::sin(s.phi)});
    b.angle = s;
    m.bodies = {b};
    m.pins = {{0, -1, {0, 0}}};
    const NewtonEuler ne = newton_euler(m);
    ASSERT_TRUE(ne.ok);
    const double expected = (ic + mass * r * r) * s.alpha + mass * m.gravity * r * std::cos(s.phi);
    EXPECT_NEAR(ne.torque, expected, 1e-12 * std::abs(expected) + 1e-12);
    EXPECT_NEAR(ne.torque * s.omega, power_balance(m), 1e-9);
    // Friction in the pin: its torque mu r |F| against the turning, F = m (a - g) whatever the torque.
    m.pins[0].friction_arm = 0.002;
    const NewtonEuler rubbing = newton_euler(m);
    ASSERT_TRUE(rubbing.ok);
    const double force = mass * std::hypot(b.com.a.x, b.com.a.y + m.gravity);
    EXPECT_NEAR(rubbing.torque, expected + 0.002 * force, 1e-9 * (1 + std::abs(expected)));
    EXPECT_NEAR(rubbing.torque * s.omega, power_balance(m) + pin_dissipation(m, rubbing), 1e-9);
  }
}

// A parallelogram four-bar carrying a mass on its coupler: the coupler
// translates on a circle of the crank's radius, so the crank needs
// m a^2 theta'' + m g a cos(theta) whatever the coupler's inertia.
TEST(PlanarDynamics, AParallelogramsCrankTorqueIsItsClosedForm) {
  const double a = 0.1, b = 0.3, mass = 3.0;
  geometry::FourBar fb;
  fb.p = {0.0, -0.6, a, b, a, b, 0.0, b / 2, 0.0};
  geometry::LegLengths leg{0.45, 0.45};
  TrainerInertia in;
  in.coupler = {mass, 0.7, b / 2, 0.0};
  // The parallel assembly: C to the left of B->D while the crank is in (0, pi).
  fb.branch = 1;
  for (double t : {0.0, 0.2, 0.5, 0.7}) {
    const CrankState s = crank_at(t);
    Mechanism m;
    ASSERT_TRUE(trainer_mechanism(fb, leg, in, s, {0, 0}, &m));
    EXPECT_NEAR(m.bodies[kCouplerBody].angle.omega, 0.0, 1e-12);
    const NewtonEuler ne = newton_euler(m);
    ASSERT_TRUE(ne.ok);
    const double expected = mass * a * a * s.alpha + mass * m.gravity * a * std::cos(s.phi);
    EXPECT_NEAR(ne.torque, expected, 1e-9) << t;
    EXPECT_LT(ne.residual, 1e-9);
  }
}

// Every body's velocity and acceleration (dyad rates) against central
// differences of its position and angle in time.
TEST(TrainerBodies, RatesEqualCentralDifferencesOfThePositions) {
  const Trainer tr;
  const double h = 1e-5;
  for (double t : {0.0, 0.4, 1.1, 1.9}) {
    const CrankState s = crank_at(t);
    Mechanism m;
    ASSERT_TRUE(trainer_mechanism(tr.linkage, tr.leg, tr.inertia, s, {0, 0}, &m));
    std::vector<Point2> cm, c0, cp;
    std::vector<double> am, a0, ap;
    ASSERT_TRUE(positions(tr, crank_at(t - h).phi, &cm, &am));
    ASSERT_TRUE(positions(tr, s.phi, &c0, &a0));
    ASSERT_TRUE(positions(tr, crank_at(t + h).phi, &cp, &ap));
    for (size_t i = 0; i < m.bodies.size(); ++i) {
      const BodyState& b = m.bodies[i];
      const double wrap = std::remainder(ap[i] - am[i], kTwoPi);
      EXPECT_NEAR(b.angle.omega, wrap / (2 * h), 1e-5 * (1 + std::abs(b.angle.omega))) << i;
      const double dd = std::remainder(ap[i] - a0[i], kTwoPi) - std::remainder(a0[i] - am[i], kTwoPi);
      EXPECT_NEAR(b.angle.alpha, dd / (h * h), 1e-3 * (1 + std::abs(b.angle.alpha))) << i;
      EXPECT_NEAR(b.com.v.x, (cp[i].x - cm[i].x) / (2 * h), 1e-6 * (1 + std::abs(b.com.v.x))) << i;
      EXPECT_NEAR(b.com.v.y, (cp[i].y - cm[i].y) / (2 * h), 1e-6 * (1 + std::abs(b.com.v.y))) << i;
      EXPECT_NEAR(b.com.a.x, (cp[i].x - 2 * c0[i].x + cm[i].x) / (h * h), 1e-3 * (1 + std::abs(b.com.a.x))) << i;
      EXPECT_NEAR(b.com.a.y, (cp[i].y - 2 * c0[i].y + cm[i].y) / (h * h), 1e-3 * (1 + std::abs(b.com.a.y))) << i;
    }
  }
}

// Newton-Euler and the power balance agree at every instant; the passive
// leg's crank work over a smooth periodic cycle is zero (the rectangle rule
// is exact to rounding on it); the stance load's is not.
TEST(DriveDynamics, TheTwoFormulationsAgreeAndACycleDoesNoWork) {
  const Trainer tr;
  for (double cycle : {1.2, 2.0}) {
    DriveSpec spec = drive_spec(tr, cycle);
    spec.crank = smooth_crank(tr.timing.theta_ref, tr.timing.direction);
    const DriveDynamics d = drive_dynamics(spec);
    EXPECT_LT(d.leg.formulation_difference, 1e-9) << cycle;
    EXPECT_LT(d.leg.max_residual, 1e-8);
    double absolute = 0;
    for (double p : d.leg.power) absolute += std::abs(p) * cycle / d.leg.power.size();
    EXPECT_LT(std::abs(d.leg.net_work_j), 1e-9 * absolute) << cycle;
    // The input is both legs, half a cycle apart.
    const size_t n = d.input_power.size();
    EXPECT_NEAR(d.input_power[10], d.leg.power[10] + d.leg.power[10 + n / 2], 1e-12);
    EXPECT_NEAR(d.input_torque[10] * d.carrier_speed, d.input_power[10], 1e-9);
  }
  // With friction in the machine's pins the cycle's work is what they dissipate.
  DriveSpec rubbing = drive_spec(tr, 1.2);
  rubbing.crank = smooth_crank(tr.timing.theta_ref, tr.timing.direction);
  rubbing.friction_arm = 0.1 * 0.01;
  const DriveDynamics r = drive_dynamics(rubbing);
  EXPECT_LT(r.leg.formulation_difference, 1e-9);
  EXPECT_GT(r.leg.dissipated_j, 0.01);
  EXPECT_NEAR(r.leg.net_work_j, r.leg.dissipated_j, 1e-9 * r.leg.dissipated_j);
  DriveSpec loaded = drive_spec(tr, 1.2);
  loaded.crank = smooth_crank(tr.timing.theta_ref, tr.timing.direction);
  loaded.plate_load_n = 0.3 * 75.0 * kGravity;
  const DriveDynamics d = drive_dynamics(loaded);
  EXPECT_LT(d.leg.formulation_difference, 1e-9);
  EXPECT_GT(std::abs(d.leg.net_work_j), 1.0);
}

// The crank torque against an independent computation from positions
// alone: the energy of every body by Winter's table, its rate by central
// differences in time, over the crank's speed.
TEST(DriveDynamics, TheCrankTorqueIsTheRateOfTheLegsEnergy) {
  const Trainer tr;
  const double cycle = 1.2, x_rate = 360.0 / cycle, h = 1e-3;  // h: deg of gait time
  const DriveDynamics d = drive_dynamics(drive_spec(tr, cycle));
  const CrankOfGait crank = crank_of_timing(tr.timing);
  const auto energy = [&](double x) {
    const double dt = h / x_rate;
    std::vector<Point2> cm, cp, c0;
    std::vector<double> am, ap, a0;
    EXPECT_TRUE(positions(tr, crank.angle(x - h, 0), &cm, &am));
    EXPECT_TRUE(positions(tr, crank.angle(x + h, 0), &cp, &ap));
    EXPECT_TRUE(positions(tr, crank.angle(x, 0), &c0, &a0));
    const double mass[] = {0, tr.inertia.foot_mass, 0, tr.inertia.thigh_mass, tr.inertia.shank_mass};
    const double inertia[] = {0, tr.inertia.foot_inertia, 0, tr.inertia.thigh_inertia, tr.inertia.shank_inertia};
    double e = 0;
    for (size_t i = 0; i < c0.size(); ++i) {
      const double vx = (cp[i].x - cm[i].x) / (2 * dt), vy = (cp[i].y - cm[i].y) / (2 * dt);
      const double w = std::remainder(ap[i] - am[i], kTwoPi) / (2 * dt);
      e += 0.5 * mass[i] * (vx * vx + vy * vy) + 0.5 * inertia[i] * w * w + mass[i] * kGravity * c0[i].y;
    }
    return e;
  };
  double peak = 0, worst = 0;
  for (size_t k = 0; k < d.leg.x_deg.size(); k += 45) {
    const double x = d.leg.x_deg[k] + 0.5;  // off the grid of the dynamics
    const double power = (energy(x + 0.01) - energy(x - 0.01)) / (0.02 / x_rate);
    const double omega = crank.angle(x, 1) * x_rate * crank.direction;
    const double torque = power / omega;
    // The dynamics at the same instant.
    DriveSpec one = drive_spec(tr, cycle);
    one.instants = 2;
    one.crank.angle = [&crank, x](double at, int order) { return crank.angle(at + x, order); };
    const double ours = drive_dynamics(one).leg.crank_torque[0];
    peak = std::max(peak, std::abs(torque));
    worst = std::max(worst, std::abs(ours - torque));
  }
  EXPECT_GT(peak, 1.0);
  EXPECT_LT(worst, 1e-4 * peak);
}

// As the cycle time grows the torque tends to the statics: the rate of the
// potential energy with the crank angle (virtual work).
TEST(DriveDynamics, TheSlowLimitIsTheStatics) {
  const Trainer tr;
  const DriveDynamics d = drive_dynamics(drive_spec(tr, 1e6));
  const CrankOfGait crank = crank_of_timing(tr.timing);
  const auto potential = [&](double theta) {
    std::vector<Point2> c;
    std::vector<double> a;
    EXPECT_TRUE(positions(tr, theta, &c, &a));
    return kGravity * (tr.inertia.foot_mass * c[kCouplerBody].y + tr.inertia.thigh_mass * c[kThighBody].y +
                       tr.inertia.shank_mass * c[kShankBody].y);
  };
  for (size_t k = 0; k < d.leg.x_deg.size(); k += 300) {
    const double th = crank.angle(d.leg.x_deg[k], 0), dth = 1e-6;
    const double statics = crank.direction * (potential(th + dth) - potential(th - dth)) / (2 * dth);
    EXPECT_NEAR(d.leg.crank_torque[k], statics, 1e-6 * (1 + std::abs(statics))) << d.leg.x_deg[k];
  }
}

}  // namespace
}  // namespace synth::problems

namespace synth::problems {
namespace {

TEST(MachineMasses, PlatesWeighAsTheirClosedForms) {
  // A 0.2 x 0.1 m rectangle, 10 mm of density 1000: 0.2 kg, centroid at its middle, I = m (a^2 + b^2) / 12.
  const PlanarMass r = polygon_mass({{0, 0}, {0.2, 0}, {0.2, 0.1}, {0, 0.1}}, 0.01, 1000);
  EXPECT_NEAR(r.mass, 0.2, 1e-12);
  EXPECT_NEAR(r.com.x, 0.1, 1e-12);
  EXPECT_NEAR(r.com.y, 0.05, 1e-12);
  EXPECT_NEAR(r.inertia, 0.2 * (0.04 + 0.01) / 12, 1e-12);
  // A circle as a 3600-gon (clockwise) against the disc.
  std::vector<geometry::Point2> ring;
  for (int k = 0; k < 3600; ++k) ring.push_back({0.3 + 0.05 * std::cos(-kTwoPi * k / 3600), 0.05 * std::sin(-kTwoPi * k / 3600)});
  const PlanarMass c = polygon_mass(ring, 0.01, 7850), d = disc_mass({0.3, 0}, 0.05, 0.01, 7850);
  EXPECT_NEAR(c.mass, d.mass, 1e-5 * d.mass);
  EXPECT_NEAR(c.inertia, d.inertia, 1e-5 * d.inertia);
  EXPECT_NEAR(c.com.x, 0.3, 1e-12);
  // Two parts combined: parallel axes.
  const PlanarMass both = combined({d, disc_mass({-0.3, 0}, 0.05, 0.01, 7850)});
  EXPECT_NEAR(both.com.x, 0.0, 1e-12);
  EXPECT_NEAR(both.inertia, 2 * d.inertia + 2 * d.mass * 0.09, 1e-12);
}

// The timing mechanism turned by the shaft at constant speed: its power is
// the rate of its potential energy (central differences of its centres of
// mass); the counterweight cancels it when the cam keeps its orientation.
TEST(TimingAssembly, ItsPowerIsTheRateOfItsPotentialAndTheCounterweightCancelsIt) {
  TimingDocument t = fixture_timing();
  t.context.linkage = geometry::transformed(t.context.linkage, 0.998, 0.0);
  CamSpec spec;
  spec.follower = cam_profile(t, CamProfile::Source::kTiming);
  spec.crank_direction = t.direction;
  spec.alpha_max = deg_to_rad(58);
  spec.cross_check = false;
  for (int dir : {-1, 1}) {
    spec.cam_direction = dir;
    CamSpec geared;
    const CamDesign cam = cam_on_gears(spec, design_cam(spec), 2e-3, 1.0, &geared);
    ASSERT_TRUE(cam.feasible()) << cam.outcome.reason;
    const MachineLayout layout = machine_layout(t, geared, cam, 0.015, 2e-3, "module");
    const MachineMasses masses = machine_masses(layout, MachineMaterial{});
    const bool stationary = t.direction + dir == 0;
    for (bool weight : {false, true}) {
      DriveSpec s;
      s.linkage = t.context.linkage;
      s.leg = t.context.leg;
      s.crank = crank_of_timing(t);
      s.instants = 360;
      s.timing = timing_assembly(layout, masses, weight);
      const DriveDynamics d = drive_dynamics(s);
      const double x_rate = 360.0 / s.cycle_time_s, h = 1e-3, dt = h / x_rate;
      // Both centres of mass at gait time x, in the hip frame.
      const auto centres = [&](double x) {
        const MachinePose p = machine_pose(layout, x, 0.0);
        const geometry::Point2 c = geometry::rotate(p.carrier, s.timing->carrier.com), q = cam_point(p, masses.cam.com);
        return std::array<geometry::Point2, 2>{geometry::Point2{p.pivot.x + c.x, p.pivot.y + c.y}, q};
      };
      const double mass[] = {s.timing->carrier.mass, masses.cam.mass};
      const auto energy = [&](double x) {  // the spins' energy is constant at constant speed
        const auto a = centres(x - h), b = centres(x + h), c = centres(x);
        double e = 0;
        for (int i = 0; i < 2; ++i) {
          const double vx = (b[i].x - a[i].x) / (2 * dt), vy = (b[i].y - a[i].y) / (2 * dt);
          e += 0.5 * mass[i] * (vx * vx + vy * vy) + mass[i] * kGravity * c[i].y;
        }
        return e;
      };
      double peak = 0;
      for (size_t k = 0; k < d.timing_power.size(); k += 10) {
        const double x = d.leg.x_deg[k], rate = (energy(x + 0.1) - energy(x - 0.1)) / (0.2 / x_rate);
        EXPECT_NEAR(d.timing_power[k], rate, 1e-4 + 1e-4 * std::abs(rate)) << x;
        peak = std::max(peak, std::abs(d.timing_power[k]));
      }
      if (!weight && stationary) {
        EXPECT_NEAR(peak, kGravity * s.timing->static_moment_kg_m * kTwoPi / s.cycle_time_s, 1e-3 * peak);
      }
      if (weight && stationary) {
        EXPECT_LT(peak, 1e-9);
      }
    }
  }
}

}  // namespace
}  // namespace synth::problems
