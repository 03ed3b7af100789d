#include "problems/cam/cam_simulation.h"

#include <cmath>
#include <limits>

#include "common/input_error.h"
#include "common/units.h"
#include "geometry/rotate.h"

namespace synth::problems {
namespace {

using geometry::Point2;
using geometry::rotate;

constexpr int kPitchPoints = 36000;  // dense pitch polyline of the designed cam
constexpr int kWindow = 400;         // segments searched either side of the last contact
constexpr double kMaxStepDeg = 0.5;  // largest cam step between contact solves

double wrap_pi(double a) { return std::remainder(a, kTwoPi); }
double wrap_360(double x) { return std::fmod(std::fmod(x, 360.0) + 360.0, 360.0); }

// One leg's timing mechanism in its carrier's frame (physical): follower
// pivot at the origin, cam centre C, the pitch curve turning with the cam.
// The dense pitch polyline is built once and shared by every run.
class Mechanism {
 public:
  Mechanism(const CamSpec& spec, const CamDesign& d) : spec_(spec), center_(d.center) {
    const geometry::CamSetup cam{spec.follower_length, d.roller_radius, d.sigma_design, d.center_design};
    for (int k = 0; k < kPitchPoints; ++k) {
      const double th = kTwoPi * k / kPitchPoints;
      pitch_.push_back(to_physical(geometry::pitch_point(cam, th, follower_state(spec.follower, th)), spec.crank_direction));
    }
  }

  // Arm angle relative to the carrier (rad) with the cam turned by `turn`
  // (rad) relative to the carrier: where the arm circle meets the pitch
  // polyline, the meeting nearest `previous`. `last_segment` is the
  // segment of the last contact of this run (-1: none yet, search all).
  double arm_angle(double turn, double previous, int* last_segment) const {
    const double L = spec_.follower_length;
    const int m = static_cast<int>(pitch_.size());
    const bool full = *last_segment < 0;
    const int lo = full ? 0 : *last_segment - kWindow, hi = full ? m : *last_segment + kWindow;
    double best = std::numeric_limits<double>::infinity(), angle = previous;
    int seg = -1;
    for (int j = lo; j < hi; ++j) {
      const int k = ((j % m) + m) % m;
      const Point2 a = placed(turn, k), b = placed(turn, (k + 1) % m);
      // |a + t (b - a)| = L, t in [0, 1].
      const double dx = b.x - a.x, dy = b.y - a.y;
      const double qa = dx * dx + dy * dy, qb = 2 * (a.x * dx + a.y * dy), qc = a.x * a.x + a.y * a.y - L * L;
      const double disc = qb * qb - 4 * qa * qc;
      if (!(qa > 0) || disc < 0) continue;
      for (double sgn : {-1.0, 1.0}) {
        const double t = (-qb + sgn * std::sqrt(disc)) / (2 * qa);
        if (t < 0 || t > 1) continue;
        const double step = wrap_pi(std::atan2(a.y + t * dy, a.x + t * dx) - previous);
        if (std::abs(step) < best) {
          best = std::abs(step);
          angle = previous + step;
          seg = k;
        }
      }
    }
    if (seg < 0) throw InfeasibleError("cam simulation: the roller found no contact with the cam");
    *last_segment = seg;
    return angle;
  }

