#include "trainer/sweep_similar.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "common/input_error.h"
#include "common/number_text.h"
#include "problems/linkage_evaluation.h"
#include "problems/similar_design.h"
#include "trainer/sweep_continuation.h"

namespace synth {
namespace {

// The class of a patient: thigh / H and shank / H, to 1e-9 (as the grids' values are rounded).
std::pair<long long, long long> proportions(const DesignCase& p) {
  return {std::llround(p.thigh / p.height * 1e9), std::llround(p.shank / p.height * 1e9)};
}

bool same_patient(const DesignCase& a, const DesignCase& b) {
  return a.height == b.height && a.thigh == b.thigh && a.shank == b.shank;
}

DesignRun polished_anchor(const DesignConfig& config, DesignRun run) {
  if (!run.outcome.solved()) return run;
  const LinkageStage& linkage = run.linkage;
  problems::LinkageState design = linkage.result.design;
  std::string status;
  if (!polish_source_design(config, linkage.spec, &design, &status)) return run;
  std::ostringstream quiet;
  DesignRun polished = run_pipeline_from_linkage(
      config, given_linkage_stage(design_linkage_options(config), linkage.spec, linkage.description, design, "polished: " + status),
      quiet);
  if (polished.outcome.solved()) return polished;
  return run;  // the polished design fails an exact stage: the search's stands
}

bool same_state(const problems::LinkageState& a, const problems::LinkageState& b) {
  return a.linkage.p == b.linkage.p && a.linkage.branch == b.linkage.branch && a.theta == b.theta && a.direction == b.direction;
}

// The root's design (`polished`, from the search's `search.design`), then
// the best design of each other basin of its search (ranked_start).
std::vector<problems::LinkageState> basin_designs(const problems::SearchResult& search, const problems::LinkageState& polished) {
  std::vector<problems::LinkageState> out{polished};
  if (search.ranked_start.size() != search.ranked.size()) return out;
  std::vector<int> seen;
  for (size_t k = 0; k < search.ranked.size(); ++k) {
    if (same_state(search.ranked[k], search.design)) seen.push_back(search.ranked_start[k]);
  }
  for (size_t k = 0; k < search.ranked.size(); ++k) {
    if (std::find(seen.begin(), seen.end(), search.ranked_start[k]) != seen.end()) continue;
    seen.push_back(search.ranked_start[k]);
    out.push_back(search.ranked[k]);
  }
  return out;
}

}  // namespace

DesignRun design_from_anchor(const DesignRun& anchor, const DesignConfig& config, std::ostream& err, SimilarOutcome* outcome) {
  const auto searched = [&](SimilarOutcome why) {
    if (outcome) *outcome = why;
    return run_pipeline(config, err);
  };
  std::optional<LinkageProblem> problem = linkage_problem(config);
  if (!problem) return searched(SimilarOutcome::kNotSimilar);  // which reports it as it does for any design
  problems::SynthesisSpec& spec = problem->spec;
  const problems::SynthesisSpec& from = anchor.linkage.spec;
  if (!spec.leg || !from.leg) return searched(SimilarOutcome::kNotSimilar);
  const double factor = (spec.leg->leg.thigh + spec.leg->leg.shank) / (from.leg->leg.thigh + from.leg->leg.shank);
  if (!problems::is_scaled_problem(from, spec, factor)) return searched(SimilarOutcome::kNotSimilar);
  const std::string status = "similar: scaled by " + number_text(factor) + " from the design for thigh " +
                             number_text(from.leg->leg.thigh) + " m, shank " + number_text(from.leg->leg.shank) + " m";
  LinkageStage stage = given_linkage_stage(problem->options, std::move(spec), std::move(problem->description),
                                           problems::scaled_design(anchor.linkage.result.design, factor), status);
  if (!stage.result.found()) return searched(SimilarOutcome::kFailedCheck);
  std::optional<DesignRun> run;
  try {
    run = run_pipeline_from_linkage(config, std::move(stage), err);
  } catch (const InfeasibleError&) {
    // a dead end of an exact stage that no stage made its outcome: searched
  }
  if (!run || !run->outcome.solved()) return searched(SimilarOutcome::kFailedCheck);
  if (outcome) *outcome = SimilarOutcome::kScaled;
  return std::move(*run);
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
  // The root: the class nearest the grid's mean proportions (the first of equals).
  double mean_thigh = 0, mean_shank = 0;
  for (const DesignCase& p : grid) {
    mean_thigh += p.thigh / p.height / static_cast<double>(grid.size());
    mean_shank += p.shank / p.height / static_cast<double>(grid.size());
  }
  size_t root_class = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < classes.size(); ++k) {
    const DesignCase& p = grid[classes[k].second.front()];
    const double d = std::hypot(p.thigh / p.height - mean_thigh, p.shank / p.height - mean_shank);
    if (d < nearest) {
      nearest = d;
      root_class = k;
    }
  }
  std::optional<size_t> root;
  for (size_t k = 0; k < classes.size(); ++k) {
    const auto& [key, members] = classes[k];
    const bool needed =
        std::any_of(mine.begin(), mine.end(), [&, key = key](const DesignCase& p) { return proportions(p) == key; });
    if (!needed && k != root_class) continue;
    if (k == root_class) root = anchors_.size();
    anchors_.push_back({grid[members[(members.size() - 1) / 2]], std::nullopt, nullptr, false});
  }
  if (anchors_.empty()) return;
  const auto design_anchor = [&](Anchor& a, const Anchor* from) {
    try {
      std::ostringstream quiet;
      const DesignConfig config = config_of(a.patient);
      if (from && from->run && from->run->outcome.solved()) {
        if (std::optional<DesignRun> carried = design_across_proportions(from->run->linkage.spec, root_designs_, config, quiet)) {
          a.run = std::move(carried);
          a.continued = true;
          return;
        }
      }
      DesignRun searched = run_pipeline(config, quiet);
      if (!from) root_search_ = searched.linkage.result;
      a.run = polished_anchor(config, std::move(searched));
    } catch (...) {
      a.error = std::current_exception();
    }
  };
  design_anchor(anchors_[*root], nullptr);
  if (anchors_[*root].run && anchors_[*root].run->outcome.solved()) {
    root_designs_ = basin_designs(root_search_, anchors_[*root].run->linkage.result.design);
  }
#pragma omp parallel for schedule(dynamic) num_threads(jobs)
  for (long i = 0; i < static_cast<long>(anchors_.size()); ++i) {
    if (static_cast<size_t>(i) != *root) design_anchor(anchors_[static_cast<size_t>(i)], &anchors_[*root]);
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
    ++(a->continued ? continued_ : searched_);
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
