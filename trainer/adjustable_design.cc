#include "trainer/adjustable_design.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <ostream>
#include <utility>

#include "common/input_error.h"
#include "common/number_text.h"
#include "common/units.h"
#include "problems/linkage/linkage_evaluation.h"

namespace synth {
namespace {

// deg: the solve keeps the hip and knee this far inside their bands, and
// the knee this much further from full extension, than the checks ask: the
// timing stage's fitted crank angles and the cam's simulated motion differ
// from the theta_i slightly, and would carry a joint that is exactly on a
// bound just beyond it.
constexpr double kSolveBandMargin = 0.25;
// The crank angles the footprint of a machine kept for drawing is taken over.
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

problems::SynthesisSpec height_spec(const DesignConfig& c, double h) {
  const DesignConfig hc = height_config(c, h, true);
  return named_by_origin_in("linkage", hc, [&] { return linkage_spec(design_linkage_options(hc), nullptr); });
}

double band_margin(const std::vector<double>& v, const std::function<double(size_t)>& lo,
                   const std::function<double(size_t)>& hi) {
  double m = std::numeric_limits<double>::infinity();
  for (size_t i = 0; i < v.size(); ++i) m = std::min({m, v[i] - lo(i), hi(i) - v[i]});
  return rad_to_deg(m);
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

DesignConfig height_config(const DesignConfig& c, double h, bool quiet) {
  DesignConfig out = c;
  out.linkage.height_m = h;
  out.linkage.quiet = out.timing.quiet = out.cam.quiet = quiet;
  return out;
}

DesignConfig machine_config(const DesignConfig& c, const DesignRun& design) {
  DesignConfig config = c;
  config.timing.degree = design.timing.timing.degree;
  config.timing.follower_degree = design.timing.follower.fit.degree;
  config.cam.direction = design.cam.spec.cam_direction > 0 ? "ccw" : "cw";
  return config;
}

HeightJudgement judge_height(const DesignConfig& config, double h, const problems::LinkageState& state, const CamStage& cam,
                             bool draw) {
  HeightJudgement j;
  j.height = h;
  j.state = state;
  const DesignConfig hc = height_config(config, h, true);
  DesignRun run;
  run.linkage = named_by_origin_in("linkage", hc, [&] { return given_linkage_stage(design_linkage_options(hc), state); });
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
  judge_design(hc, &run, quiet, &cam);
  if (!run.outcome.solved()) j.failure = run.outcome.reason;
  j.checks = run.checks;
  problems::MachineExtent extent;
  if (draw && j.passed() && problems::machine_extent(run.cam.machine, kDrawingFootprintSamples, &extent)) {
    j.drawn = std::make_shared<const MachineAtSetting>(MachineAtSetting{std::move(run.linkage), std::move(run.cam), extent});
  }
  return j;
}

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

// The first check missed: by a height's exact stages, or by the solve.
std::string first_failure(const AdjustableResult& r) {
  if (!r.heights.empty()) return r.heights.back().failure;
  for (const problems::LinkageEvaluation& ev : r.solve.evaluations) {
    if (!ev.violations.empty()) return "stage linkage: " + problems::describe(ev.violations.front());
  }
  return "not judged";
}

Family design_family(const DesignConfig& config, const std::vector<double>& heights, unsigned adjust, const DesignRun& design,
                     double reference, bool quiet, std::ostream& err) {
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
  std::string unserved;  // why the first height no size serves is not served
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
    if (!quiet) {
      err << "  size " << heights[first] << "-" << heights[last] << " m: "
          << (served == last - first + 1 ? std::string("served")
                                         : "not served" + (served ? " (its machine serves " + number_text(heights[first]) + "-" +
                                                                        number_text(heights[first + served - 1]) + " m)"
                                                                  : std::string()))
          << "\n";
    }
    if (served == 0 && first == last) {
      unserved = "height " + number_text(heights[first]) + " m is served by no size (" + problems::adjustments_text(adjust) +
                 "): " + first_failure(r);
    }
    const int through = first + served - 1;
    if (served > 0 && (!longest.count(first) || longest[first] < through)) longest[first] = through;
    ++solves;
    if (served > 0 && through < last) record({first, through}, lowest_heights(r, static_cast<size_t>(served)));
    record({first, last}, std::move(r));
    return through;
  };
  problems::SizeCover cover = problems::greedy_cover(static_cast<int>(heights.size()), served_through);
  Family family;
  family.machines_tried = solves;
  if (!cover.outcome.solved()) {
    family.outcome = unserved.empty() ? cover.outcome : Outcome::infeasible(unserved);
    return family;
  }
  family.sizes = std::move(cover.sizes);
  family.drawn = family.sizes.size() <= kMaxDrawnSizes;
  for (const problems::SizeInterval& s : family.sizes) family.machines.push_back(tried.at({s.first, s.last}));
  if (family.drawn) {
    const DesignConfig judged = machine_config(config, design);
    for (AdjustableResult& m : family.machines) {
      for (HeightJudgement* j : {&m.heights.front(), &m.heights.back()}) {
        if (!j->drawn) *j = judge_height(judged, j->height, j->state, design.cam, true);
      }
    }
  }
  return family;
}

}  // namespace synth
