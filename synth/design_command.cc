#include "synth/design_command.h"

#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <type_traits>
#include <sstream>

#include "common/input_error.h"
#include "common/read_file.h"
#include "common/read_json.h"
#include "common/number_text.h"
#include "common/units.h"
#include "problems/linkage_evaluation.h"
#include "problems/machine_extent.h"
#include "synth/atomic_file.h"
#include "synth/cam_drawing.h"
#include "synth/interrupt_cleanup.h"
#include "synth/report_figures.h"
#include "synth/report_html.h"

namespace synth {
namespace {

using nlohmann::json;

const std::string kStagingPrefix = ".synth-staging-";

// Staging folders of runs that died without cleaning up (SIGKILL, power
// loss): their process no longer exists.
void remove_stale_staging(const std::string& dir) {
  namespace fs = std::filesystem;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (name.rfind(kStagingPrefix, 0) != 0) continue;
    const std::string pid = name.substr(kStagingPrefix.size());
    if (pid.empty() || pid.find_first_not_of("0123456789") != std::string::npos) continue;
    const long p = std::stol(pid);
    if (p > 0 && (::kill(static_cast<pid_t>(p), 0) == 0 || errno == EPERM)) continue;  // still running
    fs::remove_all(e.path(), ec);
  }
}

json opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }
json opt(const std::optional<int>& v) { return v ? json(*v) : json(nullptr); }

// One typed field of the configuration: read from JSON with the path in
// errors. A whole-number field takes only a whole number in its type's
// range (nlohmann would truncate 20.5 and wrap 1e30 or -1 silently).
template <typename T>
void read(const json& j, const std::string& key, const std::string& where, T* out) {
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    const double v = j.is_number() ? j.get<double>() : std::nan("");
    const bool whole = j.is_number_integer() || (j.is_number_float() && std::isfinite(v) && v == std::floor(v));
    const bool in_range = j.is_number_unsigned() ? j.get<unsigned long long>() <= std::numeric_limits<T>::max()
                          : j.is_number_integer()
                              ? j.get<long long>() >= static_cast<long long>(std::numeric_limits<T>::min()) &&
                                    (j.get<long long>() < 0 ||
                                     static_cast<unsigned long long>(j.get<long long>()) <= std::numeric_limits<T>::max())
                              : v >= static_cast<double>(std::numeric_limits<T>::min()) &&
                                    v < static_cast<double>(std::numeric_limits<T>::max());
    if (!whole || !in_range) {
      throw InputError(where + "." + key, j.dump(),
                       "must be a whole number in [" + std::to_string(std::numeric_limits<T>::min()) + ", " +
                           std::to_string(std::numeric_limits<T>::max()) + "]");
    }
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!j.is_number()) throw InputError(where + "." + key, j.dump(), "must be a number");
  }
  try {
    *out = j.get<T>();
  } catch (const json::exception&) {
    throw InputError(where + "." + key, j.dump(), "has the wrong type");
  }
}
template <typename T>
void read(const json& j, const std::string& key, const std::string& where, std::optional<T>* out) {
  if (j.is_null()) {
    out->reset();
    return;
  }
  T v{};
  read(j, key, where, &v);
  *out = v;
}

struct Field {
  const char* name;
  const char* flag;  // the stage command's option for it ("" if none), as its errors name it
  std::function<json(const DesignConfig&)> get;
  std::function<void(const json&, const std::string&, DesignConfig*)> set;
};

#define SYNTH_FIELD(section, key, member, flag)                                                        \
  Field {                                                                                              \
    key, flag, [](const DesignConfig& c) { return json_of(c.section.member); },                        \
        [](const json& j, const std::string& where, DesignConfig* c) { read(j, key, where, &c->section.member); } \
  }

template <typename T>
json json_of(const T& v) {
  return json(v);
}
json json_of(const std::optional<double>& v) { return opt(v); }
json json_of(const std::optional<int>& v) { return opt(v); }
json json_of(const problems::Objective& v) { return problems::to_string(v); }
json json_of(const problems::Backend& v) { return problems::to_string(v); }

