#pragma once
// The linkage problem of the shipped gait for a patient of height h (m),
// as synth linkage builds it with its defaults.
#include "problems/linkage/path_synthesis_problem.h"
#include "trainer/linkage_stage.h"

namespace synth::problems {

inline SynthesisSpec gait_spec(double height) {
  LinkageStageOptions o;
  o.height_m = height;
  return linkage_spec(o, nullptr);
}

}  // namespace synth::problems
