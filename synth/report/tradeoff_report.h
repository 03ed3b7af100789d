#pragma once
// The report page of `synth tradeoff --report`: the front (J against the
// pressure-angle limit and against cam size), the cells and the published
// designs held against them.
#include <string>

#include <nlohmann/json.hpp>

namespace synth {

// `doc`: a whole tradeoff document (input, cells, front, references).
std::string tradeoff_report_html(const nlohmann::json& doc);

}  // namespace synth
