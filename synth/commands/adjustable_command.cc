#include "synth/commands/adjustable_command.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "common/input_error.h"
#include "common/number_text.h"
#include "common/option_range.h"
#include "common/units.h"
#include "problems/linkage/linkage_json.h"
#include "synth/report/adjustable_report.h"
#include "synth/io/atomic_file.h"
#include "synth/report/report_figures.h"
#include "synth/commands/unsolved_exit.h"

namespace synth {
namespace {

using nlohmann::json;

constexpr int kMaxHeights = 400;
// The report's drawings of the machine at a setting: one frame (the start
// of the cycle; more would multiply the document's size).
constexpr int kDrawingFrames = 1;

double round_height(double h) { return std::round(h * 1e6) / 1e6; }

std::vector<double> range_heights(double from, double to, double step) {
  require_in_range("--from", from, kMinHeightM, kMaxHeightM, "m");
  require_in_range("--to", to, kMinHeightM, kMaxHeightM, "m");
  if (!std::isfinite(step) || !(step > 0) || step > 1.0) throw InputError("--step", number_text(step), "must be in (0, 1] m");
  if (from > to) throw InputError("--from", number_text(from), "must not be above --to (" + number_text(to) + ")");
  const double count = std::floor((to - from) / step + 1e-9) + 1;
  if (count > kMaxHeights) {
    throw InputError("--step", number_text(step), "gives " + number_text(count) + " heights; at most " + std::to_string(kMaxHeights));
  }
  std::vector<double> h;
  for (int k = 0; k < static_cast<int>(count); ++k) h.push_back(round_height(from + k * step));
  return h;
}

DesignConfig load_range_config(const std::string& file, const std::vector<std::string>& settings) {
  DesignConfig c;
  load_design_config(file, settings, &c);
  for (const auto& [key, set] : {std::pair{"linkage.height_m", c.linkage.height_m.has_value()},
                                 std::pair{"linkage.thigh_m", c.linkage.thigh_m.has_value()},
                                 std::pair{"linkage.shank_m", c.linkage.shank_m.has_value()}}) {
    if (set) throw InputError(c.origin.count(key) ? c.origin.at(key) + ": " + key : key, "", "the heights come from --from and --to");
  }
  return c;
}

json setting_value(int k, double v) {
  return k == geometry::kPointAngle || k == geometry::kFrameAngle ? json(rad_to_deg(v)) : json(v);
}
const char* parameter_name(int k) {
  static const char* names[] = {"pivot_x_m", "pivot_y_m", "crank_m", "coupler_m", "rocker_m",
                                "frame_m", "frame_angle_deg", "point_distance_m", "point_angle_deg"};
  return names[k];
}

json settings_json(unsigned adjust, const problems::LinkageState& s) {
  json j = json::object();
  for (int k : problems::adjusted_parameters(adjust)) j[parameter_name(k)] = setting_value(k, s.linkage.p[k]);
  return j;
}

json cam_json(const CamStage& cam) {
  const problems::CamDesign& d = cam.design;
  return {{"direction", cam.spec.cam_direction > 0 ? "ccw" : "cw"},
          {"alpha_max_deg", rad_to_deg(cam.spec.alpha_max)},
          {"max_pressure_angle_deg", rad_to_deg(d.max_pressure_angle)},
          {"pivot_distance_m", d.pivot_distance},
          {"prime_radius_m", d.prime_radius},
          {"base_radius_m", d.base_radius},
          {"undercut", d.undercut}};
}

json solve_json(const problems::AdjustableProblem& p, const problems::AdjustableSolve& s) {
  json hs = json::array();
  for (size_t h = 0; h < p.heights.size(); ++h) {
    const problems::LinkageEvaluation& ev = s.evaluations[h];
    hs.push_back({{"height_m", p.heights[h]}, {"J_m", ev.sum_distance}, {"J_over_H", ev.sum_distance / p.heights[h]},
                  {"linkage_checks_passed", ev.feasible()}});
  }
  return {{"objective", s.objective}, {"violations", s.violations}, {"rounds", s.rounds}, {"status", s.status}, {"heights", hs}};
}

// The machine (shared parameters, timing, cam) and the table of settings.
json adjustable_json(const AdjustableResult& r, double machine_height, const CamStage& cam) {
  json machine;
  machine["start_height_m"] = machine_height;  // the design the solve started from
  machine["adjust"] = problems::adjustments_text(r.problem.adjust);
  const std::vector<int> own = problems::adjusted_parameters(r.problem.adjust);
  json shared = json::object();
  for (int k = 0; k < geometry::kNumFourBarParams; ++k) {
    if (std::find(own.begin(), own.end(), k) == own.end()) shared[parameter_name(k)] = setting_value(k, r.machine.front().linkage.p[k]);
  }
  machine["shared"] = shared;
  machine["branch"] = r.machine.front().linkage.branch;
  machine["crank_direction"] = r.machine.front().direction;
  json theta = json::array();
  for (double t : r.machine.front().theta) theta.push_back(rad_to_deg(t));
  machine["crank_angles_deg"] = theta;
  machine["cam"] = cam_json(cam);
  json heights = json::array();
  double worst = 0;
  for (const HeightJudgement& j : r.heights) {
    worst = std::max(worst, j.evaluation.sum_distance / j.height);
    json one = {{"height_m", j.height},
                       {"settings", settings_json(r.problem.adjust, j.state)},
                       {"linkage", problems::linkage_to_json(j.state.linkage)},
                       {"J_m", j.evaluation.sum_distance},
                       {"J_over_H", j.evaluation.sum_distance / j.height},
                       {"hip_band_margin_deg", j.hip_margin_deg},
                       {"knee_band_margin_deg", j.knee_margin_deg},
                       {"transmission_min_deg", rad_to_deg(j.evaluation.transmission_min)},
                       {"checks", checks_json(j.checks)},
                       {"passed", j.passed()},
                       {"failure", j.failure}};
    if (j.drawn) one["drawing"] = machine_drawing(j.drawn->linkage, j.drawn->cam, j.drawn->extent, kDrawingFrames);
    heights.push_back(one);
  }
  json doc;
  doc["machine"] = machine;
  doc["solve"] = solve_json(r.problem, r.solve);
  if (r.baseline) doc["settings_only"] = solve_json(r.problem, *r.baseline);
  doc["heights"] = heights;
  doc["worst_J_over_H"] = worst;
  doc["passed"] = r.passed();
  return doc;
}

// The design at one height stands for the per-height optimum of every
// height: its shape, and J / H, are the same at every height.
json optimum_json(const DesignRun& design, double height) {
  return {{"height_m", height}, {"J_over_H", design.linkage.result.evaluation.sum_distance / height}};
}

std::string failures_text(const AdjustableResult& r) {
  std::ostringstream m;
  int n = 0;
  for (const HeightJudgement& j : r.heights) {
    if (j.passed()) continue;
    m << (n++ ? "; " : "") << "height " << j.height << " m: " << j.failure;
  }
  return m.str();
}

void print_table(const AdjustableResult& r, std::ostream& out) {
  out << std::fixed;
  for (const HeightJudgement& j : r.heights) {
    out << "  " << std::setprecision(2) << j.height << " m:";
    for (int k : problems::adjusted_parameters(r.problem.adjust)) {
      out << " " << parameter_name(k) << " " << std::setprecision(4) << setting_value(k, j.state.linkage.p[k]).get<double>();
    }
    out << std::setprecision(5) << "  J/H " << j.evaluation.sum_distance / j.height << std::setprecision(2) << "  hip margin "
        << j.hip_margin_deg << " deg, knee margin " << j.knee_margin_deg << " deg  " << (j.passed() ? "passed" : "FAILED: " + j.failure)
        << "\n";
  }
}

}  // namespace

int run_adjustable(const AdjustableOptions& o, std::ostream& out, std::ostream& err) {
  if (!o.from) throw InputError("--from", "", "is required (the lowest height, m)");
  if (!o.to) throw InputError("--to", "", "is required (the highest height, m)");
  const std::vector<double> heights = range_heights(*o.from, *o.to, o.step);
  const unsigned adjust = problems::parse_adjustments(o.adjust, "--adjust");
  const double nominal = round_height(o.nominal.value_or((*o.from + *o.to) / 2));
  require_in_range("--nominal", nominal, *o.from, *o.to, "m (within the range)");
  DesignConfig config = load_range_config(o.config_file, o.settings);
  config.linkage.quiet = o.quiet;
  check_outputs({{"-o", o.output_file, ""}, {"--report", o.report_file, ""}}, {o.config_file});
  if (!o.quiet) err << "synth adjustable: the machine's design at " << nominal << " m\n";
  const DesignRun design = run_pipeline(height_config(config, nominal, o.quiet), err);
  if (!design.outcome.solved()) return unsolved_exit(design.outcome, err);
  size_t start = 0;
  for (size_t h = 0; h < heights.size(); ++h) {
    if (std::abs(heights[h] - nominal) < std::abs(heights[start] - nominal)) start = h;
  }
  AdjustableRun how;
  how.draw_ends = true;
  const AdjustableResult r = design_adjustable(
      config, heights, adjust, problems::AdjustableMachine(heights.size(), design.linkage.result.design), start, start,
      design, how, err);
  json doc = adjustable_json(r, nominal, design.cam);
  doc["per_height_optimum"] = optimum_json(design, nominal);
  doc["synth_version"] = SYNTH_VERSION;
  doc["config"] = config_to_json(config);
  doc["range"] = {{"from_m", *o.from}, {"to_m", *o.to}, {"step_m", o.step}};
  const std::string text = doc.dump(1) + "\n";
  write_outputs({{"-o", o.output_file, text}, {"--report", o.report_file, o.report_file.empty() ? "" : adjustable_report_html(doc)}},
                {o.config_file});
  if (o.json_stdout) {
    out << text;
  } else {
    out << (r.passed() ? "one machine serves every height" : "THE MACHINE DOES NOT SERVE EVERY HEIGHT") << " ("
        << problems::adjustments_text(adjust) << ", designed at " << nominal << " m; cam pivot distance "
        << std::setprecision(4) << design.cam.design.pivot_distance << " m, base radius " << design.cam.design.base_radius
        << " m)\n";
    print_table(r, out);
  }
  if (!r.passed()) {
    err << "synth adjustable: infeasible: " << failures_text(r) << "\n";
    return 3;
  }
  return 0;
}

int run_family(const FamilyOptions& o, std::ostream& out, std::ostream& err) {
  constexpr double kStep = 0.01;
  const std::vector<double> heights = range_heights(o.from, o.to, kStep);
  const unsigned adjust = problems::parse_adjustments(o.adjust, "--adjust");
  const double reference = round_height(o.nominal.value_or((o.from + o.to) / 2));
  require_in_range("--nominal", reference, o.from, o.to, "m (within the range)");
  DesignConfig config = load_range_config(o.config_file, o.settings);
  check_outputs({{"-o", o.output_file, ""}, {"--report", o.report_file, ""}}, {o.config_file});
  if (!o.quiet) err << "synth family: the design at " << reference << " m, scaled for each size\n";
  const DesignRun design = run_pipeline(height_config(config, reference, o.quiet), err);
  if (!design.outcome.solved()) return unsolved_exit(design.outcome, err);
  config.linkage.quiet = true;
  const Family family = design_family(config, heights, adjust, design, reference, o.quiet, err);
  if (!family.outcome.solved()) return unsolved_exit(family.outcome, err);
  const std::vector<problems::SizeInterval>& sizes = family.sizes;
  json doc;
  doc["synth_version"] = SYNTH_VERSION;
  doc["config"] = config_to_json(config);
  doc["range"] = {{"from_m", o.from}, {"to_m", o.to}, {"step_m", kStep}};
  doc["adjust"] = problems::adjustments_text(adjust);
  doc["design_height_m"] = reference;
  doc["per_height_optimum"] = optimum_json(design, reference);
  doc["machines_tried"] = family.machines_tried;
  json sj = json::array();
  for (size_t k = 0; k < sizes.size(); ++k) {
    const problems::SizeInterval& s = sizes[k];
    json one = adjustable_json(family.machines[k], heights[s.first], design.cam);
    one["from_m"] = heights[s.first];
    one["to_m"] = heights[s.last];
    sj.push_back(one);
  }
  doc["sizes"] = sj;
  doc["size_count"] = sizes.size();
  doc["drawn"] = family.drawn;
  const std::string text = doc.dump(1) + "\n";
  write_outputs({{"-o", o.output_file, text}, {"--report", o.report_file, o.report_file.empty() ? "" : family_report_html(doc)}},
                {o.config_file});
  if (o.json_stdout) {
    out << text;
    return 0;
  }
  out << sizes.size() << " size" << (sizes.size() == 1 ? "" : "s") << " serve " << o.from << "-" << o.to << " m at 1 cm steps ("
      << problems::adjustments_text(adjust) << ")\n";
  for (size_t k = 0; k < sizes.size(); ++k) {
    const problems::SizeInterval& s = sizes[k];
    out << std::fixed << std::setprecision(2) << "size " << heights[s.first] << "-" << heights[s.last] << " m:\n";
    print_table(family.machines[k], out);
    out.unsetf(std::ios::floatfield);
  }
  return 0;
}

}  // namespace synth
