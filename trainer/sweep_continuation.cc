#include "trainer/sweep_continuation.h"

#include <algorithm>
#include <cmath>
#include <exception>

#include "common/input_error.h"
#include "common/number_text.h"
#include "problems/linkage/design_continuation.h"
#include "problems/linkage/linkage_evaluation.h"
#include "problems/linkage/path_synthesis_search.h"
#include "problems/linkage/similar_design.h"

namespace synth {
namespace {

// The walk's first steps move the thigh's share of the leg by at most
// this; a step that misses is halved up to three times, as the cam walk's.
constexpr double kShareStep = 0.01;
constexpr int kShareHalvings = 3;
constexpr int kShareRescreens = 4;
constexpr int kShareStepIterations = 80;
// A walk's objective ranks the basins only roughly (at thigh / H 0.255,
// shank / H 0.236 two basins' walks differ in J by 3.7 % and their
// polished designs by 1 % the other way): every walk within this factor of
// the best is polished before they are ranked.
constexpr double kPolishedWalks = 1.10;

// The value the objective ranks designs by: J, or Eq. 2.16's mean square.
double ranked_value(problems::Objective objective, const problems::LinkageEvaluation& ev) {
  return objective == problems::Objective::kSum ? ev.sum_distance : ev.mean_square_distance;
}

}  // namespace

std::optional<DesignRun> design_across_proportions(const problems::SynthesisSpec& from_spec,
                                                   const std::vector<problems::LinkageState>& from_designs,
                                                   const DesignConfig& config, std::ostream& err) {
  const problems::Objective objective = config.linkage.objective;
  if (!from_spec.leg || from_designs.empty() || objective == problems::Objective::kJoints) return std::nullopt;
  const std::optional<LinkageProblem> target = linkage_problem(config);
  if (!target || !target->spec.leg) return std::nullopt;
  const geometry::LegLengths a = from_spec.leg->leg, b = target->spec.leg->leg;
  const double factor = (b.thigh + b.shank) / (a.thigh + a.shank);
  LinkageStageOptions walk = target->options;
  walk.height_m.reset();
  const auto spec_at = [&](double t) {
    walk.thigh_m = factor * a.thigh + (b.thigh - factor * a.thigh) * t;
    walk.shank_m = factor * a.shank + (b.shank - factor * a.shank) * t;
    std::string unused;
    return linkage_spec(walk, &unused);
  };
  // Only the leg may differ: the walk's first problem is from's scaled.
  try {
    if (!problems::is_scaled_problem(from_spec, spec_at(0.0), factor)) return std::nullopt;
  } catch (const std::exception&) {
    return std::nullopt;
  }
  problems::ContinuationOptions o;
  const double share_change = std::abs(b.thigh / (b.thigh + b.shank) - a.thigh / (a.thigh + a.shank));
  o.steps = std::max(1, static_cast<int>(std::ceil(share_change / kShareStep)));
  o.max_halvings = kShareHalvings;
  o.rescreens = kShareRescreens;
  o.max_iterations = kShareStepIterations;
  o.backend = solvers::Backend::kIpopt;
  o.towards_sum = objective == problems::Objective::kSum;
  struct Walked {
    double value;
    size_t source;
    problems::LinkageState design;
    int steps = 0;           // taken, halved ones included
    std::string status;      // of the walk's last solve
    std::string polished;    // of the polish's last kept solve
  };
  std::vector<Walked> arrived;
  for (size_t k = 0; k < from_designs.size(); ++k) {
    Walked w{0, k, problems::scaled_design(from_designs[k], factor), 0, "", ""};
    o.on_step = [&w](double, const problems::SynthesisSpec&, const problems::LinkageState&) { ++w.steps; };
    try {
      if (!problems::continue_design(spec_at, o, &w.design, &w.status)) continue;
    } catch (const std::exception&) {
      continue;  // a leg between the two that the stage refuses
    }
    const problems::LinkageEvaluation ev = problems::evaluate_linkage(target->spec, w.design);
    if (!ev.feasible()) continue;
    w.value = ranked_value(objective, ev);
    arrived.push_back(std::move(w));
  }
  std::stable_sort(arrived.begin(), arrived.end(), [](const Walked& x, const Walked& y) { return x.value < y.value; });
  if (!arrived.empty()) {
    const double cut = kPolishedWalks * arrived.front().value;
    arrived.erase(std::remove_if(arrived.begin(), arrived.end(), [&](const Walked& w) { return w.value > cut; }), arrived.end());
  }
  if (objective == problems::Objective::kSum) {
    for (Walked& w : arrived) {
      polish_sum_for(config, target->spec, problems::kSearchPolishRounds, problems::kSearchPolishGain, &w.design, &w.polished);
      w.value = problems::evaluate_linkage(target->spec, w.design).sum_distance;
    }
    std::stable_sort(arrived.begin(), arrived.end(), [](const Walked& x, const Walked& y) { return x.value < y.value; });
  }
  for (const Walked& w : arrived) {
    const std::string how = "carried from design " + std::to_string(w.source + 1) + " for thigh " + number_text(a.thigh) +
                            " m, shank " + number_text(a.shank) + " m (scaled by " + number_text(factor) + ", " +
                            std::to_string(w.steps) + " steps): " + w.status + (w.polished.empty() ? "" : "; polished: " + w.polished);
    try {
      DesignRun run = run_pipeline_from_linkage(
          config, given_linkage_stage(target->options, target->spec, target->description, w.design, how), err);
      if (run.outcome.solved()) return run;
    } catch (const InfeasibleError&) {
      // a dead end of an exact stage that no stage made its outcome: the next design, or the search
    }
  }
  return std::nullopt;
}

}  // namespace synth
