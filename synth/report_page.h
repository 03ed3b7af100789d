#pragma once
// What every self-contained report page shares: the head (style, the error
// capture the browser test reads, Chart.js bundled at build time, and the
// window.SynthReport chart and table helpers) and safe inline JSON.
#include <string>

namespace synth {

// "<!DOCTYPE html> ... </head><body>" for a page with this title.
std::string report_page_head(const std::string& title);

// JSON text made safe inside a <script> element ("</" would end it).
std::string script_safe(const std::string& json_text);

}  // namespace synth