void read(const json& j, const std::string& key, const std::string& where, problems::Objective* out) {
  if (j == "distance") {
    *out = problems::Objective::kDistance;
  } else if (j == "joints") {
    *out = problems::Objective::kJoints;
  } else if (j == "sum") {
    *out = problems::Objective::kSum;
  } else {
    throw InputError(where + "." + key, j.dump(), "must be \"distance\", \"sum\" or \"joints\"");
  }
}
void read(const json& j, const std::string& key, const std::string& where, problems::Backend* out) {
  if (j == "ceres") {
    *out = problems::Backend::kCeres;
  } else if (j == "ipopt") {
    *out = problems::Backend::kIpopt;
  } else {
    throw InputError(where + "." + key, j.dump(), "must be \"ceres\" or \"ipopt\"");
  }
}

const std::vector<std::pair<std::string, std::vector<Field>>>& sections() {
  static const std::vector<std::pair<std::string, std::vector<Field>>> s = {
      {"linkage",
       {SYNTH_FIELD(linkage, "height_m", height_m, "--height"), SYNTH_FIELD(linkage, "thigh_m", thigh_m, "--thigh"),
        SYNTH_FIELD(linkage, "shank_m", shank_m, "--shank"), SYNTH_FIELD(linkage, "gait_file", gait_file, "--gait"),
        SYNTH_FIELD(linkage, "seed", seed, "--seed"), SYNTH_FIELD(linkage, "starts", starts, "--starts"), SYNTH_FIELD(linkage, "refine", refine, "--refine"),
        SYNTH_FIELD(linkage, "min_transmission_deg", min_transmission_deg, "--min-transmission"), SYNTH_FIELD(linkage, "band_sd", band_sd, "--band-sd"),
        SYNTH_FIELD(linkage, "knee_margin_deg", knee_margin_deg, "--knee-margin"), SYNTH_FIELD(linkage, "pivot_region", pivot_region, "--pivot-region"),
        SYNTH_FIELD(linkage, "max_lag_range_deg", max_lag_range_deg, "--max-lag-range"),
        SYNTH_FIELD(linkage, "max_size_m", max_size_m, "--max-size"), SYNTH_FIELD(linkage, "objective", objective, "--objective"),
        SYNTH_FIELD(linkage, "backend", backend, "--backend"), SYNTH_FIELD(linkage, "cam_aware", cam_aware, ""),
        SYNTH_FIELD(linkage, "cam_harmonics", cam_harmonics, "")}},
      {"timing",
       {SYNTH_FIELD(timing, "crank_angles", crank_angles, "--crank-angles"), SYNTH_FIELD(timing, "degree", degree, "--degree"),
        SYNTH_FIELD(timing, "degree_range", degree_range, "--degree-range"), SYNTH_FIELD(timing, "follower_degree", follower_degree, "--follower-degree"),
        SYNTH_FIELD(timing, "follower_degree_range", follower_degree_range, "--follower-degree-range"), SYNTH_FIELD(timing, "continuity", continuity, "--continuity"),
        SYNTH_FIELD(timing, "basis", basis, "--basis"), SYNTH_FIELD(timing, "p0_slope", p0_slope, "--p0-slope"),
        SYNTH_FIELD(timing, "pin_start_weight", pin_start_weight, "--pin-start-weight")}},
      {"cam",
       {SYNTH_FIELD(cam, "alpha_max_deg", alpha_max_deg, "--alpha-max"),
        SYNTH_FIELD(cam, "max_pivot_distance_m", max_pivot_distance_m, "--max-pivot-distance"),
        SYNTH_FIELD(cam, "max_base_radius_m", max_base_radius_m, ""), SYNTH_FIELD(cam, "direction", direction, "--direction"),
        SYNTH_FIELD(cam, "follower_length_m", follower_length_m, "--follower-length"), SYNTH_FIELD(cam, "roller_ratio", roller_ratio, "--roller-ratio"),
        SYNTH_FIELD(cam, "objective", objective, "--objective"), SYNTH_FIELD(cam, "profile", profile, "--profile"),
        SYNTH_FIELD(cam, "allow_undercut", allow_undercut, "--allow-undercut"), SYNTH_FIELD(cam, "shaft_radius_m", shaft_radius_m, "--shaft-radius"),
        SYNTH_FIELD(cam, "min_shaft_clearance_m", min_shaft_clearance_m, ""),
        SYNTH_FIELD(cam, "samples", samples, "--samples"), SYNTH_FIELD(cam, "cross_check", cross_check, "--no-cross-check")}}};
  return s;
}

