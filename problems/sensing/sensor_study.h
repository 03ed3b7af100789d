#pragma once
// The accelerometer study of `synth sensors`: the calf and thigh angle
// uncertainty (problems/sensing/sensor_error.h) at every separation and precision
// asked for, and optionally the best placement (problems/sensing/sensor_placement.h)
// at the largest precision against the widest separation.
#include <functional>
#include <string>
#include <vector>

#include "problems/sensing/sensor_error.h"
#include "problems/sensing/sensor_placement.h"

namespace synth::problems {

struct SeparatedSetup {
  double separation = 0;  // m: between the two accelerometers of each segment
  PedallingSetup setup;
};

struct SensorStudyOptions {
  std::vector<double> precision_percent;
  bool calf = true, thigh = true;
  SensorErrorOptions error;     // everything but the precision, which each row sets
  bool optimize_placement = false;
  PlacementOptions placement;   // margins, band, minimum separation, seed; the study sets segment and error
};

struct SensorErrorRow {
  double precision_percent = 0, separation = 0;
  std::string segment;  // calf | thigh
  SegmentError error;
  std::vector<double> crank_deg;  // the cycle the error curves are sampled on
};

struct PlacementRow {
  double precision_percent = 0;
  double reference_separation = 0;  // m: the thesis's placement compared with
  double separation = 0;            // m: |r2 - r1| of the placement found
  Placement placement;
};

struct SensorStudy {
  Outcome outcome;  // the first placement's that was not solved, if any
  std::vector<SensorErrorRow> errors;  // by separation, then precision, then segment
  std::vector<PlacementRow> placements;
};

// `setups` in order of separation (at least one); `progress` is told each step before it runs.
SensorStudy sensor_study(const std::vector<SeparatedSetup>& setups, const SensorStudyOptions& options,
                         const std::function<void(const std::string& step)>& progress = {});

}  // namespace synth::problems
