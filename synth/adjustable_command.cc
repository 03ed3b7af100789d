#include "synth/adjustable_command.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <iomanip>
#include <iostream>
#include <limits>
#include <map>
#include <sstream>

#include "common/input_error.h"
#include "common/number_text.h"
#include "common/option_range.h"
#include "common/units.h"
#include "problems/linkage_json.h"
#include "problems/machine_family.h"
#include "synth/adjustable_report.h"
#include "synth/atomic_file.h"
#include "synth/report_figures.h"

namespace synth {
namespace {

using nlohmann::json;

constexpr int kMaxHeights = 400;
// deg: the solve keeps the hip and knee this far inside their bands, and
// the knee this much further from full extension, than the checks ask: the
// timing stage's fitted crank angles and the cam's simulated motion differ
// from the theta_i slightly, and would carry a joint that is exactly on a
// bound just beyond it.
constexpr double kSolveBandMargin = 0.25;
// The report's drawings of the machine at a setting: one frame (the start
// of the cycle; more would multiply the document's size), and the crank
// angles its footprint is taken over.
constexpr int kDrawingFrames = 1;
constexpr int kDrawingFootprintSamples = 720;
// A family is drawn (each size at its lowest and highest setting) when it
// has at most this many sizes: more is not a product line, and its
// drawings (about 100 KB each) would be most of a large document.
constexpr size_t kMaxDrawnSizes = 10;
// Ipopt iterations per solve of a family's interval: a machine that serves
// an interval is found in tens (9-82 over 1.37-2.13 m with the hip
// setting); one that cannot runs to the limit (1000 iterations of a
// 31-height problem: 4 minutes). A solve stopped here is judged as it stands.
constexpr int kFamilySolveIterations = 200;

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

DesignConfig height_config(const DesignConfig& c, double h, bool quiet) {
  DesignConfig out = c;
  out.linkage.height_m = h;
  out.linkage.quiet = out.timing.quiet = out.cam.quiet = quiet;
  return out;
}

// The linkage stage's bad input at one height, named as synth design names it.
template <typename Body>
auto named_as_design(const DesignConfig& c, Body&& body) {
  try {
    return body();
  } catch (const InputError& e) {
    throw named_by_origin(e, "linkage", c);
  }
}

problems::SynthesisSpec height_spec(const DesignConfig& c, double h) {
  const DesignConfig hc = height_config(c, h, true);
  return named_as_design(hc, [&] { return linkage_spec(design_linkage_options(hc), nullptr); });
}

double band_margin(const std::vector<double>& v, const std::function<double(size_t)>& lo,
                   const std::function<double(size_t)>& hi) {
  double m = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < v.size(); ++i) m = std::min({m, v[i] - lo(i), hi(i) - v[i]});
  return rad_to_deg(m);
}

// The exact stages at one height: the linkage's checks, then (if they pass)
// timing, the machine's one cam (this height's follower profile held
// against it) and simulation, with every check of synth design.
HeightJudgement judge_height(const DesignConfig& config, double h, const problems::LinkageState& state, const CamStage& cam,
                             bool draw) {
  HeightJudgement j;
  j.height = h;
  j.state = state;
  const DesignConfig hc = height_config(config, h, true);
  DesignRun run;
  run.linkage = named_as_design(hc, [&] { return given_linkage_stage(design_linkage_options(hc), state); });
  j.evaluation = run.linkage.result.evaluation;
  const problems::LegConditions& leg = *run.linkage.spec.leg;
  j.hip_margin_deg = band_margin(j.evaluation.hip, [&](size_t i) { return leg.hip_lower(i); },
                                 [&](size_t i) { return leg.hip_upper(i); });
  j.knee_margin_deg = band_margin(j.evaluation.knee, [&](size_t i) { return leg.knee_lower(i); },
                                  [&](size_t i) { return leg.knee_upper(i); });
  if (!j.evaluation.feasible()) {
    j.failure = "stage linkage: " + problems::describe(j.evaluation.violations.front());
    return j;
  }
  j.judged = true;
  std::ostream quiet(nullptr);
  try {
    judge_design(hc, &run, quiet, &cam);
  } catch (const InfeasibleError& e) {
    j.failure = e.what();
  }
  j.checks = run.checks;
  problems::MachineExtent extent;
  if (draw && j.passed() && problems::machine_extent(run.cam.machine, kDrawingFootprintSamples, &extent)) {
    j.drawing = machine_drawing(run.linkage, run.cam, extent, kDrawingFrames);
  }
  return j;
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
    if (!j.drawing.is_null()) one["drawing"] = j.drawing;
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

// The first check missed: by a height's exact stages, or by the solve.
std::string first_failure(const AdjustableResult& r) {
  if (!r.heights.empty()) return r.heights.back().failure;
  for (const problems::LinkageEvaluation& ev : r.solve.evaluations) {
    if (!ev.violations.empty()) return "stage linkage: " + problems::describe(ev.violations.front());
  }
  return "not judged";
}

// The machine's timing is the design's: the degrees its fits chose and
// its cam's direction, whatever the linkage at a height would select.
DesignConfig machine_config(const DesignConfig& c, const DesignRun& design) {
  DesignConfig config = c;
  config.timing.degree = design.timing.timing.degree;
  config.timing.follower_degree = design.timing.follower.fit.degree;
  config.cam.direction = design.cam.spec.cam_direction > 0 ? "ccw" : "cw";
  return config;
}

// The heights judged to pass from the bottom, before the first failure.
size_t passed_prefix(const AdjustableResult& r) {
  size_t k = 0;
  while (k < r.heights.size() && r.heights[k].passed()) ++k;
  return k;
}

// The machine of `r` over its lowest k heights only.
AdjustableResult lowest_heights(const AdjustableResult& r, size_t k) {
  AdjustableResult out;
  out.problem.adjust = r.problem.adjust;
  out.problem.heights.assign(r.problem.heights.begin(), r.problem.heights.begin() + k);
  out.problem.specs.assign(r.problem.specs.begin(), r.problem.specs.begin() + k);
  out.machine.assign(r.machine.begin(), r.machine.begin() + k);
  out.solve = problems::evaluate_adjustable(out.problem, out.machine);
  out.solve.rounds = r.solve.rounds;
  out.solve.status = r.solve.status;
  out.heights.assign(r.heights.begin(), r.heights.begin() + k);
  return out;
}

}  // namespace

bool AdjustableResult::passed() const {
  return !heights.empty() && heights.size() == problem.heights.size() &&
         std::all_of(heights.begin(), heights.end(), [](const HeightJudgement& j) { return j.passed(); });
}

AdjustableResult design_adjustable(const DesignConfig& design_config, const std::vector<double>& heights, unsigned adjust,
                                   problems::AdjustableMachine start, size_t lo, size_t hi, const DesignRun& design,
                                   const AdjustableRun& how, std::ostream& err) {
  const DesignConfig config = machine_config(design_config, design);
  AdjustableResult r;
  r.problem.heights = heights;
  r.problem.adjust = adjust;
  for (double h : heights) {
    r.problem.specs.push_back(height_spec(config, h));
    problems::LegConditions& leg = *r.problem.specs.back().leg;
    const double margin = deg_to_rad(kSolveBandMargin);
    leg.knee_min += margin;
    for (std::vector<double>* sd : {&leg.hip_sd, &leg.knee_sd}) {
      for (double& x : *sd) x = std::max(0.0, x - margin / leg.band_sd);
    }
  }
  if (how.baseline && adjust != problems::kAdjustNone) {
    problems::AdjustableMachine frozen = start;
    r.baseline = problems::solve_adjustable_from(r.problem, lo, hi, true, &frozen, how.solve);
    if (!config.linkage.quiet) {
      err << "  settings only (shape as designed): " << r.baseline->violations << " linkage conditions missed\n";
    }
  }
  r.machine = std::move(start);
  r.solve = problems::solve_adjustable_from(r.problem, lo, hi, false, &r.machine, how.solve);
  if (!config.linkage.quiet) {
    err << "  one machine over " << heights.size() << " heights (" << problems::adjustments_text(adjust)
        << "): " << r.solve.violations << " linkage conditions missed, sum of J/diagonal " << r.solve.objective << "\n";
  }
  // Judged from the bottom even when the solve missed a condition: the
  // heights below the first that fails are served by this machine.
  for (size_t h = 0; h < heights.size(); ++h) {
    const bool end = h == 0 || h + 1 == heights.size();
    r.heights.push_back(judge_height(config, heights[h], r.machine[h], design.cam, how.draw_ends && end));
    if (how.stop_at_failure && !r.heights.back().passed()) break;
  }
  return r;
}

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
  config.linkage.quiet = true;
  // Each size starts from the design scaled to its lowest height and grows
  // upwards, each longer interval solved from the machine of the longest
  // one served so far (same crank angles throughout, so the same cam).
  // Only the plain Eq. 2.16 round and one reweighted round are solved.
  std::map<std::pair<int, int>, AdjustableResult> tried;
  std::map<int, int> longest;  // first -> last of the longest interval served
  AdjustableRun how;
  how.baseline = false;
  how.stop_at_failure = true;
  how.solve.sum_rounds = 1;
  how.solve.max_iterations = kFamilySolveIterations;
  int solves = 0;
  // A machine that serves an interval is kept over one that does not.
  auto record = [&](std::pair<int, int> key, AdjustableResult r) {
    const auto known = tried.find(key);
    if (known == tried.end()) {
      tried.emplace(key, std::move(r));
    } else if (!known->second.passed()) {
      known->second = std::move(r);
    }
  };
  auto served_through = [&](int first, int last) {
    const std::vector<double> sub(heights.begin() + first, heights.begin() + last + 1);
    problems::AdjustableMachine start(sub.size(), problems::scaled_linkage(design.linkage.result.design, heights[first] / reference));
    size_t hi = 0;
    if (longest.count(first)) {
      const problems::AdjustableMachine& known = tried.at({first, longest[first]}).machine;
      hi = known.size() - 1;
      std::copy(known.begin(), known.end(), start.begin());
    }
    AdjustableResult r = design_adjustable(config, sub, adjust, std::move(start), 0, hi, design, how, err);
    const int served = static_cast<int>(passed_prefix(r));  // heights first .. first + served - 1
    if (!o.quiet) {
      err << "  size " << heights[first] << "-" << heights[last] << " m: "
          << (served == last - first + 1 ? std::string("served")
                                         : "not served" + (served ? " (its machine serves " + number_text(heights[first]) + "-" +
                                                                        number_text(heights[first + served - 1]) + " m)"
                                                                  : std::string()))
          << "\n";
    }
    if (served == 0 && first == last) {
      throw InfeasibleError("height " + number_text(heights[first]) + " m is served by no size (" + problems::adjustments_text(adjust) +
                            "): " + first_failure(r));
    }
    const int through = first + served - 1;
    if (served > 0 && (!longest.count(first) || longest[first] < through)) longest[first] = through;
    ++solves;
    if (served > 0 && through < last) record({first, through}, lowest_heights(r, static_cast<size_t>(served)));
    record({first, last}, std::move(r));
    return through;
  };
  const std::vector<problems::SizeInterval> sizes = problems::greedy_cover(static_cast<int>(heights.size()), served_through);
  const bool drawn = sizes.size() <= kMaxDrawnSizes;
  if (drawn) {
    const DesignConfig judged = machine_config(config, design);
    for (const problems::SizeInterval& s : sizes) {
      std::vector<HeightJudgement>& hs = tried.at({s.first, s.last}).heights;
      for (HeightJudgement* j : {&hs.front(), &hs.back()}) {
        if (j->drawing.is_null()) *j = judge_height(judged, j->height, j->state, design.cam, true);
      }
    }
  }
  json doc;
  doc["synth_version"] = SYNTH_VERSION;
  doc["config"] = config_to_json(config);
  doc["range"] = {{"from_m", o.from}, {"to_m", o.to}, {"step_m", kStep}};
  doc["adjust"] = problems::adjustments_text(adjust);
  doc["design_height_m"] = reference;
  doc["per_height_optimum"] = optimum_json(design, reference);
  doc["machines_tried"] = solves;
  json sj = json::array();
  for (const problems::SizeInterval& s : sizes) {
    json one = adjustable_json(tried.at({s.first, s.last}), heights[s.first], design.cam);
    one["from_m"] = heights[s.first];
    one["to_m"] = heights[s.last];
    sj.push_back(one);
  }
  doc["sizes"] = sj;
  doc["size_count"] = sizes.size();
  doc["drawn"] = drawn;
  const std::string text = doc.dump(1) + "\n";
  write_outputs({{"-o", o.output_file, text}, {"--report", o.report_file, o.report_file.empty() ? "" : family_report_html(doc)}},
                {o.config_file});
  if (o.json_stdout) {
    out << text;
    return 0;
  }
  out << sizes.size() << " size" << (sizes.size() == 1 ? "" : "s") << " serve " << o.from << "-" << o.to << " m at 1 cm steps ("
      << problems::adjustments_text(adjust) << ")\n";
  for (const problems::SizeInterval& s : sizes) {
    out << std::fixed << std::setprecision(2) << "size " << heights[s.first] << "-" << heights[s.last] << " m:\n";
    print_table(tried.at({s.first, s.last}), out);
    out.unsetf(std::ios::floatfield);
  }
  return 0;
}

}  // namespace synth