 private:
  Point2 placed(double turn, int k) const {
    const Point2 p = rotate(turn, pitch_[static_cast<size_t>(k)]);
    return {center_.x + p.x, center_.y + p.y};
  }
  const CamSpec& spec_;
  Point2 center_;
  std::vector<Point2> pitch_;
};

// Crank angles (rad, absolute) of a mechanism assembled at gait time x0
// (deg), at each of `times` (its own gait time, deg, increasing from x0).
std::vector<double> run(const TimingDocument& t, const CamSpec& spec, const Mechanism& m, double x0,
                        const std::vector<double>& times) {
  const CarrierMotion motion = carrier_motion(t, spec);
  // Assembly: the arm put where the profile says at x0; contact from then on.
  int contact = -1;
  double arm = -spec.crank_direction * deg_to_rad(spec.follower(wrap_360(x0 - t.rotation_deg)));
  arm = m.arm_angle(motion.cam_turn(x0), arm, &contact);
  std::vector<double> out;
  double at = x0;
  for (double x : times) {
    // Sub-steps keep the contact within the search window of the last one.
    const int sub = std::max(1, static_cast<int>(std::ceil((x - at) / kMaxStepDeg)));
    for (int k = 1; k <= sub; ++k) arm = m.arm_angle(motion.cam_turn(at + (x - at) * k / sub), arm, &contact);
    at = x;
    out.push_back(motion.carrier(x) + arm);
  }
  return out;
}

// The leg at the crank angles `crank[j]`, being at gait sample (j + phase) mod n.
LegTrace trace_leg(const TimingContext& ctx, const std::vector<double>& crank, size_t phase) {
  LegTrace tr;
  const size_t n = ctx.targets.size();
  for (size_t j = 0; j < crank.size(); ++j) {
    const size_t g = (j + phase) % n;
    double x = NAN, y = NAN, hip = NAN, knee = NAN;
    if (!geometry::coupler_point(ctx.linkage, crank[j], &x, &y) || !geometry::leg_inverse(ctx.leg, x, y, &hip, &knee)) {
      ++tr.ik_failures;
      ++tr.outside_band;
      hip = knee = NAN;
    } else if (std::abs(hip - ctx.hip_mean[g]) > ctx.hip_sd[g] || std::abs(knee - ctx.knee_mean[g]) > ctx.knee_sd[g]) {
      ++tr.outside_band;
    }
    const double err = std::hypot(x - ctx.targets[g].x, y - ctx.targets[g].y);
    if (!(err <= tr.max_ankle_error_m)) {
      tr.max_ankle_error_m = err;
      tr.max_ankle_error_sample = static_cast<int>(g);
    }
    tr.ankle.push_back({x, y});
    tr.hip_deg.push_back(rad_to_deg(hip));
    tr.knee_deg.push_back(rad_to_deg(knee));
  }
  return tr;
}

// Time (deg) within `times` at which the ankle is nearest `q` (parabolic refinement).
double passing_time(const TimingContext& ctx, const std::vector<double>& times, const std::vector<double>& crank,
                    Point2 q) {
  std::vector<double> d2;
  for (double c : crank) {
    double x = NAN, y = NAN;
    geometry::coupler_point(ctx.linkage, c, &x, &y);
    d2.push_back((x - q.x) * (x - q.x) + (y - q.y) * (y - q.y));
  }
  size_t k = 0;
  for (size_t i = 1; i < d2.size(); ++i) {
    if (d2[i] < d2[k]) k = i;
  }
  if (k == 0 || k + 1 >= d2.size()) return times[k];
  const double a = d2[k - 1], b = d2[k], c = d2[k + 1], den = a - 2 * b + c;
  const double h = times[k + 1] - times[k];
  return times[k] + (den > 0 ? 0.5 * (a - c) / den * h : 0.0);
}

}  // namespace

double CarrierMotion::carrier(double x_deg) const { return theta_ref + direction * deg_to_rad(x_deg + shift_deg); }
double CarrierMotion::cam_turn(double x_deg) const { return cam_direction * deg_to_rad(x_deg - rotation_deg); }

CarrierMotion carrier_motion(const TimingDocument& t, const CamSpec& spec) {
  CarrierMotion m;
  m.direction = t.direction;
  m.cam_direction = spec.cam_direction;
  m.theta_ref = t.theta_ref;
  m.shift_deg = t.shift_deg;
  m.rotation_deg = t.rotation_deg;
  return m;
}

CamSimulation simulate_cam(const TimingDocument& t, const CamSpec& spec, const CamDesign& d, double shaft_radius,
                           int steps) {
  CamSimulation s;
  s.steps = steps;
  const TimingContext& ctx = t.context;
  const size_t n = ctx.targets.size();
  const Mechanism m(spec, d);
  // Right leg over one cycle, densely: crank against the design and the timing function.
  for (int k = 0; k <= steps; ++k) s.x_deg.push_back(360.0 * k / steps);
  const std::vector<double> crank = run(t, spec, m, 0.0, s.x_deg);
  for (size_t k = 0; k < s.x_deg.size(); ++k) {
    const double x = s.x_deg[k];
    s.crank_deg.push_back(rad_to_deg(crank[k]));
    const double design = t.theta_ref + t.direction * deg_to_rad(x - spec.follower(wrap_360(x - t.rotation_deg)) + t.shift_deg);
    const double timing = t.theta_ref + t.direction * deg_to_rad(t.timing(x));
    s.max_crank_error_deg = std::max(s.max_crank_error_deg, std::abs(rad_to_deg(wrap_pi(crank[k] - design))));
    s.max_timing_error_deg = std::max(s.max_timing_error_deg, std::abs(rad_to_deg(wrap_pi(crank[k] - timing))));
  }
  // Both legs at the gait sample times; the left assembled half a cycle on.
  std::vector<double> left_times;
  for (size_t j = 0; j < n; ++j) {
    s.sample_x_deg.push_back(360.0 * j / n);
    left_times.push_back(360.0 * j / n + 180.0);
  }
  s.right = trace_leg(ctx, run(t, spec, m, 0.0, s.sample_x_deg), 0);
  s.left = trace_leg(ctx, run(t, spec, m, 180.0, left_times), n / 2);
  // The linkage alone, crank at the timing map's angles: what the cam is measured against.
  s.linkage_outside_band = trace_leg(ctx, t.map_theta, 0).outside_band;
  // Phase: when each ankle passes gait point 1, in the right leg's time.
  std::vector<double> dense_left;
  for (double x : s.x_deg) dense_left.push_back(x + 180.0);
  const std::vector<double> crank_left = run(t, spec, m, 180.0, dense_left);
  // Search the right leg's pass near its start (either side of the seam) and the left's near 180.
  std::vector<double> around, crank_around;
  for (int k = -steps / 4; k <= steps / 4; ++k) around.push_back(360.0 * k / steps);
  crank_around = run(t, spec, m, around.front(), around);
  const double t_right = passing_time(ctx, around, crank_around, ctx.targets[0]);
  const double t_left = passing_time(ctx, s.x_deg, crank_left, ctx.targets[0]);
  s.phase_shift_percent = wrap_360(t_left - t_right) / 3.6;
  s.shaft_clearance_m = std::hypot(d.center.x, d.center.y) - d.max_profile_radius - shaft_radius;
  return s;
}

}  // namespace synth::problems
