#include "synth/commands/timing_command.h"

#include <iomanip>
#include <iostream>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/read_json.h"
#include "common/units.h"
#include "synth/io/atomic_file.h"
#include "synth/commands/stage_flags.h"
#include "synth/commands/unsolved_exit.h"

namespace synth {

using nlohmann::json;

int run_timing(const TimingCommandOptions& o, std::ostream& out, std::ostream& err) {
  if (o.linkage_file.empty()) throw InputError("--linkage", "", "required: a JSON file written by synth linkage");
  const std::vector<std::string> inputs{o.linkage_file, o.gait_file};
  check_outputs({{"-o", o.output_file, ""}}, inputs);
  const json doc = read_json_file(o.linkage_file, "--linkage");
  const TimingStage stage = [&] {
    try {
      timing_fit_options(o);  // the options are checked before the file's contents
      TimingStage stage = timing_stage(o, timing_source_from_json(doc, o.linkage_file, o.gait_file), o.linkage_file, err);
      if (stage.outcome.solved()) stage.doc["source_linkage"] = linkage_record(doc);
      return stage;
    } catch (const InputError& e) {
      throw named_as_flag(e, "timing");
    }
  }();
  if (!stage.outcome.solved()) return unsolved_exit(stage.outcome, err);
  const problems::TimingMap& map = stage.map;
  const problems::TimingResult& timing = stage.timing;
  const problems::FollowerResult& follower = stage.follower;
  const std::vector<problems::GearOption>& gears = stage.gears;
  const std::string text = stage.doc.dump(1) + "\n";
  write_outputs({{"-o", o.output_file, text}}, inputs);
  if (o.json_stdout) {
    out << text;
    return 0;
  }
  out << std::fixed << std::setprecision(2);
  out << "timing: crank turns " << (map.direction > 0 ? "CCW" : "CW") << ", theta_ref " << rad_to_deg(map.theta_ref)
      << " deg; degree " << timing.degree << " (" << timing.selection << ")\n";
  if (timing.min_slope < 0) {
    out << "  note: y' reaches " << timing.min_slope << " at x = " << timing.min_slope_at_deg
        << " deg: the crank turns back there\n";
  }
  out << "  degree   F (deg^2)   hip F    knee F   (deg^2)\n";
  for (const problems::DegreeRow& r : timing.table) {
    if (!r.ok) {
      out << "  " << std::setw(6) << r.degree << "   failed: " << r.message << "\n";
      continue;
    }
    out << "  " << std::setw(6) << r.degree << std::setw(12) << r.objective_deg2 << std::setw(9) << r.joints.hip_F_deg2
        << std::setw(10) << r.joints.knee_F_deg2;
    if (r.joints.ik_failures > 0) out << "  (" << r.joints.ik_failures << " IK failures)";
    out << (r.degree == timing.degree ? "  <- selected" : "") << "\n";
  }
  if (timing.c1_objective_deg2) {
    out << "  continuity " << o.continuity << " costs " << timing.fit.objective - *timing.c1_objective_deg2
        << " deg^2 of F at degree " << timing.degree << " (continuity 1: " << *timing.c1_objective_deg2 << ")\n";
  }
  out << "  discrete map (crank exactly at the map's angles): hip F " << timing.discrete_joints.hip_F_deg2 << ", knee F "
      << timing.discrete_joints.knee_F_deg2 << "\n";
  const problems::FollowerFitReport& f = follower.fit;
  out << "follower: shift " << follower.shift_deg << " deg, rotation " << follower.rotation_deg << " deg, degree "
      << f.degree << ", F2 " << f.fit.objective << " deg^2, amplitude " << f.amplitude_deg << " deg (min " << f.min_deg
      << ")\n";
  out << "  largest fit error " << f.max_fit_error_deg << " deg at gait sample " << f.max_fit_error_sample + 1
      << "; gait start: crank leads by " << f.start_crank_lead_deg << " deg, reached at x = " << f.gait_start_x_deg
      << " deg\n";
  out << "  hip F " << f.joints.hip_F_deg2 << ", knee F " << f.joints.knee_F_deg2 << " with the fitted profile\n";
  if (follower.pinned) {
    out << "  pinned start (weight " << o.pin_start_weight << "): lead " << follower.pinned->start_crank_lead_deg
        << " deg, F2 " << follower.pinned->objective_unpinned_deg2 << " deg^2, hip F "
        << follower.pinned->joints.hip_F_deg2 << ", knee F " << follower.pinned->joints.knee_F_deg2 << "\n";
  }
  for (const problems::GearOption& g : gears) {
    out << "gears: cam " << (g.cam_relative > 0 ? "CCW" : "CW") << " relative to the carrier: cam speed " << g.cam_speed
        << ", Ns/Np " << g.ns_over_np << ", idlers " << g.idlers << ", pulleys " << (g.pulleys_possible ? "yes" : "no")
        << "\n";
  }
  if (!o.output_file.empty()) out << "written to " << o.output_file << "\n";
  return 0;
}

}  // namespace synth
