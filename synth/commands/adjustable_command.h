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

#include "synth/commands/design_command.h"
#include "trainer/adjustable_design.h"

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

// Exit 0: every height passes; 3: some do not (named; the document is
// still written); 2: bad input (nothing written).
int run_adjustable(const AdjustableOptions& o, std::ostream& out, std::ostream& err);
// Exit 0: the family was found (every height of the range served); 3: a
// height no size serves; 2: bad input.
int run_family(const FamilyOptions& o, std::ostream& out, std::ostream& err);

}  // namespace synth
