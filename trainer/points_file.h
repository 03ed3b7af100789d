#pragma once
#include <string>
#include <vector>

#include "geometry/ordered_match.h"

namespace synth {
// Target points, one "x,y" pair (metres) per line; blank lines and lines
// starting with '#' are skipped, and a first line "x_m,y_m" or "x,y" is a
// header. Throws InputError naming file:line.
std::vector<geometry::Point2> parse_points_csv(const std::string& text, const std::string& origin);
std::vector<geometry::Point2> load_points_file(const std::string& path);
}  // namespace synth