#undef SYNTH_FIELD

}  // namespace

DesignConfig::DesignConfig() {
  // The machine as a whole: the linkage is designed for a cam at the
  // dissertation's limit and no larger than its built one (alpha_max 50
  // deg, pivot distance 0.291 m, base radius 0.086 m, follower 0.2 m,
  // roller 0.2 L), the timing fitted as the proxy assumes, the smallest J.
  linkage.cam_aware = true;
  linkage.objective = problems::Objective::kSum;
  timing.crank_angles = "design";
  timing.basis = "fourier";
  cam.alpha_max_deg = 50.0;
  cam.max_pivot_distance_m = 0.291;
  cam.max_base_radius_m = 0.086;
  cam.direction = "either";
}

json config_to_json(const DesignConfig& c) {
  json j = json::object();
  for (const auto& [section, fields] : sections()) {
    for (const Field& f : fields) j[section][f.name] = f.get(c);
  }
  return j;
}

void apply_config_json(const json& j, const std::string& origin, DesignConfig* c) {
  if (!j.is_object()) throw InputError(origin, "", "the configuration must be a JSON object");
  for (const auto& item : j.items()) {
    const std::string section = item.key();
    const json& value = item.value();
    const auto s = std::find_if(sections().begin(), sections().end(), [&](const auto& x) { return x.first == section; });
    if (s == sections().end()) throw InputError(origin + ": " + section, "", "unknown section (linkage, timing, cam)");
    if (!value.is_object()) throw InputError(origin + ": " + section, "", "must be an object");
    for (const auto& entry : value.items()) {
      const std::string key = entry.key();
      const json& v = entry.value();
      const auto f = std::find_if(s->second.begin(), s->second.end(), [&](const Field& x) { return key == x.name; });
      if (f == s->second.end()) throw InputError(origin + ": " + section + "." + key, "", "unknown option");
      f->set(v, origin + ": " + section, c);
      c->origin[section + "." + key] = origin;
    }
  }
}

void apply_config_setting(const std::string& setting, DesignConfig* c, const std::string& origin) {
  const size_t eq = setting.find('='), dot = setting.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq) {
    throw InputError("--set", setting, "expected section.key=value, e.g. cam.alpha_max_deg=55");
  }
  const std::string section = setting.substr(0, dot), key = setting.substr(dot + 1, eq - dot - 1);
  const std::string text = setting.substr(eq + 1);
  json value;
  try {
    value = json::parse(text);
  } catch (const json::exception&) {
    value = text;  // a bare word: a string
  }
  apply_config_json(json{{section, {{key, value}}}}, origin, c);
}

InputError named_by_origin(const InputError& e, const std::string& section, const DesignConfig& c) {
  for (const auto& [name, fields] : sections()) {
    for (const Field& f : fields) {
      const std::string key = name + "." + f.name;
      // The stage's library names the key, its command the flag.
      const bool own = name == section && (e.field() == f.name || (*f.flag != '\0' && e.field() == f.flag));
      if (!own && e.field() != key) continue;
      const auto o = c.origin.find(key);
      std::string label = key;
      if (o != c.origin.end()) label = o->second != "--set" && o->second.rfind("--", 0) == 0 ? o->second : o->second + ": " + key;
      return InputError(label, e.value(), e.why());
    }
  }
  return e;
}

InputError named_as_flag(const InputError& e, const std::string& section) {
  for (const auto& [name, fields] : sections()) {
    if (name != section) continue;
    for (const Field& f : fields) {
      if (*f.flag != '\0' && e.field() == f.name) return InputError(f.flag, e.value(), e.why());
    }
  }
  return e;
}

