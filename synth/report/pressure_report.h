#pragma once
// The report page of `synth sweep pressure --report`: cam size, maximum
// pressure angle and curvature against alpha_max for each direction
// (dissertation Table 3.6 as plots), and the table.
#include <string>

#include <nlohmann/json.hpp>

namespace synth {

// `sweep`: the pressure sweep document (synth_version, input, rows).
std::string pressure_report_html(const nlohmann::json& sweep);

}  // namespace synth
