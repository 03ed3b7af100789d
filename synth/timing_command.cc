#include "synth/timing_command.h"

#include "synth/design_command.h"
#include "synth/linkage_command.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/option_range.h"
#include "common/read_file.h"
#include "common/read_json.h"
#include "common/units.h"
#include "problems/ankle_trajectory.h"
#include "problems/gait_data.h"
#include "problems/gear_train.h"
#include "problems/linkage_json.h"
#include "problems/timing_json.h"
#include "synth/atomic_file.h"
#include "synth/number_list.h"

namespace synth {
namespace {

using nlohmann::json;

}  // namespace

problems::DegreeRange parse_degree_range(const std::string& text, const std::string& option) {
  const std::vector<double> v = parse_number_list(text, ':', 2, option, "A:B with whole numbers");
  if (v[0] != std::floor(v[0]) || v[1] != std::floor(v[1]) || std::abs(v[0]) > 1e6 || std::abs(v[1]) > 1e6) {
    throw InputError(option, text, "expected A:B with whole numbers");
  }
  problems::DegreeRange r;
  r.lo = static_cast<int>(v[0]);
  r.hi = static_cast<int>(v[1]);
  if (r.lo > r.hi) throw InputError(option, text, "needs A <= B");
  r.given = true;
  if (r.lo > r.hi) throw InputError(option, text, "needs A <= B");
  return r;
}

problems::TimingContext timing_context_from_linkage(const std::string& text, const std::string& origin,
                                                    const std::string& gait_override, std::string* gait_source) {
  return problems::timing_context_from_json(parse_json_text(text, "--linkage", origin), origin, gait_override, gait_source);
}

TimingFitOptions timing_fit_options(const TimingCommandOptions& o) {
  problems::TimingBasis basis;
  if (o.basis == "polynomial") {
    basis = problems::TimingBasis::kPolynomial;
  } else if (o.basis == "fourier") {
    basis = problems::TimingBasis::kFourier;
  } else {
    throw InputError("--basis", o.basis, "must be polynomial or fourier");
  }
  if (o.crank_angles != "matched" && o.crank_angles != "design") {
    throw InputError("--crank-angles", o.crank_angles, "must be matched or design");
  }
  if (o.continuity < 1 || o.continuity > 3) throw InputError("--continuity", std::to_string(o.continuity), "must be 1, 2 or 3");
  for (auto [option, degree] : {std::pair{"--degree", o.degree}, std::pair{"--follower-degree", o.follower_degree}}) {
    if (degree && *degree < 0) throw InputError(option, std::to_string(*degree), "must be a whole number >= 0");
  }
  TimingFitOptions fit;
  problems::TimingOptions& to = fit.timing;
  to.basis = basis;
  if (!o.degree_range.empty()) to.range = parse_degree_range(o.degree_range, "--degree-range");
  to.degree = o.degree;
  to.continuity = o.continuity;
  problems::FollowerOptions& fo = fit.follower;
  fo.basis = basis;
  if (!o.follower_degree_range.empty()) {
    fo.range = parse_degree_range(o.follower_degree_range, "--follower-degree-range");
  }
  fo.degree = o.follower_degree;
  fo.continuity = o.continuity;
  fo.p0_slope = require_in_range("--p0-slope", o.p0_slope, -100.0, 100.0, "deg/deg");
  fo.pin_start_weight = require_in_range("--pin-start-weight", o.pin_start_weight, 0.0, 1e6, "(0: off)");
  return fit;
}

json linkage_record(const json& given) {
  const json& doc = problems::is_design_document(given) ? given.at("linkage") : given;
  return {{"linkage", doc.at("linkage")},
          {"crank_direction", doc.value("crank_direction", "")},
          {"input", doc.at("input")},
          {"targets", doc.at("targets")}};
}

TimingSource timing_source_from_json(const json& given, const std::string& origin, const std::string& gait_override) {
  // A design.json is read for the linkage stage's document inside it.
  const json& doc = problems::is_design_document(given) ? given.at("linkage") : given;
  TimingSource s;
  s.context = problems::timing_context_from_json(doc, origin, gait_override, &s.gait_source);
  s.feasible = doc.value("feasible", true);
  return s;
}

TimingSource timing_source(const LinkageStage& linkage) {
  TimingSource s;
  s.context = problems::timing_context(linkage.spec, linkage.result.design);
  s.gait_source = linkage.spec.leg ? linkage.spec.leg->gait_source : "";
  s.feasible = linkage.result.found;
  return s;
}

TimingStage timing_stage(const TimingCommandOptions& o, const TimingSource& source, const std::string& origin,
                         std::ostream& err) {
  const TimingFitOptions fit = timing_fit_options(o);
  const problems::TimingOptions& to = fit.timing;
  const problems::FollowerOptions& fo = fit.follower;
  const problems::TimingContext& ctx = source.context;
  if (!o.quiet) err << "synth timing: " << origin << " (gait " << source.gait_source << ")\n";
  // The closest design of a failed synthesis has a timing too; it is computed, with a warning (also under -q).
  if (!source.feasible) {
    err << "synth timing: warning: " << origin << " records feasible: false (the linkage misses a condition of its synthesis; see its violations)\n";
  }
  TimingStage stage;
  problems::TimingMap& map = stage.map;
  if (o.crank_angles == "design") {
    if (ctx.design_theta.empty() || ctx.design_direction == 0) {
      throw InputError("--crank-angles", "design", "the linkage file has no crank_deg per target or no crank_direction");
    }
    map = problems::timing_map_from_angles(ctx.linkage, ctx.targets, ctx.design_theta, ctx.design_direction);
  } else {
    map = problems::timing_map(ctx.linkage, ctx.targets);
  }
  stage.timing = problems::fit_timing(ctx, map, to);
  stage.follower = problems::fit_follower(ctx, stage.timing, fo);
  stage.gears = problems::gear_options(map.direction);
  json& doc = stage.doc;
  doc["synth_version"] = SYNTH_VERSION;
  doc["input"] = {{"linkage_file", o.linkage_file},
                  {"gait", source.gait_source},
                  {"crank_angles", o.crank_angles},
                  {"basis", o.basis},
                  {"continuity", o.continuity},
                  {"degree_range", o.degree_range.empty() ? "default" : o.degree_range},
                  {"degree", o.degree ? json(*o.degree) : json(nullptr)},
                  {"follower_degree_range", o.follower_degree_range.empty() ? "default" : o.follower_degree_range},
                  {"follower_degree", o.follower_degree ? json(*o.follower_degree) : json(nullptr)},
                  {"p0_slope", o.p0_slope},
                  {"pin_start_weight", o.pin_start_weight}};
  doc["timing"] = problems::timing_to_json(stage.timing, to);
  doc["follower"] = problems::follower_to_json(stage.follower, fo);
  doc["gears"] = problems::gears_to_json(stage.gears);
  stage.handoff = problems::timing_document(ctx, stage.timing, stage.follower);
  return stage;
}

int run_timing(const TimingCommandOptions& o, std::ostream& out, std::ostream& err) {
  if (o.linkage_file.empty()) throw InputError("--linkage", "", "required: a JSON file written by synth linkage");
  const std::vector<std::string> inputs{o.linkage_file, o.gait_file};
  check_outputs({{"-o", o.output_file, ""}}, inputs);
  const json doc = read_json_file(o.linkage_file, "--linkage");
  const TimingStage stage = [&] {
    try {
      timing_fit_options(o);  // the options are checked before the file's contents
      TimingStage stage = timing_stage(o, timing_source_from_json(doc, o.linkage_file, o.gait_file), o.linkage_file, err);
      stage.doc["source_linkage"] = linkage_record(doc);
      return stage;
    } catch (const InputError& e) {
      if (e.field() == "gait_file") throw InputError("--gait", e.value(), e.why());
      throw named_as_flag(e, "timing");
    }
  }();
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
