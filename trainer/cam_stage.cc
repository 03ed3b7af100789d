#include "trainer/cam_stage.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <ostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/number_text.h"
#include "common/option_range.h"
#include "common/units.h"
#include "problems/cam/cam_alpha_choice.h"
#include "problems/cam/cam_design.h"
#include "problems/cam/cam_json.h"
#include "problems/cam/cam_simulation.h"
#include "problems/machine/machine_layout.h"
#include "problems/timing/gear_train.h"

namespace synth {
namespace {

using nlohmann::json;

// Search range of alpha_max auto.
const double kAlphaStep = deg_to_rad(0.1);
const double kAlphaCeiling = deg_to_rad(80.0);

problems::CamObjective objective_of(const std::string& s) {
  if (s == "prime-radius") return problems::CamObjective::kPrimeRadius;
  if (s == "pivot-distance") return problems::CamObjective::kPivotDistance;
  throw InputError("objective", s, "must be prime-radius or pivot-distance");
}

// Cam angles sampled: the fine check uses ten times as many, and the exact
// region's size and time grow with them.
constexpr int kMinCamSamples = 36, kMaxCamSamples = 36000;

// The stage's cam simulated with the timing's linkage and the mechanism
// laid out; infeasible (no simulation in the document) at a dead end.
void simulate(const CamStageOptions& o, const problems::TimingDocument& t, CamStage* stage) {
  stage->outcome = outcome_of([&] {
    stage->simulation = problems::simulate_cam(t, stage->spec, stage->design, o.shaft_radius_m);
    stage->machine = problems::machine_layout(t, stage->spec, stage->design, o.shaft_radius_m, 1e-3 * o.gear_module_mm,
                                              "gear_module_mm");
  });
  if (stage->outcome.solved()) {
    stage->doc["simulation"] = problems::simulation_to_json(stage->simulation);
    stage->doc["gear_train"] = problems::gear_train_to_json(stage->machine.gears);
  }
}

}  // namespace

int cam_direction_sign(const std::string& d) {
  if (d == "cw") return -1;
  if (d == "ccw") return 1;
  throw InputError("direction", d, "must be cw or ccw");
}

problems::CamProfile::Source cam_profile_source(const std::string& s) {
  if (s == "timing") return problems::CamProfile::Source::kTiming;
  if (s == "refit") return problems::CamProfile::Source::kRefit;
  throw InputError("profile", s, "must be timing or refit");
}

problems::CamSpec cam_geometry_spec(const std::string& objective, double follower_length, double roller_ratio,
                                    bool allow_undercut, double min_pitch_radius_ratio, int samples) {
  problems::CamSpec spec;
  spec.objective = objective_of(objective);
  // L and the roller within physical sizes (the roller ratio's own bound [0, 1) is the design's).
  require_in_range("follower_length_m", follower_length, 1e-3, 10.0, "m");
  require_in_range("roller_ratio", roller_ratio, 0.0, 1.0, "");
  spec.follower_length = follower_length;
  spec.roller_ratio = roller_ratio;
  spec.allow_undercut = allow_undercut;
  // Above 1: at 1 the profile comes to a point where the pitch curve is sharpest.
  require_above_up_to("min_pitch_radius_ratio", min_pitch_radius_ratio, 1.0, kMaxPitchRadiusRatio, "");
  spec.undercut_margin_ratio = min_pitch_radius_ratio - 1.0;
  if (samples < kMinCamSamples || samples > kMaxCamSamples) {
    throw InputError("samples", std::to_string(samples),
                     "must be in [" + std::to_string(kMinCamSamples) + ", " + std::to_string(kMaxCamSamples) + "]");
  }
  spec.samples = samples;
  return spec;
}

problems::CamSpec cam_options_spec(const CamStageOptions& o) {
  const int direction = cam_direction_sign(o.direction);
  problems::CamSpec spec = cam_geometry_spec(o.objective, o.follower_length_m, o.roller_ratio, o.allow_undercut,
                                             o.min_pitch_radius_ratio, o.samples);
  spec.cam_direction = direction;
  spec.cross_check = o.cross_check;
  require_in_range("shaft_radius_m", o.shaft_radius_m, 0.0, 10.0, "m");
  if (o.alpha_max_deg) problems::require_alpha_max("alpha_max_deg", *o.alpha_max_deg);
  require_in_range("max_pivot_distance_m", o.max_pivot_distance_m, 1e-3, 100.0, "m");
  problems::require_iso54_module("gear_module_mm", o.gear_module_mm);
  cam_profile_source(o.profile);
  return spec;
}

CamStage cam_stage(const CamStageOptions& o, const problems::TimingDocument& t, const std::string& origin, std::ostream& err) {
  CamStage stage;
  problems::CamSpec& spec = stage.spec;
  spec = cam_options_spec(o);
  spec.follower = problems::cam_profile(t, cam_profile_source(o.profile));
  spec.crank_direction = t.direction;
  // The design (rather than the search) decides when the request is infeasible.
  auto smallest = [&] { return problems::smallest_alpha_within(spec, o.max_pivot_distance_m, kAlphaCeiling, kAlphaStep); };
  problems::AlphaChoice choice;
  if (o.alpha_max_deg) {
    spec.alpha_max = deg_to_rad(*o.alpha_max_deg);
  } else {
    if (!o.quiet) err << "synth cam: " << origin << ": choosing alpha_max for a cam within " << o.max_pivot_distance_m << " m\n";
    choice = smallest();
    if (!choice.outcome.solved()) {
      stage.outcome = choice.outcome;
      return stage;
    }
    spec.alpha_max = choice.alpha;
  }
  if (!o.quiet) err << "synth cam: " << origin << ", alpha_max " << rad_to_deg(spec.alpha_max) << " deg, " << o.direction << "\n";
  stage.design = problems::design_cam(spec);
  if (stage.design.feasible()) {
    const problems::CamSpec free_spec = spec;
    const problems::CamDesign free = stage.design;
    stage.design = problems::cam_on_gears(free_spec, free, 1e-3 * o.gear_module_mm, o.max_pivot_distance_m, &spec);
    if (!o.quiet && spec.pivot_distance > 0) {
      err << "synth cam: " << origin << ": sun and planet in direct mesh (module " << o.gear_module_mm
          << " mm): the cam solved again at " << spec.pivot_distance << " m (free: " << free.pivot_distance << " m)\n";
    }
  }
  const problems::CamDesign& d = stage.design;
  if (!d.feasible()) {
    stage.outcome = d.outcome;
    return stage;
  }
  if (d.pivot_distance > o.max_pivot_distance_m) {
    std::ostringstream m;
    m << "the cam's pivot distance " << d.pivot_distance << " m at alpha_max " << rad_to_deg(spec.alpha_max)
      << " deg exceeds the bound " << o.max_pivot_distance_m << " m on the pivot distance";
    const problems::AlphaChoice fix = smallest();
    if (fix.outcome.solved()) {
      m << "; the smallest alpha_max within it is " << rad_to_deg(fix.alpha) << " deg (what alpha_max auto chooses)";
    } else {
      m << "; " << fix.outcome.reason;
    }
    stage.outcome = Outcome::missed("pivot_distance_m", d.pivot_distance, o.max_pivot_distance_m, m.str());
    return stage;
  }
  json& doc = stage.doc;
  doc["synth_version"] = SYNTH_VERSION;
  doc["input"] = {{"timing_file", o.timing_file},
                  {"alpha_max_deg", o.alpha_max_deg ? json(*o.alpha_max_deg) : json("auto")},
                  {"max_pivot_distance_m", o.max_pivot_distance_m},
                  {"direction", o.direction},
                  {"follower_length_m", o.follower_length_m}, {"roller_ratio", o.roller_ratio},
                  {"objective", o.objective}, {"profile", o.profile}, {"allow_undercut", o.allow_undercut},
                  {"min_pitch_radius_ratio", o.min_pitch_radius_ratio},
                  {"shaft_radius_m", o.shaft_radius_m}, {"gear_module_mm", o.gear_module_mm}, {"samples", o.samples}};
  doc["cam"] = problems::cam_to_json(spec, d);
  doc["alpha_choice"] = {{"mode", o.alpha_max_deg ? "given" : "auto"},
                         {"alpha_max_deg", rad_to_deg(spec.alpha_max)},
                         {"step_deg", rad_to_deg(kAlphaStep)},
                         {"ceiling_deg", rad_to_deg(kAlphaCeiling)},
                         {"cams_designed", choice.designs}};
  doc["region"] = problems::region_to_json(spec, d);
  simulate(o, t, &stage);
  return stage;
}

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

CamStage cam_stage_with(const CamStageOptions& o, const problems::TimingDocument& t, const CamStage& cam,
                        double* profile_difference_deg) {
  CamStage stage = cam;
  const problems::CamProfile follower = problems::cam_profile(t, cam_profile_source(o.profile));
  double diff = t.direction == cam.spec.crank_direction ? 0.0 : kInfinity;
  for (int k = 0; k < 3600; ++k) diff = std::max(diff, std::abs(follower(0.1 * k) - cam.spec.follower(0.1 * k)));
  *profile_difference_deg = diff;
  simulate(o, t, &stage);
  return stage;
}


}  // namespace synth
