#include "trainer/pipeline.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <ostream>
#include <sstream>

#include "common/input_error.h"
#include "common/number_text.h"
#include "common/units.h"
#include "problems/linkage/linkage_evaluation.h"
#include "problems/machine/machine_extent.h"
#include "problems/timing/gear_train.h"
#include "problems/linkage/path_synthesis_search.h"
#include "trainer/design_config.h"

namespace synth {

using nlohmann::json;

namespace {

// The cam the linkage is designed for, from the cam section; the timing
// stage must fit what the proxy assumes (the linkage's own crank angles,
// the Fourier fit of cam_harmonics harmonics).
problems::CamProxy cam_proxy_of(const DesignConfig& c) {
  const std::string why = " when linkage.cam_aware is true";
  if (!c.cam.alpha_max_deg) {
    throw InputError("cam.alpha_max_deg", "null", "must be given" + why + " (the linkage is designed for one limit)");
  }
  problems::require_alpha_max("cam.alpha_max_deg", *c.cam.alpha_max_deg);
  if (c.timing.crank_angles != "design") {
    throw InputError("timing.crank_angles", c.timing.crank_angles,
                     "must be \"design\"" + why + ": the cam is designed for the linkage's own crank angles");
  }
  if (c.timing.basis != "fourier") {
    throw InputError("timing.basis", c.timing.basis, "must be \"fourier\"" + why + ": the proxy is the timing's Fourier fit");
  }
  if (c.timing.degree && c.linkage.cam_harmonics && *c.timing.degree != *c.linkage.cam_harmonics) {
    throw InputError("timing.degree", number_text(*c.timing.degree),
                     "must be null or linkage.cam_harmonics (" + number_text(*c.linkage.cam_harmonics) + ")" + why);
  }
  problems::CamProxy p;
  p.alpha_max = deg_to_rad(*c.cam.alpha_max_deg);
  if (c.cam.direction == "cw") {
    p.cam_direction = -1;
  } else if (c.cam.direction == "ccw") {
    p.cam_direction = 1;
  } else if (c.cam.direction == "either") {
    p.cam_direction = 0;
  } else {
    throw InputError("cam.direction", c.cam.direction, "must be cw, ccw or either");
  }
  p.follower_length = c.cam.follower_length_m;
  p.roller_ratio = c.cam.roller_ratio;
  p.undercut_margin_ratio = c.cam.min_pitch_radius_ratio - 1.0;
  p.max_pivot_distance = c.cam.max_pivot_distance_m;
  if (c.cam.max_base_radius_m) p.max_prime_radius = *c.cam.max_base_radius_m + c.cam.roller_ratio * c.cam.follower_length_m;
  if (c.cam.min_shaft_clearance_m) p.min_shaft_clearance = *c.cam.min_shaft_clearance_m;
  p.shaft_radius = c.cam.shaft_radius_m;
  return p;
}

// The run's checks in order, up to the first missed (recorded): that one,
// or a stage that had no result, is the run's outcome; nothing after it is
// checked.
struct CheckList {
  DesignRun* run;
  bool ok() const { return run->outcome.solved(); }
  void require(const std::string& stage, const std::string& check, double value, double bound, bool pass,
               bool enforced = true) {
    if (!ok()) return;
    run->checks.push_back({stage, check, value, bound, pass, enforced});
    if (!pass && enforced) {
      std::ostringstream s;
      s << "stage " << stage << ": check " << check << " failed: " << value << " (bound " << bound << ")";
      run->outcome = Outcome::missed(check, value, bound, s.str());
    }
  }
  // Whether the run goes on: a stage with no result makes its outcome,
  // named by the stage, the run's.
  bool stage(const char* name, const Outcome& o) {
    if (ok() && !o.solved()) run->outcome = o.within(std::string("stage ") + name);
    return ok();
  }
};

// The whole-tooth train as the machine holds it: each mesh at its
// standard centre distance, the planet on the centre the cam turns about
// (the simulation's), the timing ratio exact, no undercut teeth, no tips
// touching.
void check_gears(const CamStage& cam, CheckList* c) {
  const problems::GearTrain& t = cam.machine.gears;
  const problems::GearTrainFit f = problems::gear_train_fit(t, problems::cam_gear_option(cam.spec), cam.machine.cam_centre);
  c->require("gears", "module_mm", 1e3 * t.module, 1e3 * t.module, problems::is_iso54_module(t.module));
  c->require("gears", "mesh_error_m", f.mesh_error, 1e-9, f.mesh_error <= 1e-9);
  c->require("gears", "planet_offset_m", f.planet_offset, 1e-6, f.planet_offset <= 1e-6);
  c->require("gears", "ratio_error", f.ratio_error, 0, f.ratio_error == 0);
  c->require("gears", "min_teeth", f.min_teeth, problems::kMinGearTeeth, f.min_teeth >= problems::kMinGearTeeth);
  if (std::isfinite(f.tip_clearance)) c->require("gears", "tip_clearance_m", f.tip_clearance, 0, f.tip_clearance > 0);
}

void check_linkage_stage(const LinkageStage& linkage, CheckList* c) {
  const problems::LinkageEvaluation& ev = linkage.result.evaluation;
  c->require("linkage", "ik_failures", ev.ik_failures, 0, ev.ik_failures == 0);
  c->require("linkage", "outside_band", ev.outside_band, 0, ev.outside_band == 0);
}

// The cam stage; with direction "either", both directions and the cam
// with the shorter pivot distance (the first if only one exists).
CamStage smaller_cam(const CamStageOptions& o, const problems::TimingDocument& timing, std::ostream& err) {
  if (o.direction != "either") return cam_stage(o, timing, "timing stage", err);
  std::optional<CamStage> best;
  std::string why;
  Status status = Status::kSolverFailure;  // infeasible unless no direction had an answer either way
  for (const char* d : {"cw", "ccw"}) {
    CamStageOptions one = o;
    one.direction = d;
    CamStage c = cam_stage(one, timing, "timing stage", err);
    if (!c.outcome.solved()) {
      why += std::string(why.empty() ? "" : "; ") + d + ": " + c.outcome.reason;
      if (c.outcome.status == Status::kInfeasible) status = Status::kInfeasible;
    } else if (!best || c.design.pivot_distance < best->design.pivot_distance) {
      best = std::move(c);
    }
  }
  if (best) return *best;
  CamStage none;
  none.outcome = status == Status::kInfeasible ? Outcome::infeasible(why) : Outcome::solver_failure(why);
  return none;
}

// The leg at every instant of the motion and within tolerance, and where
// the hip may sit (gait paths only).
void run_safety(const DesignConfig& config, DesignRun* run, CheckList* c) {
  const problems::SynthesisSpec& spec = run->linkage.spec;
  if (!c->ok() || !spec.leg) return;
  const problems::LegConditions& leg = *spec.leg;
  run->safety = safety_stage(config.tolerance, leg, spec.targets, run->linkage.result.design, run->timing.handoff);
  const SafetyStage& s = run->safety;
  constexpr double kLengthTol = 1e-9, kAngleTolDeg = 1e-7;
  const double full = leg.leg.thigh + leg.leg.shank;
  const double margin = full - leg.max_reach();
  c->require("safety", "reach_margin_m", s.motion.reach_margin, margin, s.motion.reach_margin >= margin - kLengthTol);
  const double knee_deg = rad_to_deg(s.motion.knee_min), knee_margin = rad_to_deg(leg.knee_min);
  c->require("safety", "knee_margin_deg", knee_deg, knee_margin, knee_deg >= knee_margin - kAngleTolDeg);
  const double band = rad_to_deg(s.motion.bands.least());
  c->require("safety", "band_margin_deg", band, 0.0, band >= -kAngleTolDeg && s.motion.bands.out_of_reach == 0);
  const double mu = rad_to_deg(s.motion.transmission_min), mu_min = rad_to_deg(spec.min_transmission);
  c->require("safety", "transmission_angle_min_deg", mu, mu_min, mu >= mu_min - kAngleTolDeg);
  c->require("safety", "tolerance_reach_margin_m", s.tolerance.worst_reach_margin, 0.0,
             s.tolerance.worst_reach_margin > 0.0, config.tolerance.enforce);
  const double box = config.tolerance.hip_box_m;
  c->require("safety", "hip_window_m", s.window.box_half_width, box, s.window.contains_design && s.window.box_half_width >= box);
}

// The machine as a drive: the torques and powers, the pins, the cam's closure (gait paths only).
void run_dynamics(const DesignConfig& config, DesignRun* run, CheckList* c) {
  const problems::SynthesisSpec& spec = run->linkage.spec;
  if (!c->ok() || !spec.leg) return;
  const DynamicsOptions& o = config.dynamics;
  try {
    run->dynamics = dynamics_stage(o, config.linkage.height_m, run->timing.handoff,
                                   run->cam.spec, run->cam.design, run->cam.machine);
  } catch (const InfeasibleError& e) {
    c->stage("dynamics", Outcome::infeasible(e.what()));
    return;
  }
  for (const DynamicsCheck& k : dynamics_checks(o, run->dynamics)) c->require("dynamics", k.check, k.value, k.bound, k.pass);
}

// Timing, follower profile and gears; then the cam and the simulation, each checked.
// With `machine_cam`, its cam, which this timing's follower profile must be.
constexpr double kSameProfileDeg = 1e-9;
void run_timing_and_cam(const DesignConfig& config, TimingStageOptions timing_options, CamStageOptions cam_options,
                        std::ostream& err, DesignRun* run, CheckList* c, const CamStage* machine_cam = nullptr) {
  const LinkageStage& linkage = run->linkage;
  if (linkage.spec.cam) {
    timing_options.degree = linkage.spec.cam->interpolation->harmonics;
    cam_options.direction = linkage.result.design.cam.cam_direction > 0 ? "ccw" : "cw";
  }
  if (!c->ok()) return;
  run->timing = named_by_origin_in("timing", config, [&] { return timing_stage(timing_options, timing_source(linkage, "linkage stage"), "linkage stage", err); });
  if (!c->stage("timing", run->timing.outcome)) return;
  run->timing.doc["source_linkage"] = linkage_record(linkage.doc);
  const TimingStage& timing = run->timing;
  c->require("timing", "seam_residual", timing.timing.fit.seam_residual, 1e-9, timing.timing.fit.seam_residual <= 1e-9);
  c->require("timing", "ik_failures", timing.timing.joints.ik_failures, 0, timing.timing.joints.ik_failures == 0);
  if (!c->ok()) return;
  if (machine_cam) {
    double diff = 0;
    run->cam = named_by_origin_in("cam", config, [&] { return cam_stage_with(cam_options, timing.handoff, *machine_cam, &diff); });
    if (!c->stage("cam", run->cam.outcome)) return;
    c->require("cam", "profile_difference_deg", diff, kSameProfileDeg, diff <= kSameProfileDeg);
  } else {
    run->cam = named_by_origin_in("cam", config, [&] { return smaller_cam(cam_options, timing.handoff, err); });
    if (!c->stage("cam", run->cam.outcome)) return;
  }
  const problems::CamDesign& d = run->cam.design;
  const problems::CamSimulation& sim = run->cam.simulation;
  const double alpha = run->cam.spec.alpha_max;
  c->require("cam", "max_pressure_angle_deg", rad_to_deg(d.max_pressure_angle), rad_to_deg(alpha) + 0.01,
             d.max_pressure_angle <= alpha + deg_to_rad(0.01));
  c->require("cam", "undercut", d.undercut ? 1 : 0, 0, config.cam.allow_undercut || !d.undercut);
  if (!config.cam.allow_undercut) {
    // The design keeps the ratio on 10x its samples; 1e-6 is the solve's tolerance.
    const double ratio = d.min_convex_pitch_rho / d.roller_radius, k = config.cam.min_pitch_radius_ratio;
    c->require("cam", "min_pitch_radius_ratio", ratio, k, ratio >= k * (1 - 1e-6));
  }
  c->require("cam", "base_radius_m", d.base_radius, 0, d.positive_base);
  c->require("cam", "pivot_distance_m", d.pivot_distance, config.cam.max_pivot_distance_m,
             d.pivot_distance <= config.cam.max_pivot_distance_m);
  check_gears(run->cam, c);
  if (config.cam.max_base_radius_m) {
    c->require("cam", "base_radius_max_m", d.base_radius, *config.cam.max_base_radius_m,
               d.base_radius <= *config.cam.max_base_radius_m);
  }
  if (config.cam.min_shaft_clearance_m) {
    c->require("simulation", "shaft_clearance_m", sim.shaft_clearance_m, *config.cam.min_shaft_clearance_m,
               sim.shaft_clearance_m >= *config.cam.min_shaft_clearance_m);
  }
  c->require("simulation", "max_crank_error_deg", sim.max_crank_error_deg, 0.05, sim.max_crank_error_deg <= 0.05);
  if (config.cam.profile == "timing") {
    c->require("simulation", "max_timing_error_deg", sim.max_timing_error_deg, 0.05, sim.max_timing_error_deg <= 0.05);
  }
  const int outside = sim.right.outside_band + sim.left.outside_band;
  c->require("simulation", "outside_band", outside, 2 * sim.linkage_outside_band, outside <= 2 * sim.linkage_outside_band);
  c->require("simulation", "phase_shift_percent", sim.phase_shift_percent, 50.0,
             std::abs(sim.phase_shift_percent - 50.0) <= 1.0);
  run_safety(config, run, c);
  run_dynamics(config, run, c);
}

// The nearest linkage of a cam-aware search that missed, judged by the
// exact stages: its timing, the smallest cam the cam stage builds for it at
// the walk's alpha_max (rounded up to 0.01 deg) with no size bound, and
// every other check.
constexpr double kUnboundedPivotM = 10.0;
std::string judged_reach(const DesignConfig& config, const LinkageStage& linkage,
                         const problems::SearchResult::CamReach& reach) {
  DesignConfig c = config;
  const double alpha_deg = std::ceil(rad_to_deg(reach.alpha_max) * 100.0 - 1e-6) / 100.0;
  c.cam.alpha_max_deg = alpha_deg;
  c.cam.max_pivot_distance_m = kUnboundedPivotM;
  c.cam.max_base_radius_m.reset();
  c.cam.min_shaft_clearance_m.reset();
  DesignRun run;
  run.linkage = linkage;
  select_design(&run.linkage, reach.design);
  std::ostringstream m, quiet;
  m << "judged by the exact stages, that linkage (J " << number_text(run.linkage.result.evaluation.sum_distance)
    << " m) ";
  judge_design(c, &run, quiet);
  if (!run.outcome.solved()) {
    m << "gets no machine at alpha_max " << number_text(alpha_deg) << " deg: " << run.outcome.reason;
    return m.str();
  }
  const problems::CamDesign& d = run.cam.design;
  m << "makes a machine that passes every check at alpha_max " << number_text(alpha_deg) << " deg with a cam of pivot distance "
    << number_text(d.pivot_distance) << " m and base radius " << number_text(d.base_radius) << " m";
  if (config.cam.min_shaft_clearance_m) m << ", shaft clearance " << number_text(run.cam.simulation.shaft_clearance_m) << " m";
  m << ": the least the search reached; raise cam.alpha_max_deg, cam.max_pivot_distance_m, cam.max_base_radius_m";
  if (config.cam.min_shaft_clearance_m) m << " or lower cam.min_shaft_clearance_m";
  m << " to these, or run synth tradeoff over such bounds";
  return m.str();
}

// Why no cam-aware linkage was found, with the nearest the search came.
std::string cam_unreached(const DesignConfig& config, const LinkageStage& linkage) {
  const problems::CamProxy& want = *linkage.spec.cam;
  const problems::SearchResult::CamReach& reach = linkage.result.cam_reach;
  std::ostringstream m;
  m << "stage linkage: no linkage of the search meets its cam's conditions (alpha_max " << number_text(rad_to_deg(want.alpha_max))
    << " deg, pivot distance <= " << number_text(want.max_pivot_distance) << " m";
  if (std::isfinite(want.max_prime_radius)) m << ", prime radius <= " << number_text(want.max_prime_radius) << " m";
  m << ")";
  if (reach.any) {
    m << "; its cam model came nearest at alpha_max " << number_text(rad_to_deg(reach.alpha_max)) << " deg with pivot distance <= "
      << number_text(reach.max_pivot_distance) << " m";
    if (std::isfinite(reach.max_prime_radius)) m << " and prime radius <= " << number_text(reach.max_prime_radius) << " m";
    m << "; " << judged_reach(config, linkage, reach);
  } else {
    m << "; no walk from the search's designs met any cam condition (no search design met every other "
         "condition, or no permissible region exists below 89 deg for their timing)";
  }
  return m.str();
}

constexpr int kMachineSamples = 3600;  // crank angles and gait times for the footprint

// The room one leg's mechanism takes, with the cam's size next to it.
json machine_json(const problems::MachineExtent& e, const problems::CamSimulation& sim) {
  return {{"footprint_m", {{"x_min", e.x_min}, {"x_max", e.x_max}, {"y_min", e.y_min}, {"y_max", e.y_max}}},
          {"width_m", e.width()},
          {"height_m", e.height()},
          {"cam_max_radius_m", e.cam_max_radius},
          {"cam_swept_radius_m", e.cam_swept_radius},
          {"shaft_clearance_m", sim.shaft_clearance_m}};
}

// The cam-aware search ranks its designs; the exact stages judge them in
// that order, and the first that passes every check is the design.
constexpr size_t kMaxJudgedDesigns = 4;
constexpr double kMaxCamBound = 10.0;  // m: no trainer's cam is larger

}  // namespace

void validate_design_config(const DesignConfig& config) {
  named_by_origin_in("linkage", config, [&] {
    std::string description;
    linkage_spec(config.linkage, &description);
    if (config.linkage.cam_aware) cam_proxy_of(config);
  });
  named_by_origin_in("timing", config, [&] { timing_fit_options(config.timing); });
  named_by_origin_in("tolerance", config, [&] { validate_tolerance_options(config.tolerance); });
  named_by_origin_in("dynamics", config, [&] { validate_dynamics_options(config.dynamics); });
  named_by_origin_in("cam", config, [&] {
    CamStageOptions cam = config.cam;
    if (cam.direction == "either") cam.direction = "ccw";  // both are tried; each is a valid direction
    cam_options_spec(cam);
    const auto length = [&](const char* key, const std::optional<double>& v, double lo) {
      if (v && !(*v >= lo && *v <= kMaxCamBound)) {
        throw InputError(std::string("cam.") + key, number_text(*v),
                         std::string("must be null or a length in ") + (lo > 0 ? "(0" : "[0") + ", " + number_text(kMaxCamBound) + "] m");
      }
    };
    length("max_base_radius_m", config.cam.max_base_radius_m, std::numeric_limits<double>::min());
    length("min_shaft_clearance_m", config.cam.min_shaft_clearance_m, 0.0);
  });
}

LinkageStageOptions design_linkage_options(const DesignConfig& config) {
  LinkageStageOptions linkage_options = config.linkage;
  if (config.linkage.cam_aware) {
    named_by_origin_in("linkage", config, [&] { linkage_options.cam = cam_proxy_of(config); });
    if (!linkage_options.cam_harmonics) linkage_options.cam_harmonics = config.timing.degree;
  }
  if (config.tolerance.enforce) linkage_options.reach_tolerance_m = config.tolerance.length_m;
  return linkage_options;
}

std::optional<LinkageProblem> linkage_problem(const DesignConfig& config) {
  try {
    LinkageProblem p;
    p.options = design_linkage_options(config);
    p.spec = linkage_spec(p.options, &p.description);
    return p;
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

bool polish_sum_for(const DesignConfig& config, const problems::SynthesisSpec& spec, int rounds, double min_gain,
                    problems::LinkageState* design, std::string* status) {
  if (config.linkage.objective != problems::Objective::kSum) return false;
  const solvers::Backend backend = spec.cam ? solvers::Backend::kIpopt : config.linkage.backend;
  return problems::polish_sum_of_distances(spec, backend, rounds, min_gain, design, status);
}

json checks_json(const std::vector<DesignCheck>& checks) {
  json cj = json::array();
  for (const DesignCheck& c : checks) {
    cj.push_back({{"stage", c.stage}, {"check", c.check}, {"value", c.value}, {"bound", c.bound}, {"pass", c.pass},
                  {"enforced", c.enforced}});
  }
  return cj;
}

void judge_design(const DesignConfig& config, DesignRun* run, std::ostream& err, const CamStage* machine_cam) {
  run->outcome = Outcome::success();
  run->checks.clear();
  CheckList checks{run};
  check_linkage_stage(run->linkage, &checks);
  run_timing_and_cam(config, config.timing, config.cam, err, run, &checks, machine_cam);
}

DesignRun run_pipeline_from_linkage(const DesignConfig& config, LinkageStage linkage, std::ostream& err) {
  DesignRun run;
  run.linkage = std::move(linkage);
  judge_design(config, &run, err);
  return run;
}

DesignRun run_pipeline(const DesignConfig& config, std::ostream& err) {
  validate_design_config(config);
  DesignRun run;
  // 1. Linkage (designed for its cam when linkage.cam_aware).
  const LinkageStageOptions linkage_options = design_linkage_options(config);
  run.linkage = named_by_origin_in("linkage", config, [&] { return linkage_stage(linkage_options, err); });
  const problems::SearchResult& result = run.linkage.result;
  if (!run.linkage.outcome.solved()) {
    const bool cam_missed = run.linkage.spec.cam && run.linkage.searched();
    run.outcome = cam_missed ? Outcome::infeasible(cam_unreached(config, run.linkage)) : run.linkage.outcome.within("stage linkage");
    return run;
  }
  const size_t judged = std::max<size_t>(1, std::min(kMaxJudgedDesigns, result.ranked.size()));
  for (size_t k = 0;; ++k) {
    judge_design(config, &run, err);
    if (run.outcome.solved() || k + 1 >= judged) return run;
    if (!config.linkage.quiet) err << "  design " << k + 1 << " of the linkage search: " << run.outcome.reason << "; judging the next\n";
    select_ranked_design(&run.linkage, k + 1);
  }
}

Outcome design_extent(const CamStage& cam, problems::MachineExtent* extent) {
  if (!problems::machine_extent(cam.machine, kMachineSamples, extent)) {
    return Outcome::infeasible("machine: the linkage does not close over the turn");
  }
  return Outcome::success();
}

json design_document(const DesignConfig& config, const DesignRun& run, const problems::MachineExtent& extent,
                     const std::string& config_file, const std::vector<std::string>& settings) {
  json doc;
  doc["synth_version"] = SYNTH_VERSION;
  doc["config"] = config_to_json(config);
  doc["input"] = {{"description", run.linkage.description}, {"config_file", config_file}, {"settings", settings}};
  doc["linkage"] = run.linkage.doc;
  doc["timing"] = run.timing.doc;
  doc["cam"] = run.cam.doc;
  if (!run.safety.doc.is_null()) doc["safety"] = run.safety.doc;
  if (!run.dynamics.doc.is_null()) doc["dynamics"] = run.dynamics.doc;
  doc["checks"] = checks_json(run.checks);
  doc["machine"] = machine_json(extent, run.cam.simulation);
  doc["passed"] = true;
  return doc;
}

}  // namespace synth
