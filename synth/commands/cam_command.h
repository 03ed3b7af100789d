#pragma once
// `synth cam`: a timing file in, the cam stage's document, drawing and table out.
#include <iosfwd>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "trainer/cam_stage.h"

namespace synth {

struct CamCommandOptions : CamStageOptions {
  std::string dxf_file, csv_file, output_file;
  bool json_stdout = false;
};

// A `synth timing` document (or a design.json) from --timing.
nlohmann::json load_timing_json(const std::string& path);

// "auto" -> unset, else the number (InputError naming --alpha-max).
std::optional<double> parse_alpha_max(const std::string& text);

// Exit status: 0 designed, 3 infeasible (no output file). Throws InputError.
int run_cam(const CamCommandOptions& o, std::ostream& out, std::ostream& err);

}  // namespace synth
