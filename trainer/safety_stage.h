#pragma once
// The safety stage: the design judged at every instant of its motion and
// for every machine within tolerance (the leg's reach, the knee, the bands,
// the transmission), the drawing dimensions' sensitivities, and where the
// patient's hip may sit. Its document is design.json's "safety".
#include <cstdint>

#include <nlohmann/json.hpp>

#include "problems/linkage/linkage_tolerance.h"
#include "problems/linkage/path_synthesis_problem.h"
#include "problems/machine/hip_window.h"
#include "problems/machine/motion_safety.h"
#include "problems/timing/timing_json.h"

namespace synth {

// The configuration's "tolerance" section.
struct ToleranceOptions {
  double length_m = 0.5e-3;  // +- on every drawing dimension
  int machines = 1000;       // Monte Carlo machines within it
  uint64_t seed = 1;
  // The hip placement the window must hold: a box of +- this about the
  // design position, m (0: the design position itself).
  double hip_box_m = 0.0;
  // The linearized worst case within the tolerance must keep the knee off
  // full extension (else it is reported, and checked but not enforced).
  bool enforce = false;
};
// Throws InputError naming the option.
void validate_tolerance_options(const ToleranceOptions& o);

struct SafetyStage {
  problems::MotionSafety motion;
  problems::ToleranceResult tolerance;
  problems::HipWindow window;
  nlohmann::json doc;
};
SafetyStage safety_stage(const ToleranceOptions& o, const problems::LegConditions& leg,
                         const std::vector<geometry::Point2>& targets, const problems::LinkageState& design,
                         const problems::TimingDocument& timing);

}  // namespace synth
