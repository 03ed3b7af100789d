#pragma once
// The report page of a sweep (`synth sweep heights --report`): the key
// numbers of every design against the swept variable, and the table.
#include <string>

#include <nlohmann/json.hpp>

namespace synth {

// `sweep`: the sweep document (synth_version, input, columns, rows).
std::string sweep_report_html(const nlohmann::json& sweep);

}  // namespace synth
