#include "synth/commands/sweep_command.h"

#include <cmath>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/number_list.h"
#include "common/units.h"
#include "problems/cam/cam_design.h"
#include "problems/cam/cam_json.h"
#include "problems/timing/timing_json.h"
#include "synth/io/atomic_file.h"
#include "synth/commands/cam_command.h"
#include "synth/io/json_csv.h"
#include "synth/report/pressure_report.h"
#include "synth/commands/stage_flags.h"

namespace synth {

using nlohmann::json;

namespace {

struct AlphaRange {
  double from = 0, to = 0, step = 0;
};

AlphaRange parse_alpha_range(const std::string& text) {
  const std::vector<double> v = parse_number_list(text, ':', 3, "--alpha", "A:B:STEP in degrees");
  const AlphaRange r{v[0], v[1], v[2]};
  problems::require_alpha_max("--alpha", r.from);
  problems::require_alpha_max("--alpha", r.to);
  if (!(r.from <= r.to)) throw InputError("--alpha", text, "needs A <= B");
  if (!(r.step > 0) || (r.to - r.from) / r.step > 10000) throw InputError("--alpha", text, "STEP must be > 0 (at most 10000 rows)");
  return r;
}

int sweep_pressure(const SweepPressureOptions& o, std::ostream& out, std::ostream& err) {
  check_outputs({{"-o", o.output_file, ""}, {"--csv", o.csv_file, ""}, {"--report", o.report_file, ""}}, {o.timing_file});
  const AlphaRange range = parse_alpha_range(o.alpha);
  std::vector<int> dirs;
  if (o.direction == "both") {
    dirs = {-1, 1};
  } else {
    dirs = {cam_direction_sign(o.direction)};
  }
  problems::CamSpec base = cam_geometry_spec(o.objective, o.follower_length_m, o.roller_ratio, o.allow_undercut,
                                             o.min_pitch_radius_ratio, o.samples);
  base.cross_check = false;
  const problems::TimingDocument t = problems::timing_document_from_json(load_timing_json(o.timing_file), o.timing_file);
  base.follower = problems::cam_profile(t, cam_profile_source(o.profile));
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
      if (d.feasible()) {
        row = problems::cam_to_json(spec, d, scale);
        row["feasible"] = true;
      } else {
        row = {{"direction", dir > 0 ? "ccw" : "cw"},
               {"alpha_max_deg", a},
               {"feasible", false},
               {"reason", d.outcome.reason},
               {"smallest_feasible_alpha_deg", d.outcome.check == "alpha_max_deg" ? json(d.outcome.bound) : json(nullptr)}};
      }
      rows.push_back(row);
    }
  }
  json doc;
  doc["synth_version"] = SYNTH_VERSION;
  doc["input"] = {{"timing_file", o.timing_file}, {"alpha", o.alpha}, {"direction", o.direction},
                  {"follower_length_m", o.follower_length_m}, {"roller_ratio", o.roller_ratio},
                  {"objective", o.objective}, {"profile", o.profile}, {"allow_undercut", o.allow_undercut},
                  {"min_pitch_radius_ratio", o.min_pitch_radius_ratio},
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

}  // namespace

int run_sweep_pressure(const SweepPressureOptions& o, std::ostream& out, std::ostream& err) {
  try {
    return sweep_pressure(o, out, err);
  } catch (const InputError& e) {
    throw named_as_flag(e, "cam");  // the cam's options, by the same flags as synth cam's
  }
}

}  // namespace synth
