#pragma once
// One machine (linkage shape and timing, hence one cam) with per-height
// settings of its adjustments for a range of patient heights, each height
// judged by the exact stages and checks of the design pipeline; and the
// fewest such machines (sizes) that serve a range.
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "common/outcome.h"
#include "problems/machine/adjustable_machine.h"
#include "problems/machine/machine_extent.h"
#include "problems/machine/machine_family.h"
#include "trainer/pipeline.h"

namespace synth {

// The configuration at height h (its stages quiet or not).
DesignConfig height_config(const DesignConfig& c, double h, bool quiet);
// The machine's timing is the design's: the degrees its fits chose and
// its cam's direction, whatever the linkage at a height would select.
DesignConfig machine_config(const DesignConfig& c, const DesignRun& design);

// The machine at one setting, as judged: what a drawing of it needs.
struct MachineAtSetting {
  LinkageStage linkage;
  CamStage cam;
  problems::MachineExtent extent;
};

// One height of an adjustable machine, judged by the exact stages.
struct HeightJudgement {
  double height = 0;
  problems::LinkageState state;            // the machine with this height's settings
  problems::LinkageEvaluation evaluation;  // exact
  double hip_margin_deg = 0, knee_margin_deg = 0;  // least distance inside the bands (negative: outside)
  std::vector<DesignCheck> checks;
  std::string failure;  // the first check missed; empty if every check passed
  std::shared_ptr<const MachineAtSetting> drawn;  // when asked for (and it passed); else null
  bool judged = false;  // the exact stages ran (not when a linkage check already fails)
  bool passed() const { return judged && failure.empty(); }
};

// The exact stages at one height: the linkage's checks, then (if they pass)
// timing, the machine's one cam (this height's follower profile held
// against it) and simulation, with every check of the design; with `draw`,
// the machine as judged, for its drawing.
HeightJudgement judge_height(const DesignConfig& config, double h, const problems::LinkageState& state, const CamStage& cam,
                             bool draw);

// A machine over heights: solved by continuation from `start`, whose
// states lo..hi are known (the design's linkage, or it scaled, or a machine
// solved for part of the range; its timing and cam are `design`'s), and
// judged height by height (up to the first failure with stop_at_failure).
struct AdjustableResult {
  problems::AdjustableProblem problem;
  problems::AdjustableMachine machine;
  problems::AdjustableSolve solve;
  std::optional<problems::AdjustableSolve> baseline;  // settings only, the start's shape
  std::vector<HeightJudgement> heights;
  bool passed() const;
};
struct AdjustableRun {
  bool baseline = true;
  bool stop_at_failure = false;
  problems::AdjustableSolveOptions solve;
  bool draw_ends = false;  // keep the machine at the lowest and highest height for drawing
};
AdjustableResult design_adjustable(const DesignConfig& config, const std::vector<double>& heights, unsigned adjust,
                                   problems::AdjustableMachine start, size_t lo, size_t hi, const DesignRun& design,
                                   const AdjustableRun& how, std::ostream& err);
// The first check missed: by a height's exact stages, or by the solve.
std::string first_failure(const AdjustableResult& r);

// The fewest sizes serving `heights` (ascending, 1 cm apart), each a
// machine of the design at `reference` (a run that passed) scaled to its
// lowest height and solved with the `adjust` settings over its interval.
// Infeasible when a height is served by no size (the reason says which and
// why). Progress on `err` unless quiet.
struct Family {
  Outcome outcome;
  std::vector<problems::SizeInterval> sizes;
  std::vector<AdjustableResult> machines;  // one per size, its interval's heights
  int machines_tried = 0;
  bool drawn = false;  // each size's lowest and highest setting kept for drawing (few enough sizes)
};
Family design_family(const DesignConfig& config, const std::vector<double>& heights, unsigned adjust, const DesignRun& design,
                     double reference, bool quiet, std::ostream& err);

}  // namespace synth
