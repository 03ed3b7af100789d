#include "synth/cam_command.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/read_file.h"
#include "common/units.h"
#include "problems/cam_design.h"
#include "problems/cam_json.h"
#include "problems/timing_json.h"
#include "synth/atomic_file.h"

namespace synth {
namespace {

using nlohmann::json;

problems::TimingDocument load_timing(const std::string& path) {
  if (path.empty()) throw InputError("--timing", "", "required: a JSON file written by synth timing");
  json doc;
  try {
    doc = json::parse(read_text_file(path, "--timing"));
  } catch (const json::parse_error& e) {
    throw InputError("--timing", path, std::string("not valid JSON: ") + e.what());
  }
  return problems::timing_document_from_json(doc, path);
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

}  // namespace

int run_cam(const CamCommandOptions& o, std::ostream& out, std::ostream& err) {
  problems::CamSpec spec;
  spec.cam_direction = direction_sign(o.direction);
  spec.objective = objective_of(o.objective);
  spec.alpha_max = deg_to_rad(o.alpha_max_deg);
  spec.follower_length = o.follower_length_m;
  spec.roller_ratio = o.roller_ratio;
  spec.allow_undercut = o.allow_undercut;
  spec.samples = o.samples;
  if (!(o.shaft_radius_m >= 0) || !std::isfinite(o.shaft_radius_m)) {
    throw InputError("--shaft-radius", std::to_string(o.shaft_radius_m), "must be a length >= 0 in m");
  }
  if (!(o.alpha_max_deg > 0 && o.alpha_max_deg < 90)) {
    throw InputError("--alpha-max", std::to_string(o.alpha_max_deg), "must be between 0 and 90 deg (exclusive)");
  }
  const problems::TimingDocument t = load_timing(o.timing_file);
  spec.follower = t.follower;
  spec.crank_direction = t.direction;
  if (!o.quiet) err << "synth cam: " << o.timing_file << ", alpha_max " << o.alpha_max_deg << " deg, " << o.direction << "\n";
  const problems::CamDesign d = problems::design_cam(spec);
  if (!d.feasible) throw InfeasibleError(d.infeasible_reason);

  json doc;
  doc["synth_version"] = SYNTH_VERSION;
  doc["input"] = {{"timing_file", o.timing_file}, {"alpha_max_deg", o.alpha_max_deg}, {"direction", o.direction},
                  {"follower_length_m", o.follower_length_m}, {"roller_ratio", o.roller_ratio},
                  {"objective", o.objective}, {"allow_undercut", o.allow_undercut},
                  {"shaft_radius_m", o.shaft_radius_m}, {"samples", o.samples}};
  doc["cam"] = problems::cam_to_json(spec, d);
  doc["region"] = problems::region_to_json(spec, d);
  const std::string text = doc.dump(1) + "\n";
  if (!o.output_file.empty()) write_file_atomically(o.output_file, text);
  if (o.json_stdout) {
    out << text;
    return 0;
  }
  const double L = spec.follower_length;
  out << std::fixed << std::setprecision(4);
  out << "cam (" << o.direction << " relative to the carrier, alpha_max " << o.alpha_max_deg << " deg, L " << L << " m)\n";
  out << "  pivot distance " << d.pivot_distance << " m (" << d.pivot_distance / L << " L), prime radius "
      << d.prime_radius << " m (" << d.prime_radius / L << " L), base radius " << d.base_radius << " m ("
      << d.base_radius / L << " L)\n";
  out << "  centre (" << d.center.x << ", " << d.center.y << ") m; max pressure angle "
      << rad_to_deg(d.max_pressure_angle) << " deg at cam " << d.max_pressure_at_deg << " deg\n";
  out << "  min convex pitch radius of curvature " << d.min_convex_pitch_rho << " m, roller " << d.roller_radius
      << " m: " << (d.undercut ? "UNDERCUT" : "no undercut") << "\n";
  out << "  active:";
  for (const problems::CamActive& a : d.active) out << " " << a.kind << "@" << std::setprecision(1) << a.cam_deg;
  out << std::setprecision(4) << "\n";
  if (d.same_problem) out << "  CGAL vs Ipopt centre: " << std::scientific << d.cgal_ipopt_difference << std::fixed << " L\n";
  if (!o.output_file.empty()) out << "written to " << o.output_file << "\n";
  return 0;
}

int run_sweep_pressure(const SweepPressureOptions&, std::ostream&, std::ostream&) { return 0; }

}  // namespace synth
