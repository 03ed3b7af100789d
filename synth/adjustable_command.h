#pragma once
// `synth adjustable`: one machine (linkage shape and timing, hence one cam)
// with per-height settings of its adjustments, for a range of patient
// heights, each height judged by the exact stages and checks of
// `synth design`. `synth family`: the fewest such machines (sizes) that
// serve a range at 1 cm steps.
#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "problems/adjustable_machine.h"
#include "synth/design_command.h"

namespace synth {

// What synth adjustable and synth family share.
struct MachineRangeOptions {
  std::optional<double> nominal;  // m: the height the one design is made at; default the middle of the range
  std::string adjust = "hip";
  std::string config_file;
  std::vector<std::string> settings;
  std::string output_file;
  std::string report_file;  // the HTML page of the document
  bool json_stdout = false;
  bool quiet = false;
};

struct AdjustableOptions : MachineRangeOptions {
  std::optional<double> from, to;
  double step = 0.01;
};

struct FamilyOptions : MachineRangeOptions {
  double from = 1.37, to = 2.13;
};

// One height of an adjustable machine, judged by the exact stages.
struct HeightJudgement {
  double height = 0;
  problems::LinkageState state;            // the machine with this height's settings
  problems::LinkageEvaluation evaluation;  // exact
  double hip_margin_deg = 0, knee_margin_deg = 0;  // least distance inside the bands (negative: outside)
  std::vector<DesignCheck> checks;
  std::string failure;  // the first check missed; empty if every check passed
  nlohmann::json drawing;  // machine_drawing() of this height's machine when asked for (it passed); else null
  bool judged = false;  // the exact stages ran (not when a linkage check already fails)
  bool passed() const { return judged && failure.empty(); }
};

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
  bool draw_ends = false;  // draw the machine at the lowest and highest height
};
AdjustableResult design_adjustable(const DesignConfig& config, const std::vector<double>& heights, unsigned adjust,
                                   problems::AdjustableMachine start, size_t lo, size_t hi, const DesignRun& design,
                                   const AdjustableRun& how, std::ostream& err);

// Exit 0: every height passes; 3: some do not (named; the document is
// still written); 2: bad input (nothing written).
int run_adjustable(const AdjustableOptions& o, std::ostream& out, std::ostream& err);
// Exit 0: the family was found (every height of the range served); 3: a
// height no size serves; 2: bad input.
int run_family(const FamilyOptions& o, std::ostream& out, std::ostream& err);

}  // namespace synth
