#pragma once
// The linkage stage: the synthesis problem of a patient (or of target
// points), the search, and the stage's document.
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "common/outcome.h"
#include "problems/gait/ankle_trajectory.h"
#include "problems/linkage/path_synthesis_search.h"

namespace synth {

// The patients synth linkage (and synth design) accepts, m.
constexpr double kMinHeightM = 0.5, kMaxHeightM = 2.5;
constexpr double kMinSegmentM = problems::kMinSegmentLength, kMaxSegmentM = problems::kMaxSegmentLength;
// The default bound on every link and on both pivots' distance from the
// hip, over the patient's height (for a measured leg, the height whose
// Winter leg it is).
constexpr double kMaxSizeOverHeight = 1.2;
// The default reach margin and the largest accepted, m.
constexpr double kDefaultReachMarginM = 0.0, kMaxReachMarginM = 0.05;
std::string height_range();   // "must be between 0.5 and 2.5 m" (kept with the constants)
std::string segment_range();  // "must be between 0.1 and 1.0 m"
// A measured leg is the leg of a patient within the heights (thigh + shank
// over Winter's 0.491 H): an InputError naming `field` otherwise.
void require_leg_of_a_patient(const geometry::LegLengths& leg, const std::string& field);

struct LinkageStageOptions {
  std::optional<double> height_m, thigh_m, shank_m;
  std::string gait_file;    // JSON or CSV; empty: the embedded table
  std::string points_file;  // CSV x,y; replaces the gait path
  bool open_path = false;
  uint64_t seed = 1;
  int starts = 100;
  int refine = 4;
  double min_transmission_deg = 30.0;
  double band_sd = 1.0;
  double knee_margin_deg = 0.5;  // the knee is kept this far from full extension
  // The ankle is kept this far inside thigh + shank at every crank angle, m.
  double reach_margin_m = kDefaultReachMarginM;
  std::string pivot_region = "any";
  // Largest range of the crank's timing lag (deg): the follower amplitude a
  // timing cam must produce; <= 0: no limit.
  double max_lag_range_deg = 0.0;
  // Bound on every link and on both fixed pivots' distance from the hip
  // (from the path's centre for points_file), m; unset: kMaxSizeOverHeight
  // H (10x the targets' bounding-box diagonal for points_file).
  std::optional<double> max_size_m;
  problems::Objective objective = problems::Objective::kDistance;
  solvers::Backend backend = solvers::Backend::kCeres;
  // Design the linkage for its cam (synth design, from the cam section):
  // the proxy's conditions become constraints of the linkage problem.
  bool cam_aware = false;
  // Fourier degree of the timing fit the proxy assumes; unset: the most the
  // gait samples carry ((n - 1) / 2, 24 for the shipped table).
  std::optional<int> cam_harmonics;
  std::optional<problems::CamProxy> cam;  // set by the design pipeline when cam_aware
  // The drawing dimensions' tolerance the linkage is designed for (m; 0:
  // none), set by the design pipeline when tolerance.enforce.
  double reach_tolerance_m = 0.0;
  bool quiet = false;  // no progress on the error stream
};

// Builds the synthesis problem from the options; throws InputError.
problems::SynthesisSpec linkage_spec(const LinkageStageOptions& o, std::string* description);

// The search settings of the options (no progress reporting).
problems::SearchOptions search_options(const LinkageStageOptions& o);

// Solved when every knee band clears the knee margin; else infeasible at
// check knee_band (the band's top at that gait sample and the margin, rad,
// as a linkage Violation has them): no linkage can meet the request.
Outcome leg_band_outcome(const problems::SynthesisSpec& spec);

// The linkage stage: the search and its JSON document. Its outcome is the
// search's (result.outcome); or infeasible with no search when the knee
// bands rule every design out, or when no start of the search could be
// placed on the targets (doc unset in both).
struct LinkageStage {
  Outcome outcome;
  nlohmann::json doc;
  problems::SynthesisSpec spec;
  problems::SearchResult result;
  std::string description;
  // The search ran (result and doc are set), whatever it found.
  bool searched() const { return !doc.is_null(); }
};
LinkageStage linkage_stage(const LinkageStageOptions& o, std::ostream& err);
// The stage of a given design (no search) for `spec`: its exact evaluation
// and document, as if the search had found it, `status` saying how it was
// made; or for the spec of the options.
LinkageStage given_linkage_stage(const LinkageStageOptions& o, problems::SynthesisSpec spec, std::string description,
                                 const problems::LinkageState& design, const std::string& status);
LinkageStage given_linkage_stage(const LinkageStageOptions& o, const problems::LinkageState& design);
// The stage of a given result for `spec` (the search's, or a design made
// otherwise): its document as linkage_stage writes it.
LinkageStage linkage_stage_of(const LinkageStageOptions& o, problems::SynthesisSpec spec, std::string description,
                              problems::SearchResult result);
// Makes `design` (or result.ranked[k]) the stage's design, evaluated
// against the stage's spec, and its document's.
void select_design(LinkageStage* stage, const problems::LinkageState& design);
void select_ranked_design(LinkageStage* stage, size_t k);

}  // namespace synth
