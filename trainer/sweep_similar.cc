#include "trainer/sweep_similar.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <utility>

#include "common/input_error.h"
#include "common/number_text.h"
#include "problems/linkage/linkage_evaluation.h"
#include "problems/linkage/similar_design.h"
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

// Every other design of an anchor's class is the anchor's scaled (and the
// root's designs are carried), so a searched anchor's J is taken further
// down than the search takes it (which stops where a round gains less than
// 1e-5: J / H then varies by about 1e-5 between heights): rounds that gain
// more than 1e-9 are kept.
constexpr int kAnchorPolishRounds = 40;
constexpr double kAnchorPolishGain = 1e-9;

DesignRun polished_anchor(const DesignConfig& config, DesignRun run) {
  if (!run.outcome.solved()) return run;
  const LinkageStage& linkage = run.linkage;
  problems::LinkageState design = linkage.result.design;
  std::string status;
  if (!polish_sum_for(config, linkage.spec, kAnchorPolishRounds, kAnchorPolishGain, &design, &status)) return run;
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

// The class (an index into `classes`, each a list of indices into `grid`)
// whose proportions are nearest the grid's mean thigh / H and shank / H;
// the first of equals.
size_t nearest_to_mean(const std::vector<DesignCase>& grid, const std::vector<std::vector<size_t>>& classes) {
  double mean_thigh = 0, mean_shank = 0;
  for (const DesignCase& p : grid) {
    mean_thigh += p.thigh / p.height / static_cast<double>(grid.size());
    mean_shank += p.shank / p.height / static_cast<double>(grid.size());
  }
  size_t best = 0;
  double nearest = std::numeric_limits<double>::infinity();
  for (size_t k = 0; k < classes.size(); ++k) {
    const DesignCase& p = grid[classes[k].front()];
    const double d = std::hypot(p.thigh / p.height - mean_thigh, p.shank / p.height - mean_shank);
    if (d < nearest) {
      nearest = d;
      best = k;
    }
  }
  return best;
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
  std::vector<std::pair<long long, long long>> keys;
  std::vector<std::vector<size_t>> classes;
  for (size_t i = 0; i < grid.size(); ++i) {
    const auto key = proportions(grid[i]);
    const size_t c = static_cast<size_t>(std::find(keys.begin(), keys.end(), key) - keys.begin());
    if (c == keys.size()) {
      keys.push_back(key);
      classes.emplace_back();
    }
    classes[c].push_back(i);
  }
  if (classes.empty()) return;
  const size_t root_class = nearest_to_mean(grid, classes);
  size_t root = 0;
  for (size_t k = 0; k < classes.size(); ++k) {
    const bool needed = std::any_of(mine.begin(), mine.end(), [&](const DesignCase& p) { return proportions(p) == keys[k]; });
    if (!needed && k != root_class) continue;
    if (k == root_class) root = anchors_.size();
    anchors_.push_back({grid[classes[k][(classes[k].size() - 1) / 2]], std::nullopt, nullptr, false});
  }
  // The root is searched; `search` gets its search's result.
  const auto searched = [&](Anchor& a, problems::SearchResult* search) {
    try {
      std::ostringstream quiet;
      const DesignConfig config = config_of(a.patient);
      DesignRun run = run_pipeline(config, quiet);
      if (search) *search = run.linkage.result;
      a.run = polished_anchor(config, std::move(run));
    } catch (...) {
      a.error = std::current_exception();
    }
  };
  problems::SearchResult root_search;
  searched(anchors_[root], &root_search);
  const std::optional<DesignRun>& from = anchors_[root].run;
  // The sources every other anchor is carried from: the root's design, then
  // the best of each other basin of its search.
  std::vector<problems::LinkageState> sources;
  if (from && from->outcome.solved()) sources = basin_designs(root_search, from->linkage.result.design);
#pragma omp parallel for schedule(dynamic) num_threads(jobs)
  for (long i = 0; i < static_cast<long>(anchors_.size()); ++i) {
    if (static_cast<size_t>(i) == root) continue;
    Anchor& a = anchors_[static_cast<size_t>(i)];
    if (!sources.empty()) {
      try {
        std::ostringstream quiet;
        if (std::optional<DesignRun> carried = design_across_proportions(from->linkage.spec, sources, config_of(a.patient), quiet)) {
          a.run = std::move(carried);
          a.continued = true;
          continue;
        }
      } catch (...) {
        // the search below meets the same configuration and reports it
      }
    }
    searched(a, nullptr);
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
