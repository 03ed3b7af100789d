#include "synth/report/report_figures.h"

#include <algorithm>
#include <cmath>

#include "common/units.h"
#include "geometry/cam.h"
#include "geometry/cam_region.h"
#include "geometry/fourbar.h"
#include "geometry/leg.h"
#include "synth/report/machine_figure.h"

namespace synth {
namespace {

using nlohmann::json;

json xy(double x, double y) { return {{"x", x}, {"y", y}}; }
json xy_or_null(double x, double y) { return std::isfinite(x) && std::isfinite(y) ? xy(x, y) : json(nullptr); }

constexpr int kCurveSamples = 720;

}  // namespace

json machine_drawing(const LinkageStage& L, const CamStage& C, const problems::MachineExtent& E, int count) {
  const geometry::FourBar& fb = L.result.design.linkage;
  const problems::LegConditions& leg = *L.spec.leg;
  // Both legs and linkages through one cycle, cranks from the simulated cam.
  const std::vector<double>& crank = C.simulation.crank_deg;  // right, at steps over one cycle
  const size_t steps = crank.size() - 1;
  json frames = json::array();
  std::vector<geometry::Point2> leg_points{{0.0, 0.0}};  // the hip
  for (int fr = 0; fr < count; ++fr) {
    json frame;
    for (int side = 0; side < 2; ++side) {
      const size_t k = animation_step(fr, side, steps, count);
      geometry::FourBarPose<double> pose;
      if (!geometry::fourbar_pose(fb.p.data(), fb.branch, deg_to_rad(crank[k]), &pose)) continue;
      double hip = 0, knee = 0;
      json legs = json::array();
      if (geometry::leg_inverse(leg.leg, pose.px, pose.py, &hip, &knee)) {
        const double kx = leg.leg.thigh * std::sin(hip), ky = -leg.leg.thigh * std::cos(hip);
        legs = {xy(0, 0), xy(kx, ky), xy(pose.px, pose.py)};
        leg_points.push_back({kx, ky});
      }
      frame[side ? "left" : "right"] = {
          {"linkage",
           {xy(fb.pivot_x(), fb.pivot_y()), xy(pose.bx, pose.by), xy(pose.cx, pose.cy), xy(fb.rocker_pivot_x(), fb.rocker_pivot_y())}},
          {"coupler", {xy(pose.bx, pose.by), xy(pose.px, pose.py), xy(pose.cx, pose.cy)}},
          {"leg", legs}};
    }
    frames.push_back(frame);
  }
  json curve = json::array();
  for (const geometry::CurveSample& s : geometry::sample_coupler_curve(fb, kCurveSamples)) {
    if (s.valid) curve.push_back(xy(s.x, s.y));
  }
  return {{"coupler_curve", curve},
          {"animation", {{"frames", frames}, {"cycle_percent_per_frame", 100.0 / count}}},
          // The whole machine to scale, frame by frame with the animation.
          {"machine", machine_figure(C.machine, C.simulation, E, leg_points, count)}};
}

json report_figures(const LinkageStage& L, const TimingStage& T, const CamStage& C, const problems::MachineExtent& E) {
  json f;
  const geometry::FourBar& fb = L.result.design.linkage;
  const problems::SynthesisSpec& spec = L.spec;
  // Path: targets, coupler curve, matched points, the points the cam makes at the gait times.
  json targets = json::array(), curve = json::array(), matched = json::array(), timed = json::array();
  for (const geometry::Point2& q : spec.targets) targets.push_back(xy(q.x, q.y));
  for (const geometry::CurveSample& s : geometry::sample_coupler_curve(fb, kCurveSamples)) {
    if (s.valid) curve.push_back(xy(s.x, s.y));
  }
  for (const geometry::Point2& p : L.result.evaluation.matched) matched.push_back(xy(p.x, p.y));
  for (const geometry::Point2& p : C.simulation.right.ankle) timed.push_back(xy_or_null(p.x, p.y));
  f["path"] = {{"targets", targets}, {"coupler_curve", curve}, {"matched", matched}, {"cam_timed", timed}};
  // Joints against the norm, both legs by gait phase (the left at time j is at gait sample j + N/2).
  const problems::LegConditions& leg = *spec.leg;
  const size_t n = spec.targets.size();
  json phase = json::array(), hip_mean = json::array(), hip_sd = json::array(), knee_mean = json::array(),
       knee_sd = json::array(), hip_r = json::array(), knee_r = json::array(), hip_l = json::array(), knee_l = json::array();
  for (size_t g = 0; g <= n; ++g) {
    const size_t k = g % n, left = (k + n - n / 2) % n;
    phase.push_back(100.0 * static_cast<double>(g) / static_cast<double>(n));
    hip_mean.push_back(rad_to_deg(leg.hip_mean[k]));
    hip_sd.push_back(rad_to_deg(leg.hip_sd[k]));
    knee_mean.push_back(rad_to_deg(leg.knee_mean[k]));
    knee_sd.push_back(rad_to_deg(leg.knee_sd[k]));
    hip_r.push_back(C.simulation.right.hip_deg[k]);
    knee_r.push_back(C.simulation.right.knee_deg[k]);
    hip_l.push_back(C.simulation.left.hip_deg[left]);
    knee_l.push_back(C.simulation.left.knee_deg[left]);
  }
  f["joints"] = {{"percent", phase}, {"hip_mean", hip_mean}, {"hip_sd", hip_sd}, {"knee_mean", knee_mean},
                 {"knee_sd", knee_sd}, {"hip_right", hip_r}, {"knee_right", knee_r}, {"hip_left", hip_l},
                 {"knee_left", knee_l}};
  // Timing function: samples and the fit, densely.
  json ts = json::array(), tf = json::array();
  for (size_t i = 0; i < T.map.x_deg.size(); ++i) ts.push_back(xy(T.map.x_deg[i], T.map.crank_out_deg[i]));
  for (int k = 0; k <= 360; ++k) tf.push_back(xy(k, T.timing.fit.function(k)));
  f["timing"] = {{"samples", ts}, {"fit", tf}};
  // Follower: discrete samples, the refit and the profile the cam is built on.
  json fs = json::array(), refit = json::array(), built = json::array();
  for (const problems::FollowerSample& s : T.follower.samples) fs.push_back(xy(s.cam_deg, s.value_deg));
  for (int k = 0; k <= 360; ++k) {
    refit.push_back(xy(k, T.follower.fit.fit.function(k)));
    built.push_back(xy(k, C.spec.follower(k)));
  }
  f["follower"] = {{"samples", fs}, {"refit", refit}, {"cam_profile", built}};
  // Region (physical frame), shown within a window around the chosen centre.
  const problems::CamDesign& d = C.design;
  const double Lf = C.spec.follower_length;
  const double window = std::max(3.0 * d.pivot_distance, 2.0 * Lf);
  auto inside = [&](double x, double y) { return std::abs(x) <= window && std::abs(y) <= window; };
  json poly = json::array(), rise = json::array(), ret = json::array();
  // The region is unbounded; for the page it is recomputed, exactly, within the window.
  const geometry::PermissibleRegion shown = geometry::permissible_region(
      1.0, d.sigma_design, C.spec.alpha_max, problems::follower_states(C.spec.follower, C.spec.samples), window / Lf,
      {1.0, 0.0});
  for (const geometry::Point2& p : shown.polygon) {
    const geometry::Point2 q = problems::to_physical({p.x * Lf, p.y * Lf}, C.spec.crank_direction);
    poly.push_back(xy(q.x, q.y));
  }
  if (!poly.empty()) poly.push_back(poly.front());
  for (const geometry::Point2& p : d.rise_envelope) {
    const geometry::Point2 q = problems::to_physical(p, C.spec.crank_direction);
    if (inside(q.x, q.y)) rise.push_back(xy(q.x, q.y));
  }
  for (const geometry::Point2& p : d.return_envelope) {
    const geometry::Point2 q = problems::to_physical(p, C.spec.crank_direction);
    if (inside(q.x, q.y)) ret.push_back(xy(q.x, q.y));
  }
  json arc = json::array();  // the roller centre's arc
  for (int k = 0; k <= 90; ++k) {
    const double a = -C.spec.crank_direction * 2.0 * d.half_amplitude * k / 90.0;
    arc.push_back(xy(Lf * std::cos(a), Lf * std::sin(a)));
  }
  f["region"] = {{"polygon", poly}, {"rise", rise}, {"return", ret}, {"center", xy(d.center.x, d.center.y)},
                 {"pivot", xy(0, 0)}, {"roller_arc", arc}, {"window", window}};
  // Cam: profile, pitch curve, base circle, and the pressure angle and curvature against cam angle.
  json profile = json::array(), pitch = json::array(), base = json::array(), alpha = json::array(), rho = json::array();
  for (const geometry::Point2& p : d.profile) profile.push_back(xy(p.x, p.y));
  for (const geometry::Point2& p : d.pitch_curve) pitch.push_back(xy(p.x, p.y));
  if (!profile.empty()) profile.push_back(profile.front());
  if (!pitch.empty()) pitch.push_back(pitch.front());
  for (int k = 0; k <= 180; ++k) {
    const double a = kTwoPi * k / 180;
    base.push_back(xy(std::max(0.0, d.base_radius) * std::cos(a), std::max(0.0, d.base_radius) * std::sin(a)));
  }
  const geometry::CamSetup cam{Lf, d.roller_radius, d.sigma_design, d.center_design};
  for (int k = 0; k <= 360; ++k) {
    const geometry::FollowerState s = problems::follower_state(C.spec.follower, deg_to_rad(k));
    alpha.push_back(xy(k, rad_to_deg(geometry::pressure_angle(cam, s))));
    // JSON has no infinity: a straight piece (|rho| of 1e9 m or more) is written 0.
    const double r = geometry::pitch_radius(cam, s);
    rho.push_back(xy(k, std::abs(r) < 1e9 ? r : 0.0));
  }
  f["cam"] = {{"profile", profile}, {"pitch", pitch}, {"base", base}, {"pressure_deg", alpha},
              {"pitch_radius_m", rho}, {"alpha_max_deg", rad_to_deg(C.spec.alpha_max)}, {"roller_m", d.roller_radius},
              {"prime_m", d.prime_radius}};
  const json drawing = machine_drawing(L, C, E, kAnimationFrames);
  f["animation"] = drawing["animation"];
  f["machine"] = drawing["machine"];
  return f;
}

}  // namespace synth
