#include "synth/cam_command.h"

#include "synth/design_command.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/option_range.h"
#include "common/number_text.h"
#include "common/read_file.h"
#include "common/read_json.h"
#include "common/units.h"
#include "problems/cam_alpha_choice.h"
#include "problems/cam_design.h"
#include "problems/cam_json.h"
#include "problems/cam_simulation.h"
#include "problems/timing_json.h"
#include "synth/atomic_file.h"
#include "synth/cam_drawing.h"
#include "synth/json_csv.h"
#include "synth/pressure_report.h"
#include "synth/number_list.h"

namespace synth {
namespace {

using nlohmann::json;

// Search range of --alpha-max auto.
const double kAlphaStep = deg_to_rad(0.1);
const double kAlphaCeiling = deg_to_rad(80.0);

json load_timing_json(const std::string& path) {
  if (path.empty()) throw InputError("--timing", "", "required: a JSON file written by synth timing");
  return read_json_file(path, "--timing");
}

problems::TimingDocument load_timing(const std::string& path) {
  return problems::timing_document_from_json(load_timing_json(path), path);
}

int direction_sign(const std::string& d) {
  if (d == "cw") return -1;
  if (d == "ccw") return 1;
  throw InputError("--direction", d, "must be cw or ccw");
}

problems::CamObjective objective_of(const std::string& s) {
  if (s == "prime-radius") return problems::CamObjective::kPrimeRadius;
  if (s == "pivot-distance") return problems::CamObjective::kPivotDistance;
  throw InputError("--objective", s, "must be prime-radius or pivot-distance");
}

problems::CamProfile::Source profile_source(const std::string& s) {
  if (s == "timing") return problems::CamProfile::Source::kTiming;
  if (s == "refit") return problems::CamProfile::Source::kRefit;
  throw InputError("--profile", s, "must be timing or refit");
}

// Cam angles sampled: the fine check uses ten times as many, and the exact
// region's size and time grow with them.
constexpr int kMinCamSamples = 36, kMaxCamSamples = 36000;
// The geometry options of both cam commands: L and the roller within
// physical sizes (the roller ratio's own bound [0, 1) is the design's).
void check_cam_geometry(double follower_length, double roller_ratio) {
  require_in_range("--follower-length", follower_length, 1e-3, 10.0, "m");
  require_in_range("--roller-ratio", roller_ratio, 0.0, 1.0, "");
}

int cam_samples(int samples) {
  if (samples < kMinCamSamples || samples > kMaxCamSamples) {
    throw InputError("--samples", std::to_string(samples),
                     "must be in [" + std::to_string(kMinCamSamples) + ", " + std::to_string(kMaxCamSamples) + "]");
  }
  return samples;
}

}  // namespace

std::optional<double> parse_alpha_max(const std::string& text) {
  if (text == "auto") return std::nullopt;
  return parse_number_list(text, ',', 1, "--alpha-max", "a number of degrees or auto")[0];
}

problems::CamSpec cam_options_spec(const CamCommandOptions& o) {
  problems::CamSpec spec;
  spec.cam_direction = direction_sign(o.direction);
  spec.objective = objective_of(o.objective);
  check_cam_geometry(o.follower_length_m, o.roller_ratio);
  spec.follower_length = o.follower_length_m;
  spec.roller_ratio = o.roller_ratio;
  spec.allow_undercut = o.allow_undercut;
  spec.samples = cam_samples(o.samples);
  spec.cross_check = o.cross_check;
  require_in_range("--shaft-radius", o.shaft_radius_m, 0.0, 10.0, "m");
  if (o.alpha_max_deg && !(*o.alpha_max_deg > 0 && *o.alpha_max_deg < 90)) {
    throw InputError("--alpha-max", number_text(*o.alpha_max_deg), "must be between 0 and 90 deg (exclusive), or auto");
  }
  require_in_range("--max-pivot-distance", o.max_pivot_distance_m, 1e-3, 100.0, "m");
  profile_source(o.profile);
  return spec;
}

CamStage cam_stage(const CamCommandOptions& o, const problems::TimingDocument& t, const std::string& origin, std::ostream& err) {
  CamStage stage;
  problems::CamSpec& spec = stage.spec;
  spec = cam_options_spec(o);
  spec.follower = problems::cam_profile(t, profile_source(o.profile));
  spec.crank_direction = t.direction;
  // The design (rather than the search) decides when the request is infeasible.
  auto smallest = [&] { return problems::smallest_alpha_within(spec, o.max_pivot_distance_m, kAlphaCeiling, kAlphaStep); };
  problems::AlphaChoice choice;
  if (o.alpha_max_deg) {
    spec.alpha_max = deg_to_rad(*o.alpha_max_deg);
  } else {
    if (!o.quiet) err << "synth cam: " << origin << ": choosing alpha_max for a cam within " << o.max_pivot_distance_m << " m\n";
    choice = smallest();
    if (!choice.found) throw InfeasibleError(choice.reason);
    spec.alpha_max = choice.alpha;
  }
  if (!o.quiet) err << "synth cam: " << origin << ", alpha_max " << rad_to_deg(spec.alpha_max) << " deg, " << o.direction << "\n";
  stage.design = problems::design_cam(spec);
  const problems::CamDesign& d = stage.design;
  if (!d.feasible) throw InfeasibleError(d.infeasible_reason);
  if (d.pivot_distance > o.max_pivot_distance_m) {
    std::ostringstream m;
    m << "the cam's pivot distance " << d.pivot_distance << " m at alpha_max " << rad_to_deg(spec.alpha_max)
      << " deg exceeds the bound " << o.max_pivot_distance_m << " m (--max-pivot-distance)";
    const problems::AlphaChoice fix = smallest();
    if (fix.found) {
      m << "; the smallest alpha_max within it is " << rad_to_deg(fix.alpha) << " deg (--alpha-max auto)";
    } else {
      m << "; " << fix.reason;
    }
    throw InfeasibleError(m.str());
  }
  json& doc = stage.doc;
  doc["synth_version"] = SYNTH_VERSION;
  doc["input"] = {{"timing_file", o.timing_file},
                  {"alpha_max_deg", o.alpha_max_deg ? json(*o.alpha_max_deg) : json("auto")},
                  {"max_pivot_distance_m", o.max_pivot_distance_m},
                  {"direction", o.direction},
                  {"follower_length_m", o.follower_length_m}, {"roller_ratio", o.roller_ratio},
                  {"objective", o.objective}, {"profile", o.profile}, {"allow_undercut", o.allow_undercut},
                  {"shaft_radius_m", o.shaft_radius_m}, {"samples", o.samples}};
  doc["cam"] = problems::cam_to_json(spec, d);
  doc["alpha_choice"] = {{"mode", o.alpha_max_deg ? "given" : "auto"},
                         {"alpha_max_deg", rad_to_deg(spec.alpha_max)},
                         {"step_deg", rad_to_deg(kAlphaStep)},
                         {"ceiling_deg", rad_to_deg(kAlphaCeiling)},
                         {"cams_designed", choice.designs}};
  doc["region"] = problems::region_to_json(spec, d);
  stage.simulation = problems::simulate_cam(t, spec, d, o.shaft_radius_m);
  stage.machine = problems::machine_layout(t, spec, d, o.shaft_radius_m);
  doc["simulation"] = problems::simulation_to_json(stage.simulation);
  return stage;
}

namespace {
constexpr double kInfinity = std::numeric_limits<double>::infinity();
}  // namespace

CamStage cam_stage_with(const CamCommandOptions& o, const problems::TimingDocument& t, const CamStage& cam,
                        double* profile_difference_deg) {
  CamStage stage = cam;
  const problems::CamProfile follower = problems::cam_profile(t, profile_source(o.profile));
  double diff = t.direction == cam.spec.crank_direction ? 0.0 : kInfinity;
  for (int k = 0; k < 3600; ++k) diff = std::max(diff, std::abs(follower(0.1 * k) - cam.spec.follower(0.1 * k)));
  *profile_difference_deg = diff;
  stage.simulation = problems::simulate_cam(t, stage.spec, stage.design, o.shaft_radius_m);
  stage.machine = problems::machine_layout(t, stage.spec, stage.design, o.shaft_radius_m);
  stage.doc["simulation"] = problems::simulation_to_json(stage.simulation);
  return stage;
}

int run_cam(const CamCommandOptions& o, std::ostream& out, std::ostream& err) {
  const std::vector<std::string> inputs{o.timing_file};
  check_outputs({{"-o", o.output_file, ""}, {"--dxf", o.dxf_file, ""}, {"--csv", o.csv_file, ""}}, inputs);
  const CamStage stage = [&] {
    try {
      const json doc = load_timing_json(o.timing_file);
      cam_options_spec(o);  // the options are checked before the file's contents
      return cam_stage(o, problems::timing_document_from_json(doc, o.timing_file), o.timing_file, err);
    } catch (const InputError& e) {
      throw named_as_flag(e, "cam");
    }
  }();
  const problems::CamSpec& spec = stage.spec;
  const problems::CamDesign& d = stage.design;
  const problems::CamSimulation& sim = stage.simulation;
  const std::string text = stage.doc.dump(1) + "\n";
  write_outputs({{"-o", o.output_file, text},
                 {"--dxf", o.dxf_file, o.dxf_file.empty() ? "" : cam_dxf_text(d)},
                 {"--csv", o.csv_file, o.csv_file.empty() ? "" : cam_csv_text(d)}},
                inputs);
  if (o.json_stdout) {
    out << text;
    return 0;
  }
  const double L = spec.follower_length;
  out << std::fixed << std::setprecision(4);
  out << "cam (" << o.direction << " relative to the carrier, alpha_max " << rad_to_deg(spec.alpha_max) << " deg"
      << (o.alpha_max_deg ? "" : " (auto: the smallest with the pivot within " + number_text(o.max_pivot_distance_m) + " m)")
      << ", L " << L << " m)\n";
  out << "  pivot distance " << d.pivot_distance << " m (" << d.pivot_distance / L << " L), prime radius "
      << d.prime_radius << " m (" << d.prime_radius / L << " L), base radius " << d.base_radius << " m ("
      << d.base_radius / L << " L)\n";
  out << "  centre (" << d.center.x << ", " << d.center.y << ") m; max pressure angle "
      << rad_to_deg(d.max_pressure_angle) << " deg at cam " << d.max_pressure_at_deg << " deg\n";
  out << "  min convex pitch radius of curvature " << d.min_convex_pitch_rho << " m, roller " << d.roller_radius
      << " m: " << (d.undercut ? "UNDERCUT" : "no undercut") << "\n";
  if (!d.positive_base) {
    out << "  CANNOT BE MADE: the roller (" << d.roller_radius << " m) is larger than the prime circle (" << d.prime_radius
        << " m); lower --roller-ratio or --alpha-max\n";
  }
  out << "  active:";
  for (const problems::CamActive& a : d.active) out << " " << a.kind << "@" << std::setprecision(1) << a.cam_deg;
  out << std::setprecision(4) << "\n";
  if (spec.alpha_max - d.half_amplitude < deg_to_rad(3.0)) {
    out << "  note: alpha_max is " << std::setprecision(2) << rad_to_deg(spec.alpha_max - d.half_amplitude)
        << " deg above its bound (half the follower amplitude, " << rad_to_deg(d.half_amplitude)
        << " deg), so the cam is large; raise --alpha-max, or synthesize the linkage with a smaller timing lag "
           "(synth linkage --max-lag-range)\n"
        << std::setprecision(4);
  }
  if (d.same_problem) out << "  CGAL vs Ipopt centre: " << std::scientific << d.cgal_ipopt_difference << std::fixed << " L\n";
  out << "simulation: crank error " << std::scientific << std::setprecision(2) << sim.max_crank_error_deg << std::fixed
      << " deg against the cam's design, " << sim.max_timing_error_deg << " deg against the timing function\n";
  out << "  ankle error up to " << std::setprecision(4) << std::max(sim.right.max_ankle_error_m, sim.left.max_ankle_error_m)
      << " m; outside mean +- 1 SD: right " << sim.right.outside_band << ", left " << sim.left.outside_band
      << " (linkage alone " << sim.linkage_outside_band << "); phase shift " << std::setprecision(2)
      << sim.phase_shift_percent << " %\n";
  out << "  shaft clearance " << std::setprecision(4) << sim.shaft_clearance_m << " m"
      << (sim.shaft_clearance_m < 0 ? ": the cam sweeps over the input shaft, it needs its own plane" : "") << "\n";
  if (!o.output_file.empty()) out << "written to " << o.output_file << "\n";
  return 0;
}

namespace {

struct AlphaRange {
  double from = 0, to = 0, step = 0;
};

AlphaRange parse_alpha_range(const std::string& text) {
  const std::vector<double> v = parse_number_list(text, ':', 3, "--alpha", "A:B:STEP in degrees");
  const AlphaRange r{v[0], v[1], v[2]};
  if (!(r.from > 0 && r.to < 90 && r.from <= r.to)) throw InputError("--alpha", text, "needs 0 < A <= B < 90");
  if (!(r.step > 0) || (r.to - r.from) / r.step > 10000) throw InputError("--alpha", text, "STEP must be > 0 (at most 10000 rows)");
  return r;
}

}  // namespace

int run_sweep_pressure(const SweepPressureOptions& o, std::ostream& out, std::ostream& err) {
  check_outputs({{"-o", o.output_file, ""}, {"--csv", o.csv_file, ""}, {"--report", o.report_file, ""}}, {o.timing_file});
  const AlphaRange range = parse_alpha_range(o.alpha);
  std::vector<int> dirs;
  if (o.direction == "both") {
    dirs = {-1, 1};
  } else {
    dirs = {direction_sign(o.direction)};
  }
  problems::CamSpec base;
  base.objective = objective_of(o.objective);
  check_cam_geometry(o.follower_length_m, o.roller_ratio);
  base.follower_length = o.follower_length_m;
  base.roller_ratio = o.roller_ratio;
  base.allow_undercut = o.allow_undercut;
  base.samples = cam_samples(o.samples);
  base.cross_check = false;
  const problems::TimingDocument t = load_timing(o.timing_file);
  base.follower = problems::cam_profile(t, profile_source(o.profile));
  base.crank_direction = t.direction;
  const double scale = o.unit_length ? o.follower_length_m : 1.0;
  json rows = json::array();
  const int count = static_cast<int>(std::floor((range.to - range.from) / range.step + 1e-9)) + 1;
  for (int dir : dirs) {
    for (int k = 0; k < count; ++k) {
      problems::CamSpec spec = base;
      spec.cam_direction = dir;
      const double a = range.from + k * range.step;
      spec.alpha_max = deg_to_rad(a);
      if (!o.quiet) err << "  " << (dir > 0 ? "ccw" : "cw") << " alpha_max " << a << " deg\n";
      const problems::CamDesign d = problems::design_cam(spec);
      json row;
      if (d.feasible) {
        row = problems::cam_to_json(spec, d, scale);
        row["feasible"] = true;
      } else {
        row = {{"direction", dir > 0 ? "ccw" : "cw"},
               {"alpha_max_deg", a},
               {"feasible", false},
               {"reason", d.infeasible_reason},
               {"smallest_feasible_alpha_deg", std::isfinite(d.smallest_feasible_alpha) ? json(rad_to_deg(d.smallest_feasible_alpha)) : json(nullptr)}};
      }
      rows.push_back(row);
    }
  }
  json doc;
  doc["synth_version"] = SYNTH_VERSION;
  doc["input"] = {{"timing_file", o.timing_file}, {"alpha", o.alpha}, {"direction", o.direction},
                  {"follower_length_m", o.follower_length_m}, {"roller_ratio", o.roller_ratio},
                  {"objective", o.objective}, {"profile", o.profile}, {"allow_undercut", o.allow_undercut},
                  {"length_unit", o.unit_length ? "L" : "m"}};
  doc["rows"] = rows;
  const std::string text = doc.dump(1) + "\n";
  write_outputs({{"-o", o.output_file, text},
                 {"--csv", o.csv_file, o.csv_file.empty() ? "" : json_rows_to_csv({"direction", "alpha_max_deg", "feasible", "pivot_distance_m",
                                                        "prime_radius_m", "base_radius_m", "min_convex_curvature_radius_m",
                                                        "undercut", "positive_base_radius", "max_pressure_angle_deg",
                                                        "length_unit", "reason"},
                                                       doc["rows"])},
                 {"--report", o.report_file, o.report_file.empty() ? "" : pressure_report_html(doc)}},
                {o.timing_file});
  if (o.json_stdout) {
    out << text;
    return 0;
  }
  const char* u = o.unit_length ? "L" : "m";
  out << "direction  alpha_max  pivot_distance  prime_radius  base_radius  min_convex_rho  undercut  active   (" << u << ")\n";
  out << std::fixed;
  for (const json& r : rows) {
    out << std::setw(9) << r.at("direction").get<std::string>() << std::setprecision(2) << std::setw(11)
        << r.at("alpha_max_deg").get<double>();
    if (!r.at("feasible").get<bool>()) {
      out << "  infeasible: " << r.at("reason").get<std::string>() << "\n";
      continue;
    }
    out << std::setprecision(4) << std::setw(16) << r.at("pivot_distance_m").get<double>() << std::setw(14)
        << r.at("prime_radius_m").get<double>() << std::setw(13) << r.at("base_radius_m").get<double>();
    const json& rho = r.at("min_convex_curvature_radius_m");
    if (rho.is_null()) out << std::setw(16) << "none"; else out << std::setw(16) << rho.get<double>();
    out << std::setw(10) << (r.at("undercut").get<bool>() ? "yes" : "no") << "  ";
    if (!r.at("positive_base_radius").get<bool>()) out << "[base radius <= 0: cannot be made] ";
    for (const json& a : r.at("active")) out << a.at("kind").get<std::string>() << "@" << std::setprecision(1) << a.at("cam_deg").get<double>() << " ";
    out << "\n";
  }
  if (!o.output_file.empty()) out << "written to " << o.output_file << "\n";
  return 0;
}

}  // namespace synth
