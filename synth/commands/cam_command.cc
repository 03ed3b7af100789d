#include "synth/commands/cam_command.h"

#include <algorithm>
#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/number_list.h"
#include "common/number_text.h"
#include "common/read_json.h"
#include "common/units.h"
#include "problems/timing/gear_train.h"
#include "synth/io/atomic_file.h"
#include "synth/report/cam_drawing.h"
#include "synth/commands/stage_flags.h"
#include "synth/commands/unsolved_exit.h"

namespace synth {

using nlohmann::json;

json load_timing_json(const std::string& path) {
  if (path.empty()) throw InputError("--timing", "", "required: a JSON file written by synth timing");
  return read_json_file(path, "--timing");
}

std::optional<double> parse_alpha_max(const std::string& text) {
  if (text == "auto") return std::nullopt;
  return parse_number_list(text, ',', 1, "--alpha-max", "a number of degrees or auto")[0];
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
  if (!stage.outcome.solved()) return unsolved_exit(stage.outcome, err);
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
  out << "  least convex radius of curvature: pitch curve " << d.min_convex_pitch_rho * 1e3 << " mm ("
      << d.min_convex_pitch_rho / d.roller_radius << " x the roller's " << d.roller_radius * 1e3 << " mm; "
      << (o.allow_undercut ? std::string("no bound: --allow-undercut") : "at least " + number_text(o.min_pitch_radius_ratio) + " x")
      << "), profile " << d.min_convex_profile_rho * 1e3 << " mm at cam "
      << d.min_convex_pitch_at_deg << " deg: " << (d.undercut ? "UNDERCUT" : "no undercut") << "\n";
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
  out << "gears: " << problems::gear_train_summary(stage.machine.gears) << "\n";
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

}  // namespace synth
