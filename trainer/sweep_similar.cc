#include "trainer/sweep_similar.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <utility>

#include "common/number_text.h"
#include "problems/linkage_evaluation.h"
#include "problems/similar_design.h"

namespace synth {
namespace {

// The class of a patient: thigh / H and shank / H, to 1e-9 (as the grids' values are rounded).
std::pair<long long, long long> proportions(const DesignCase& p) {
  return {std::llround(p.thigh / p.height * 1e9), std::llround(p.shank / p.height * 1e9)};
}

bool same_patient(const DesignCase& a, const DesignCase& b) {
  return a.height == b.height && a.thigh == b.thigh && a.shank == b.shank;
}

// The linkage stage of a design made here (scaled or polished), not by the search.
LinkageStage stage_of(const LinkageStageOptions& options, problems::SynthesisSpec spec, std::string description,
                      const problems::LinkageState& design, const std::string& status) {
  problems::SearchResult result;
  result.design = design;
  result.evaluation = problems::evaluate_linkage(spec, design);
  result.outcome = problems::linkage_outcome(result.evaluation);
  result.feasible_designs = result.found() ? 1 : 0;
  result.ranked = {design};
  result.solver_status = status;
  return linkage_stage_of(options, std::move(spec), std::move(description), std::move(result));
}

// Every other design of an anchor's class is the anchor's scaled, so the
// anchor's J is taken further down than the search takes it (which stops
// where a round gains less than 1e-5: J / H then varies by about 1e-5
// between heights): rounds that gain more than 1e-9 are kept.
constexpr int kAnchorPolishRounds = 40;
constexpr double kAnchorPolishGain = 1e-9;

DesignRun polished_anchor(const DesignConfig& config, DesignRun run) {
  if (config.linkage.objective != problems::Objective::kSum || !run.outcome.solved()) return run;
  const LinkageStage& linkage = run.linkage;
  problems::LinkageState design = linkage.result.design;
  std::string status;
  const solvers::Backend backend = linkage.spec.cam ? solvers::Backend::kIpopt : config.linkage.backend;
  if (!problems::polish_sum_of_distances(linkage.spec, backend, kAnchorPolishRounds, kAnchorPolishGain, &design, &status)) {
    return run;
  }
  std::ostringstream quiet;
  DesignRun polished = run_pipeline_from_linkage(
      config, stage_of(design_linkage_options(config), linkage.spec, linkage.description, design, "polished: " + status), quiet);
  if (polished.outcome.solved()) return polished;
  return run;  // the polished design fails an exact stage: the search's stands
}

}  // namespace

DesignRun design_from_anchor(const DesignRun& anchor, const DesignConfig& config, std::ostream& err, SimilarOutcome* outcome) {
  const auto searched = [&](SimilarOutcome why) {
    if (outcome) *outcome = why;
    return run_pipeline(config, err);
  };
  LinkageStageOptions options;
  problems::SynthesisSpec spec;
  std::string description;
  try {
    options = design_linkage_options(config);
    spec = linkage_spec(options, &description);
  } catch (const std::exception&) {
    return searched(SimilarOutcome::kNotSimilar);  // which reports it as it does for any design
  }
  const problems::SynthesisSpec& from = anchor.linkage.spec;
  if (!spec.leg || !from.leg) return searched(SimilarOutcome::kNotSimilar);
  const double factor = (spec.leg->leg.thigh + spec.leg->leg.shank) / (from.leg->leg.thigh + from.leg->leg.shank);
  if (!problems::is_scaled_problem(from, spec, factor)) return searched(SimilarOutcome::kNotSimilar);
  const std::string status = "similar: scaled by " + number_text(factor) + " from the design for thigh " +
                             number_text(from.leg->leg.thigh) + " m, shank " + number_text(from.leg->leg.shank) + " m";
  LinkageStage stage = stage_of(options, std::move(spec), std::move(description),
                                problems::scaled_design(anchor.linkage.result.design, factor), status);
  if (!stage.result.found()) return searched(SimilarOutcome::kFailedCheck);
  DesignRun run = run_pipeline_from_linkage(config, std::move(stage), err);
  if (!run.outcome.solved()) return searched(SimilarOutcome::kFailedCheck);
  if (outcome) *outcome = SimilarOutcome::kScaled;
  return run;
}

SweepAnchors::SweepAnchors(const std::vector<DesignCase>& grid, const std::vector<DesignCase>& mine,
                           const std::function<DesignConfig(const DesignCase&)>& config_of, int jobs) {
  std::vector<std::pair<std::pair<long long, long long>, std::vector<size_t>>> classes;
  for (size_t i = 0; i < grid.size(); ++i) {
    const auto key = proportions(grid[i]);
    auto c = std::find_if(classes.begin(), classes.end(), [&](const auto& x) { return x.first == key; });
    if (c == classes.end()) c = classes.insert(classes.end(), {key, {}});
    c->second.push_back(i);
  }
  for (const auto& [key, members] : classes) {
    const bool needed =
        std::any_of(mine.begin(), mine.end(), [&, k = key](const DesignCase& p) { return proportions(p) == k; });
    if (needed) anchors_.push_back({grid[members[(members.size() - 1) / 2]], std::nullopt, nullptr});
  }
#pragma omp parallel for schedule(dynamic) num_threads(jobs)
  for (long i = 0; i < static_cast<long>(anchors_.size()); ++i) {
    Anchor& a = anchors_[static_cast<size_t>(i)];
    try {
      std::ostringstream quiet;
      const DesignConfig config = config_of(a.patient);
      a.run = polished_anchor(config, run_pipeline(config, quiet));
    } catch (...) {
      a.error = std::current_exception();
    }
  }
}

const SweepAnchors::Anchor* SweepAnchors::anchor_of(const DesignCase& p) const {
  const auto key = proportions(p);
  for (const Anchor& a : anchors_) {
    if (proportions(a.patient) == key) return &a;
  }
  return nullptr;
}

DesignRun SweepAnchors::design(const DesignCase& p, const DesignConfig& config, std::ostream& err) const {
  const Anchor* a = anchor_of(p);
  if (a && same_patient(a->patient, p)) {
    if (a->error) std::rethrow_exception(a->error);
    ++(a->run->outcome.solved() ? scaled_ : searched_);
    return *a->run;
  }
  if (!a || !a->run || !a->run->outcome.solved()) {
    ++searched_;
    return run_pipeline(config, err);
  }
  SimilarOutcome outcome = SimilarOutcome::kScaled;
  try {
    DesignRun run = design_from_anchor(*a->run, config, err, &outcome);
    ++(outcome == SimilarOutcome::kScaled ? scaled_ : searched_);
    return run;
  } catch (...) {
    ++searched_;  // the search's own bad input
    throw;
  }
}

}  // namespace synth
