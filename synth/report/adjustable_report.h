#pragma once
// The report pages of `synth adjustable --report` and `synth family
// --report`, built from the command's JSON document alone: J / H and the
// hip and knee band margins against height beside the per-height optimum,
// the settings against height and as the table a clinician sets the machine
// by; for one machine also its drawing at the lowest and highest setting
// and the failed checks, for a family the sizes' height intervals.
#include <string>

#include <nlohmann/json.hpp>

namespace synth {

// `doc`: the document of synth adjustable (machine, heights, per_height_optimum, ...).
std::string adjustable_report_html(const nlohmann::json& doc);
// `doc`: the document of synth family (sizes, per_height_optimum, ...).
std::string family_report_html(const nlohmann::json& doc);

}  // namespace synth
