#pragma once
// One patient of a batch of designs (a height sweep, a patients file).
#include <string>

namespace synth {

// A height (Winter's leg of it) or, when measured, the thigh and shank
// (height then only labels the row).
struct DesignCase {
  double height, thigh, shank;
  bool measured;
  std::string id;  // empty in a height sweep
  // Where the patient's values came from (DesignConfig::origin, set by the
  // caller: a grid's options, a file's line): an InputError naming one of
  // them is this case's failure, not the run's.
  std::string height_origin, thigh_origin, shank_origin;
};

}  // namespace synth
