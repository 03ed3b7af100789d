#include "problems/linkage/linkage_evaluation.h"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <sstream>

#include "common/number_text.h"
#include "common/units.h"
#include "geometry/leg.h"
#include "problems/linkage/linkage_tolerance.h"
#include "problems/linkage/motion_bands.h"

namespace synth::problems {
namespace {

constexpr double kLengthTol = 1e-9;  // m
constexpr double kAngleTol = 1e-9;   // rad
constexpr int kBranchCheckSamples = 3600;

void require_at_most(std::vector<Violation>* out, const std::string& check, const std::string& where,
                     double value, double bound, double tol) {
  if (!(value <= bound + tol)) out->push_back({check, where, value, bound});
}
void require_at_least(std::vector<Violation>* out, const std::string& check, const std::string& where,
                      double value, double bound, double tol) {
  if (!(value >= bound - tol)) out->push_back({check, where, value, bound});
}

// The bands at every instant, on the timing the timing stage will fit (the
// cam proxy's): what the safety stage judges after the simulation.
void check_motion_bands(const SynthesisSpec& spec, const LinkageState& s, LinkageEvaluation* ev) {
  const MotionBands b = motion_bands(spec, s);
  ev->motion_band_margin = b.least();
  const double x = b.hip_margin < b.knee_margin ? b.hip_x_deg : b.knee_x_deg;
  require_at_least(&ev->violations, "motion_band", "gait time " + number_text(x) + " deg", ev->motion_band_margin,
                   -spec.cam->band_relaxation, kAngleTol);
}

}  // namespace

std::string describe(const Violation& v) {
  // Messages speak the CLI's units: angles in degrees (the JSON keeps SI).
  static const char* const kAngles[] = {"transmission_angle_min", "transmission_angle_max", "crank_order", "crank_once_round",
                                        "timing_lag_range", "hip_band", "knee_band", "motion_band", "loop_closes"};
  const bool angle = std::find(std::begin(kAngles), std::end(kAngles), v.check) != std::end(kAngles);
  std::ostringstream s;
  if (angle) {
    s << v.check << " at " << v.where << ": " << rad_to_deg(v.value) << " deg (bound " << rad_to_deg(v.bound) << " deg)";
  } else {
    s << v.check << " at " << v.where << ": " << v.value << " (bound " << v.bound << ")";
  }
  return s.str();
}

Outcome linkage_outcome(const LinkageEvaluation& ev) {
  if (ev.feasible()) return Outcome::success();
  const Violation& v = ev.violations.front();
  return Outcome::missed(v.check, v.value, v.bound, "no design meets every condition; closest misses " + describe(v));
}

std::vector<Violation> check_linkage(const SynthesisSpec& spec, const geometry::FourBar& fb) {
  std::vector<Violation> out = check_shape(spec, fb);
  for (Violation& v : check_placement(spec, fb)) out.push_back(std::move(v));
  return out;
}

std::vector<Violation> check_shape(const SynthesisSpec& spec, const geometry::FourBar& fb) {
  std::vector<Violation> out;
  const geometry::GrashofClass g = geometry::grashof_class(fb.crank(), fb.coupler(), fb.rocker(), fb.frame());
  if (g != geometry::GrashofClass::kCrankRocker) {
    out.push_back({std::string("crank_rocker (is ") + geometry::to_string(g) + ")", "linkage",
                   fb.crank(), std::min({fb.coupler(), fb.rocker(), fb.frame()})});
  }
  const std::vector<geometry::CurveSample> curve = geometry::sample_coupler_curve(fb, kBranchCheckSamples);
  const long closed = std::count_if(curve.begin(), curve.end(), [](const auto& s) { return s.valid; });
  if (closed != kBranchCheckSamples) {
    out.push_back({"full_turn_on_branch", "linkage", static_cast<double>(closed), kBranchCheckSamples});
  }
  double mu_lo = 0, mu_hi = 0;
  if (geometry::transmission_range(fb, &mu_lo, &mu_hi)) {
    require_at_least(&out, "transmission_angle_min", "linkage", mu_lo, spec.min_transmission, kAngleTol);
    require_at_most(&out, "transmission_angle_max", "linkage", mu_hi, kPi - spec.min_transmission, kAngleTol);
  }
  return out;
}

std::vector<Violation> check_placement(const SynthesisSpec& spec, const geometry::FourBar& fb) {
  std::vector<Violation> out;
  const char* names[] = {"crank", "coupler", "rocker", "frame", "coupler_point_distance"};
  const double lengths[] = {fb.crank(), fb.coupler(), fb.rocker(), fb.frame(), fb.p[geometry::kPointDistance]};
  for (int k = 0; k < 5; ++k) {
    require_at_most(&out, std::string(names[k]) + "_max_length", "linkage", lengths[k], spec.max_link, kLengthTol);
    require_at_least(&out, std::string(names[k]) + "_min_length", "linkage", lengths[k], spec.min_link, kLengthTol);
  }
  const double px[] = {fb.pivot_x(), fb.rocker_pivot_x()};
  const double py[] = {fb.pivot_y(), fb.rocker_pivot_y()};
  const char* pivot[] = {"crank_pivot", "rocker_pivot"};
  for (int k = 0; k < 2; ++k) {
    require_at_most(&out, "pivot_distance", pivot[k],
                    std::hypot(px[k] - spec.size_center.x, py[k] - spec.size_center.y), spec.max_pivot_radius, kLengthTol);
    const PivotRegion& r = spec.region;
    require_at_least(&out, "pivot_region_x_min", pivot[k], px[k], r.x_min, kLengthTol);
    require_at_most(&out, "pivot_region_x_max", pivot[k], px[k], r.x_max, kLengthTol);
    require_at_least(&out, "pivot_region_y_min", pivot[k], py[k], r.y_min, kLengthTol);
    require_at_most(&out, "pivot_region_y_max", pivot[k], py[k], r.y_max, kLengthTol);
  }
  return out;
}

namespace {

// The proxy's conditions, re-evaluated from the crank angles themselves.
void check_cam_proxy(const CamProxy& proxy, const LinkageState& s, LinkageEvaluation* ev) {
  if (s.cam.cam_direction == 0) {
    ev->violations.push_back({"cam_proxy", "linkage", 0.0, 1.0});
    return;
  }
  const CamProxyFigures f = cam_proxy_figures(proxy, s.theta, s.direction, s.cam);
  ev->cam_proxy = f;
  constexpr double kCurvatureTol = 1e-6;  // relative
  require_at_most(&ev->violations, "cam_pressure_angle", "cam proxy", f.max_pressure_angle, proxy.alpha_max, kAngleTol);
  require_at_most(&ev->violations, "cam_pitch_curvature", "cam proxy", f.max_curvature, max_pitch_curvature(proxy),
                  kCurvatureTol * max_pitch_curvature(proxy));
  require_at_most(&ev->violations, "cam_pivot_distance", "cam proxy", f.pivot_distance, proxy.max_pivot_distance, kLengthTol);
  require_at_most(&ev->violations, "cam_prime_radius", "cam proxy", f.prime_radius, proxy.max_prime_radius, kLengthTol);
  if (std::isfinite(proxy.min_shaft_clearance)) {
    require_at_least(&ev->violations, "cam_shaft_clearance", "cam proxy", f.shaft_clearance, proxy.min_shaft_clearance, kLengthTol);
  }
  // The fit through the crank angles holds to the solver's tolerance.
  constexpr double kInterpolationTol = 1e-6;  // rad
  require_at_most(&ev->violations, "timing_interpolation", "cam proxy", f.interpolation_error, 0.0, kInterpolationTol);
}

// The leg at every crank angle, not only at the targets: never beyond the
// reach the margins allow, never folded past the knee's 179 deg.
void check_reach(const LegConditions& L, const geometry::FourBar& fb, double tolerance, LinkageEvaluation* ev) {
  ev->reach = geometry::coupler_reach(fb, {0.0, 0.0});
  if (!ev->reach.closes) return;  // full_turn_on_branch has said so
  const double full = L.leg.thigh + L.leg.shank;
  ev->reach_margin = full - ev->reach.farthest;
  const std::string where = "crank angle " + number_text(rad_to_deg(ev->reach.farthest_theta)) + " deg";
  require_at_least(&ev->violations, "reach_margin_m", where, ev->reach_margin, full - L.max_reach(), kLengthTol);
  const std::string near = "crank angle " + number_text(rad_to_deg(ev->reach.nearest_theta)) + " deg";
  if (tolerance > 0) {
    const WorstReach w = worst_reach_margin(fb, full, tolerance);
    ev->worst_reach_margin = w.margin;
    require_at_least(&ev->violations, "tolerance_reach_margin_m", "crank angle " + number_text(rad_to_deg(w.theta)) + " deg",
                     w.margin, 0.0, 0.0);
  }
  require_at_least(&ev->violations, "leg_reach_min", near, ev->reach.nearest,
                   std::sqrt(geometry::reach2_at_knee(L.leg, deg_to_rad(179.0))), kLengthTol);
}

}  // namespace

LinkageEvaluation evaluate_linkage(const SynthesisSpec& spec, const LinkageState& s) {
  LinkageEvaluation ev;
  const geometry::FourBar& fb = s.linkage;
  const size_t n = spec.targets.size();
  ev.violations = check_linkage(spec, fb);
  ev.grashof = geometry::grashof_class(fb.crank(), fb.coupler(), fb.rocker(), fb.frame());
  ev.closes_full_turn = std::none_of(ev.violations.begin(), ev.violations.end(),
                                     [](const Violation& v) { return v.check == "full_turn_on_branch"; });
  if (!geometry::transmission_range(fb, &ev.transmission_min, &ev.transmission_max)) {
    ev.transmission_min = ev.transmission_max = std::nan("");
  }

  double wsum = 0, wsq = 0, sq = 0;
  for (size_t i = 0; i < n; ++i) {
    geometry::FourBarPose<double> pose;
    if (!geometry::fourbar_pose(fb.p.data(), fb.branch, s.theta[i], &pose)) {
      ev.violations.push_back({"loop_closes", "target " + std::to_string(i + 1), s.theta[i], 0.0});
      pose.px = pose.py = std::nan("");
    }
    ev.matched.push_back({pose.px, pose.py});
    const double d = std::hypot(pose.px - spec.targets[i].x, pose.py - spec.targets[i].y);
    ev.distance.push_back(d);
    ev.sum_distance += d;
    ev.max_distance = std::max(ev.max_distance, d);
    sq += d * d;
    wsq += spec.weights[i] * d * d;
    wsum += spec.weights[i];
  }
  ev.rms_distance = std::sqrt(sq / static_cast<double>(n));
  ev.mean_square_distance = wsq / wsum;

  // Order: strictly monotone in the crank's sense, less than one turn in all.
  ev.in_order = true;
  for (size_t i = 0; i + 1 < n; ++i) {
    const double step = s.direction * (s.theta[i + 1] - s.theta[i]);
    if (!(step > 0.0)) {
      ev.in_order = false;
      ev.violations.push_back({"crank_order", "targets " + std::to_string(i + 1) + "-" + std::to_string(i + 2), step, 0.0});
    }
  }
  const double span = s.direction * (s.theta[n - 1] - s.theta[0]);
  if (!(span < kTwoPi)) {
    ev.in_order = false;
    ev.violations.push_back({"crank_once_round", "all targets", span, kTwoPi});
  }

  if (spec.closed) {
    const std::vector<double> psi = timing_lag(spec, s);
    ev.lag_range = *std::max_element(psi.begin(), psi.end()) - *std::min_element(psi.begin(), psi.end());
    if (spec.max_lag_range) require_at_most(&ev.violations, "timing_lag_range", "all targets", ev.lag_range, *spec.max_lag_range, kAngleTol);
    if (spec.cam) check_cam_proxy(*spec.cam, s, &ev);
  }

  if (spec.leg) {
    const LegConditions& L = *spec.leg;
    ev.has_leg = true;
    double zsum = 0;
    for (size_t i = 0; i < n; ++i) {
      double hip = std::nan(""), knee = std::nan("");
      const std::string where = "gait sample " + std::to_string(i + 1);
      if (!geometry::leg_inverse(L.leg, ev.matched[i].x, ev.matched[i].y, &hip, &knee)) {
        ++ev.ik_failures;
        ev.violations.push_back({"leg_reach", where, std::hypot(ev.matched[i].x, ev.matched[i].y),
                                 L.leg.thigh + L.leg.shank});
        hip = knee = std::nan("");
      } else {
        const double zh = (hip - L.hip_mean[i]) / L.hip_sd[i];
        const double zk = (knee - L.knee_mean[i]) / L.knee_sd[i];
        zsum += zh * zh + zk * zk;
        if (std::abs(hip - L.hip_mean[i]) > L.hip_sd[i] + kAngleTol ||
            std::abs(knee - L.knee_mean[i]) > L.knee_sd[i] + kAngleTol) {
          ++ev.outside_one_sd;
        }
        const size_t before = ev.violations.size();
        require_at_least(&ev.violations, "hip_band", where, hip, L.hip_lower(i), kAngleTol);
        require_at_most(&ev.violations, "hip_band", where, hip, L.hip_upper(i), kAngleTol);
        require_at_least(&ev.violations, "knee_band", where, knee, L.knee_mean[i] - L.band_sd * L.knee_sd[i], kAngleTol);
        require_at_most(&ev.violations, "knee_band", where, knee, L.knee_mean[i] + L.band_sd * L.knee_sd[i], kAngleTol);
        if (ev.violations.size() != before) ++ev.outside_band;
      }
      ev.hip.push_back(hip);
      ev.knee.push_back(knee);
    }
    ev.joint_z_mean_square = zsum / (2.0 * static_cast<double>(n));
    check_reach(L, fb, spec.reach_tolerance, &ev);
    if (spec.cam && spec.closed && ev.closes_full_turn) check_motion_bands(spec, s, &ev);
  }
  return ev;
}

}  // namespace synth::problems
