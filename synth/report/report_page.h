#pragma once
// What every self-contained report page shares: the head (style, the error
// capture the browser test reads, Chart.js bundled at build time, and the
// window.SynthReport chart and table helpers), figure boxes, and the page's
// data inlined safely.
#include <initializer_list>
#include <string>
#include <utility>

#include <nlohmann/json.hpp>

namespace synth {

// "<!DOCTYPE html> ... </head><body>" (style, error capture, Chart.js and
// the helpers), then the page's title line, the error box and a first paragraph.
std::string report_page_start(const std::string& title, const std::string& heading, const std::string& intro);

// An empty figure box for a chart (the page script fills it).
std::string report_figure(const std::string& id, const std::string& title);

// `window.NAME = data;` for each pair, the page's own script, and the end of the page.
std::string report_page_end(std::initializer_list<std::pair<const char*, const nlohmann::json*>> data, const char* script);

}  // namespace synth
