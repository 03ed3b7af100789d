#include "trainer/safety_stage.h"

#include <cmath>

#include "common/input_error.h"
#include "common/number_text.h"
#include "common/units.h"

namespace synth {

using nlohmann::json;

namespace {

constexpr int kCurvePoints = 720;  // the reach figure's instants (every 0.5 deg of gait time)
constexpr int kMaxMachines = 1000000;

json side_json(const problems::WindowSide& s) {
  return {{"extent_m", s.extent}, {"bound", s.bound}, {"x_deg", s.x_deg}};
}

json motion_json(const problems::MotionSafety& m) {
  json curve_x = json::array(), curve_m = json::array();
  const size_t every = std::max<size_t>(1, m.bands.x_deg.size() / kCurvePoints);
  for (size_t k = 0; k < m.bands.x_deg.size(); k += every) {
    curve_x.push_back(m.bands.x_deg[k]);
    curve_m.push_back(m.reach_margin_at[k]);
  }
  return {{"reach_margin_m", m.reach_margin},
          {"farthest_crank_deg", rad_to_deg(m.reach.farthest_theta)},
          {"nearest_reach_m", m.reach.nearest},
          {"grid_bound_m", m.reach.grid_bound},
          {"knee_min_deg", rad_to_deg(m.knee_min)},
          {"hip_band_margin_deg", rad_to_deg(m.bands.hip_margin)},
          {"hip_band_x_deg", m.bands.hip_x_deg},
          {"knee_band_margin_deg", rad_to_deg(m.bands.knee_margin)},
          {"knee_band_x_deg", m.bands.knee_x_deg},
          {"instants", m.bands.instants},
          {"instants_out_of_reach", m.bands.out_of_reach},
          {"instants_outside_band", m.bands.instants_outside},
          {"transmission_min_deg", rad_to_deg(m.transmission_min)},
          {"transmission_max_deg", rad_to_deg(m.transmission_max)},
          {"reach_margin_curve", {{"x_deg", curve_x}, {"margin_m", curve_m}}}};
}

json tolerance_json(const ToleranceOptions& o, const problems::ToleranceResult& t) {
  json sens = json::array();
  for (const problems::DimensionSensitivity& s : t.sensitivity) {
    sens.push_back({{"dimension", s.name}, {"ankle_m_per_m", s.ankle}, {"reach_margin_m_per_m", s.reach_margin}});
  }
  return {{"length_m", o.length_m},
          {"machines", t.machines},
          {"seed", o.seed},
          {"sensitivity", sens},
          {"nominal",
           {{"reach_margin_m", t.reach_margin},
            {"max_path_error_m", t.max_path_error},
            {"hip_band_margin_deg", rad_to_deg(t.hip_band_margin)},
            {"knee_band_margin_deg", rad_to_deg(t.knee_band_margin)}}},
          {"linearized_worst",
           {{"reach_margin_m", t.worst_reach_margin},
            {"reach_crank_deg", rad_to_deg(t.worst_reach_theta)},
            {"max_path_error_m", t.worst_path_error},
            {"hip_band_margin_deg", rad_to_deg(t.worst_hip_band_margin)},
            {"knee_band_margin_deg", rad_to_deg(t.worst_knee_band_margin)}}},
          {"monte_carlo",
           {{"overreaching", t.overreaching},
            {"min_reach_margin_m", t.mc_min_reach_margin},
            {"p05_reach_margin_m", t.mc_p05_reach_margin},
            {"max_path_error_m", t.mc_max_path_error},
            {"p95_path_error_m", t.mc_p95_path_error},
            {"min_hip_band_margin_deg", rad_to_deg(t.mc_min_hip_band_margin)},
            {"min_knee_band_margin_deg", rad_to_deg(t.mc_min_knee_band_margin)}}}};
}

json window_json(const problems::HipWindow& w) {
  json boundary = json::array();
  for (size_t k = 0; k < w.rays.size(); ++k) {
    boundary.push_back({w.rays[k].extent * std::cos(w.ray_angle[k]), w.rays[k].extent * std::sin(w.ray_angle[k])});
  }
  return {{"contains_design", w.contains_design},
          {"slack_at_design_m", w.slack_at_design},
          {"forward", side_json(w.forward)},
          {"back", side_json(w.back)},
          {"up", side_json(w.up)},
          {"down", side_json(w.down)},
          {"box_half_width_m", w.box_half_width},
          {"boundary_m", boundary}};
}

}  // namespace

void validate_tolerance_options(const ToleranceOptions& o) {
  if (!(o.length_m >= 0 && o.length_m <= 0.01)) {
    throw InputError("length_m", number_text(o.length_m), "must be a length in [0, 0.01] m");
  }
  if (o.machines < 0 || o.machines > kMaxMachines) {
    throw InputError("machines", std::to_string(o.machines), "must be in [0, " + std::to_string(kMaxMachines) + "]");
  }
  if (!(o.hip_box_m >= 0 && o.hip_box_m <= 0.25)) {
    throw InputError("hip_box_m", number_text(o.hip_box_m), "must be a length in [0, 0.25] m");
  }
}

SafetyStage safety_stage(const ToleranceOptions& o, const problems::LegConditions& leg,
                         const std::vector<geometry::Point2>& targets, const problems::LinkageState& design,
                         const problems::TimingDocument& timing) {
  SafetyStage s;
  s.motion = problems::motion_safety(leg, design.linkage, timing);
  problems::ToleranceOptions t;
  t.length = o.length_m;
  t.machines = o.machines;
  t.seed = o.seed;
  s.tolerance = problems::linkage_tolerance(leg, targets, design, t);
  s.window = problems::hip_window(s.motion.annuli);
  s.doc = {{"motion", motion_json(s.motion)}, {"tolerance", tolerance_json(o, s.tolerance)}, {"hip_window", window_json(s.window)}};
  return s;
}

}  // namespace synth