namespace {

// The cam the linkage is designed for, from the cam section; the timing
// stage must fit what the proxy assumes (the linkage's own crank angles,
// the Fourier fit of cam_harmonics harmonics).
problems::CamProxy cam_proxy_of(const DesignConfig& c) {
  const std::string why = " when linkage.cam_aware is true";
  if (!c.cam.alpha_max_deg) {
    throw InputError("cam.alpha_max_deg", "null", "must be given" + why + " (the linkage is designed for one limit)");
  }
  if (!(*c.cam.alpha_max_deg > 0 && *c.cam.alpha_max_deg < 90)) {
    throw InputError("cam.alpha_max_deg", number_text(*c.cam.alpha_max_deg), "must be in (0, 90) deg");
  }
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
  p.max_pivot_distance = c.cam.max_pivot_distance_m;
  if (c.cam.max_base_radius_m) p.max_prime_radius = *c.cam.max_base_radius_m + c.cam.roller_ratio * c.cam.follower_length_m;
  if (c.cam.min_shaft_clearance_m) p.min_shaft_clearance = *c.cam.min_shaft_clearance_m;
  p.shaft_radius = c.cam.shaft_radius_m;
  return p;
}

}  // namespace

namespace {

// A failed check: recorded, then the stage's InfeasibleError.
struct CheckList {
  std::vector<DesignCheck>* checks;
  void require(const std::string& stage, const std::string& check, double value, double bound, bool pass) {
    checks->push_back({stage, check, value, bound, pass});
    if (!pass) {
      std::ostringstream s;
      s << "stage " << stage << ": check " << check << " failed: " << value << " (bound " << bound << ")";
      throw InfeasibleError(s.str());
    }
  }
};

// Each stage's own infeasibility is reported with the stage's name, and
// its bad input by where the value came from.
template <typename Body>
auto in_stage(const char* name, const DesignConfig& config, Body&& body) {
  try {
    return body();
  } catch (const InfeasibleError& e) {
    throw InfeasibleError(std::string("stage ") + name + ": " + e.what());
  } catch (const InputError& e) {
    throw named_by_origin(e, name, config);
  }
}

void check_linkage_stage(const LinkageStage& linkage, CheckList* c) {
  const problems::LinkageEvaluation& ev = linkage.result.evaluation;
  c->require("linkage", "ik_failures", ev.ik_failures, 0, ev.ik_failures == 0);
  c->require("linkage", "outside_band", ev.outside_band, 0, ev.outside_band == 0);
}

// The cam stage; with direction "either", both directions and the cam
// with the shorter pivot distance (the first if only one exists).
CamStage smaller_cam(const CamCommandOptions& o, const problems::TimingDocument& timing, std::ostream& err) {
  if (o.direction != "either") return cam_stage(o, timing, "timing stage", err);
  std::optional<CamStage> best;
  std::string why;
  for (const char* d : {"cw", "ccw"}) {
    CamCommandOptions one = o;
    one.direction = d;
    try {
      CamStage c = cam_stage(one, timing, "timing stage", err);
      if (!best || c.design.pivot_distance < best->design.pivot_distance) best = std::move(c);
    } catch (const InfeasibleError& e) {
      why += std::string(why.empty() ? "" : "; ") + d + ": " + e.what();
    }
  }
  if (!best) throw InfeasibleError(why);
  return *best;
}

// Timing, follower profile and gears; then the cam and the simulation, each checked.
// With `machine_cam`, its cam, which this timing's follower profile must be.
constexpr double kSameProfileDeg = 1e-9;
void run_timing_and_cam(const DesignConfig& config, TimingCommandOptions timing_options, CamCommandOptions cam_options,
                        std::ostream& err, DesignRun* run, CheckList* c, const CamStage* machine_cam = nullptr) {
  const LinkageStage& linkage = run->linkage;
  if (linkage.spec.cam) {
    timing_options.degree = linkage.spec.cam->interpolation->harmonics;
    cam_options.direction = linkage.result.design.cam.cam_direction > 0 ? "ccw" : "cw";
  }
  run->timing = in_stage("timing", config, [&] { return timing_stage(timing_options, timing_source(linkage), "linkage stage", err); });
  run->timing.doc["source_linkage"] = linkage_record(linkage.doc);
  const TimingStage& timing = run->timing;
  c->require("timing", "seam_residual", timing.timing.fit.seam_residual, 1e-9, timing.timing.fit.seam_residual <= 1e-9);
  c->require("timing", "ik_failures", timing.timing.joints.ik_failures, 0, timing.timing.joints.ik_failures == 0);
  if (machine_cam) {
    double diff = 0;
    run->cam = in_stage("cam", config, [&] { return cam_stage_with(cam_options, timing.handoff, *machine_cam, &diff); });
    c->require("cam", "profile_difference_deg", diff, kSameProfileDeg, diff <= kSameProfileDeg);
  } else {
    run->cam = in_stage("cam", config, [&] { return smaller_cam(cam_options, timing.handoff, err); });
  }
  const problems::CamDesign& d = run->cam.design;
  const problems::CamSimulation& sim = run->cam.simulation;
  const double alpha = run->cam.spec.alpha_max;
  c->require("cam", "max_pressure_angle_deg", rad_to_deg(d.max_pressure_angle), rad_to_deg(alpha) + 0.01,
             d.max_pressure_angle <= alpha + deg_to_rad(0.01));
  c->require("cam", "undercut", d.undercut ? 1 : 0, 0, config.cam.allow_undercut || !d.undercut);
  c->require("cam", "base_radius_m", d.base_radius, 0, d.positive_base);
  c->require("cam", "pivot_distance_m", d.pivot_distance, config.cam.max_pivot_distance_m,
             d.pivot_distance <= config.cam.max_pivot_distance_m);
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
  try {
    judge_design(c, &run, quiet);
  } catch (const InfeasibleError& e) {
    m << "gets no machine at alpha_max " << number_text(alpha_deg) << " deg: " << e.what();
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
json machine_json(const problems::MachineLayout& m, const problems::MachineExtent& e, const problems::CamSimulation& sim) {
  json gears = json::array();
  for (const problems::GearPitch& g : m.gears) {
    gears.push_back({{"gear", g.name}, {"from_pivot_m", g.from_pivot}, {"pitch_radius_m", g.pitch_radius}});
  }
  return {{"footprint_m", {{"x_min", e.x_min}, {"x_max", e.x_max}, {"y_min", e.y_min}, {"y_max", e.y_max}}},
          {"width_m", e.width()},
          {"height_m", e.height()},
          {"cam_max_radius_m", e.cam_max_radius},
          {"cam_swept_radius_m", e.cam_swept_radius},
          {"shaft_clearance_m", sim.shaft_clearance_m},
          {"gears", gears}};
}

// The cam-aware search ranks its designs; the exact stages judge them in
// that order, and the first that passes every check is the design.
constexpr size_t kMaxJudgedDesigns = 4;
constexpr double kMaxCamBound = 10.0;  // m: no trainer's cam is larger

}  // namespace

void validate_design_config(const DesignConfig& config) {
  in_stage("linkage", config, [&] {
    std::string description;
    linkage_spec(config.linkage, &description);
    if (config.linkage.cam_aware) cam_proxy_of(config);
  });
  in_stage("timing", config, [&] { timing_fit_options(config.timing); });
  in_stage("cam", config, [&] {
    CamCommandOptions cam = config.cam;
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

LinkageCommandOptions design_linkage_options(const DesignConfig& config) {
  LinkageCommandOptions linkage_options = config.linkage;
  if (config.linkage.cam_aware) {
    linkage_options.cam = in_stage("linkage", config, [&] { return cam_proxy_of(config); });
    if (!linkage_options.cam_harmonics) linkage_options.cam_harmonics = config.timing.degree;
  }
  return linkage_options;
}

json checks_json(const std::vector<DesignCheck>& checks) {
  json cj = json::array();
  for (const DesignCheck& c : checks) {
    cj.push_back({{"stage", c.stage}, {"check", c.check}, {"value", c.value}, {"bound", c.bound}, {"pass", c.pass}});
  }
  return cj;
}

void judge_design(const DesignConfig& config, DesignRun* run, std::ostream& err, const CamStage* machine_cam) {
  CheckList checks{&run->checks};
  run->checks.clear();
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
  const LinkageCommandOptions linkage_options = design_linkage_options(config);
  run.linkage = in_stage("linkage", config, [&] { return linkage_stage(linkage_options, err); });
  const problems::SearchResult& result = run.linkage.result;
  if (!result.found) {
    if (run.linkage.spec.cam) throw InfeasibleError(cam_unreached(config, run.linkage));
    const problems::LinkageEvaluation& ev = result.evaluation;
    const std::string first = ev.violations.empty() ? "no design found" : problems::describe(ev.violations.front());
    throw InfeasibleError("stage linkage: no design meets every condition; closest misses " + first);
  }
  const size_t judged = std::max<size_t>(1, std::min(kMaxJudgedDesigns, result.ranked.size()));
  for (size_t k = 0;; ++k) {
    try {
      judge_design(config, &run, err);
      return run;
    } catch (const InfeasibleError& e) {
      if (k + 1 >= judged) throw;
      if (!config.linkage.quiet) err << "  design " << k + 1 << " of the linkage search: " << e.what() << "; judging the next\n";
      select_ranked_design(&run.linkage, k + 1);
    }
  }
}

std::vector<std::pair<std::string, std::string>> shortcut_settings(const DesignShortcuts& s) {
  std::vector<std::pair<std::string, std::string>> out;
  const auto length = [&out](const char* flag, const char* key, const std::optional<double>& v) {
    if (!v) return;
    if (!std::isfinite(*v)) throw InputError(flag, number_text(*v), "must be a finite number");
    out.emplace_back(flag, std::string(key) + "=" + json(*v).dump());
  };
  length("--height", "linkage.height_m", s.height);
  length("--thigh", "linkage.thigh_m", s.thigh);
  length("--shank", "linkage.shank_m", s.shank);
  if (!s.gait.empty()) out.emplace_back("--gait", "linkage.gait_file=" + json(s.gait).dump());
  return out;
}

void load_design_config(const std::string& config_file, const std::vector<std::string>& settings, DesignConfig* c,
                        const std::vector<std::pair<std::string, std::string>>& shortcuts) {
  if (!config_file.empty()) {
    apply_config_json(read_json_file(config_file, "--config"), config_file, c);
  }
  for (const auto& [flag, setting] : shortcuts) apply_config_setting(setting, c, flag);
  for (const std::string& s : settings) apply_config_setting(s, c);
}

int run_design(const DesignCommandOptions& o, std::ostream& out, std::ostream& err) {
  DesignConfig config;
  load_design_config(o.config_file, o.settings, &config, o.shortcuts);
  if (o.print_config) {
    out << config_to_json(config).dump(1) << "\n";
    return 0;
  }
  if (o.output_dir.empty()) throw InputError("-o", "", "needs a directory");
  // A killed run's staging folder goes whatever this run's outcome (exit 3 too).
  if (std::filesystem::is_directory(o.output_dir)) remove_stale_staging(o.output_dir);
  config.linkage.quiet = config.timing.quiet = config.cam.quiet = o.quiet;
  const DesignRun run = run_pipeline(config, err);
  const LinkageStage& linkage = run.linkage;
  const TimingStage& timing = run.timing;
  const CamStage& cam = run.cam;
  const std::vector<DesignCheck>& checks = run.checks;
  const problems::LinkageEvaluation& ev = linkage.result.evaluation;
  const problems::CamDesign& d = cam.design;
  const problems::CamSimulation& sim = cam.simulation;
  const int outside = sim.right.outside_band + sim.left.outside_band;

  json doc;
  doc["synth_version"] = SYNTH_VERSION;
  doc["config"] = config_to_json(config);
  doc["input"] = {{"description", linkage.description}, {"config_file", o.config_file}, {"settings", o.settings}};
  doc["linkage"] = linkage.doc;
  doc["timing"] = timing.doc;
  doc["cam"] = cam.doc;
  doc["checks"] = checks_json(checks);
  problems::MachineExtent extent;
  if (!problems::machine_extent(cam.machine, kMachineSamples, &extent)) {
    throw InfeasibleError("machine: the linkage does not close over the turn");
  }
  doc["machine"] = machine_json(cam.machine, extent, sim);
  doc["passed"] = true;
  // All or nothing: every file is written into a private staging folder
  // inside DIR and moved into place only when all of them are complete, so
  // an interrupted or failed run leaves no half-written design in DIR.
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(o.output_dir, ec);
  if (ec) throw InputError("-o", o.output_dir, "cannot create the directory: " + ec.message());
  remove_stale_staging(o.output_dir);
  const fs::path staging = fs::path(o.output_dir) / (kStagingPrefix + std::to_string(static_cast<long>(::getpid())));
  // An interrupt (SIGINT, SIGTERM, SIGHUP) removes the staging folder (the
  // guard is there before the folder is), and, once the files are being
  // moved into place, the moved ones too: a design is in DIR whole or not
  // at all.
  const RemoveOnInterrupt staging_guard(staging.string(), true);
  fs::create_directories(staging, ec);
  if (ec) throw InputError("-o", staging.string(), "cannot create the staging directory: " + ec.message());
  const char* files[] = {"design.json", "cam.dxf", "report.html"};
  const std::string text = doc.dump(1) + "\n";
  try {
    std::vector<std::unique_ptr<RemoveOnInterrupt>> guards;
    for (const char* f : files) guards.push_back(std::make_unique<RemoveOnInterrupt>((staging / f).string(), false));
    write_file_atomically((staging / files[0]).string(), text);
    write_cam_dxf((staging / files[1]).string(), d);
    write_file_atomically((staging / files[2]).string(), report_html(doc, report_figures(linkage, timing, cam, extent)));
    for (const char* f : files) {
      if (fs::is_directory(fs::path(o.output_dir) / f)) {
        throw InputError("-o", (fs::path(o.output_dir) / f).string(), "is a directory: cannot write the design there");
      }
    }
    for (const char* f : files) guards.push_back(std::make_unique<RemoveOnInterrupt>((fs::path(o.output_dir) / f).string(), false));
    for (const char* f : files) fs::rename(staging / f, fs::path(o.output_dir) / f);
    guards.clear();
  } catch (...) {
    fs::remove_all(staging, ec);
    throw;
  }
  fs::remove_all(staging, ec);
  if (o.json_stdout) {
    out << text;
    return 0;
  }
  const geometry::FourBar& fb = linkage.result.design.linkage;
  out << std::fixed << std::setprecision(4);
  out << "design: every check passed (" << checks.size() << " checks); written to " << o.output_dir << "/ (design.json, report.html, cam.dxf)\n";
  out << "  linkage: J " << ev.sum_distance << " m, crank " << fb.crank() << " m, transmission "
      << std::setprecision(1) << rad_to_deg(ev.transmission_min) << "-" << rad_to_deg(ev.transmission_max)
      << " deg, timing lag range " << rad_to_deg(ev.lag_range) << " deg\n";
  out << std::setprecision(2) << "  timing: degree " << timing.timing.degree << ", hip F " << timing.timing.joints.hip_F_deg2
      << ", knee F " << timing.timing.joints.knee_F_deg2 << " deg^2; follower amplitude "
      << timing.follower.fit.amplitude_deg << " deg\n";
  out << std::setprecision(4) << "  cam (" << (cam.spec.cam_direction > 0 ? "ccw" : "cw") << ", alpha_max " << std::setprecision(1)
      << rad_to_deg(cam.spec.alpha_max) << (config.cam.alpha_max_deg ? " deg" : " deg, auto") << std::setprecision(4)
      << "): pivot distance " << d.pivot_distance << " m, prime radius " << d.prime_radius << " m, base radius "
      << d.base_radius << " m\n";
  out << "  simulation: crank error " << std::scientific << std::setprecision(2) << sim.max_crank_error_deg << std::fixed
      << " deg, phase " << sim.phase_shift_percent << " %, outside +-1 SD " << outside << ", shaft clearance "
      << std::setprecision(4) << sim.shaft_clearance_m << " m\n";
  const json& m = doc["machine"];
  out << std::setprecision(3) << "  machine (one leg): footprint " << m["width_m"].get<double>() << " x "
      << m["height_m"].get<double>() << " m, cam largest radius " << m["cam_max_radius_m"].get<double>()
      << " m, swept about the crank pivot within " << m["cam_swept_radius_m"].get<double>() << " m\n";
  return 0;
}

}  // namespace synth
