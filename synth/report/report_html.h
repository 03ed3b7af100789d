#pragma once
// The self-contained report page of a design: the charting library, the
// design's data and the page's own script inline, nothing fetched.
#include <string>

#include <nlohmann/json.hpp>

namespace synth {

// `design`: the design.json document; `figures`: report_figures().
std::string report_html(const nlohmann::json& design, const nlohmann::json& figures);

}  // namespace synth
