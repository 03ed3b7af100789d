#include "synth/commands/linkage_command.h"

#include <iomanip>
#include <iostream>

#include "common/input_error.h"
#include "common/units.h"
#include "synth/io/atomic_file.h"
#include "synth/commands/stage_flags.h"
#include "synth/commands/unsolved_exit.h"

namespace synth {

int run_linkage(const LinkageCommandOptions& o, std::ostream& out, std::ostream& err) {
  const std::vector<std::string> inputs{o.points_file, o.gait_file};
  check_outputs({{"-o", o.output_file, ""}}, inputs);
  const LinkageStage stage = [&] {
    try {
      return linkage_stage(o, err);
    } catch (const InputError& e) {
      throw named_as_flag(e, "linkage");
    }
  }();
  if (!stage.searched()) return unsolved_exit(stage.outcome, err);
  const problems::SearchResult& result = stage.result;
  const std::string text = stage.doc.dump(1) + "\n";
  write_outputs({{"-o", o.output_file, text}}, inputs);
  if (o.json_stdout) {
    out << text;
  } else {
    const problems::LinkageEvaluation& ev = result.evaluation;
    const geometry::FourBar& fb = result.design.linkage;
    out << std::fixed << std::setprecision(4);
    out << (result.found() ? "design found" : "NO DESIGN MEETS EVERY CONDITION (closest shown)") << "\n";
    out << "  J = sum of distances  " << ev.sum_distance << " m   (rms " << ev.rms_distance << ", max "
        << ev.max_distance << ")\n";
    out << "  crank " << fb.crank() << "  coupler " << fb.coupler() << "  rocker " << fb.rocker() << "  frame "
        << fb.frame() << "  coupler point " << fb.p[geometry::kPointDistance] << " m\n";
    out << "  crank pivot (" << fb.pivot_x() << ", " << fb.pivot_y() << ")  rocker pivot (" << fb.rocker_pivot_x()
        << ", " << fb.rocker_pivot_y() << ") m\n";
    out << std::setprecision(2) << "  timing lag range " << rad_to_deg(ev.lag_range)
        << " deg (the follower amplitude: a timing cam needs alpha_max above half of it)\n";
    out << std::setprecision(2) << "  transmission angle " << rad_to_deg(ev.transmission_min) << " .. "
        << rad_to_deg(ev.transmission_max) << " deg\n";
    if (ev.has_leg) {
      out << "  IK failures " << ev.ik_failures << ", samples outside mean +- 1 SD " << ev.outside_one_sd << "\n";
    }
    for (const problems::Violation& v : ev.violations) out << "  violated: " << problems::describe(v) << "\n";
    if (!o.output_file.empty()) out << "  written to " << o.output_file << "\n";
  }
  if (!result.found()) {
    err << "synth linkage: no design satisfies every condition";
    if (!result.evaluation.violations.empty()) err << "; closest misses " << problems::describe(result.evaluation.violations.front());
    err << "\n";
    return kUnsolvedExit;
  }
  return 0;
}

}  // namespace synth
