#pragma once
// What every self-contained report page shares: the head (style, the error
// capture the browser test reads, Chart.js bundled at build time, and the
// window.SynthReport chart and table helpers) and safe inline JSON.
#include <string>

#include <nlohmann/json.hpp>

namespace synth {

// "<!DOCTYPE html> ... </head><body>" for a page with this title.
std::string report_page_head(const std::string& title);

// The head, then the page's title line, the error box and a first paragraph.
std::string report_page_start(const std::string& title, const std::string& heading, const std::string& intro);

// An empty figure box for a chart (the page script fills it).
std::string report_figure(const std::string& id, const std::string& title);

// `window.NAME = data;`, the page's own script, and the end of the page.
std::string report_page_end(const std::string& name, const nlohmann::json& data, const char* script);

// JSON text made safe inside a <script> element ("</" would end it).
std::string script_safe(const std::string& json_text);

}  // namespace synth
