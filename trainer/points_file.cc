#include "trainer/points_file.h"

#include <cmath>
#include <map>
#include <sstream>

#include "common/decimal_number.h"
#include "common/input_error.h"
#include "common/number_text.h"
#include "common/read_file.h"

namespace synth {

std::vector<geometry::Point2> parse_points_csv(const std::string& text, const std::string& origin) {
  std::vector<geometry::Point2> out;
  std::vector<int> lines;  // source line of each point
  std::istringstream in(without_utf8_bom(text));
  std::string line;
  int line_no = 0;
  bool first = true;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[0] == '#') continue;
    const std::string where = origin + ":" + std::to_string(line_no);
    std::string compact;
    for (char ch : line) if (ch != ' ' && ch != '\t') compact += ch;
    if (first && (compact == "x_m,y_m" || compact == "x,y")) {
      first = false;
      continue;
    }
    first = false;
    const size_t comma = compact.find(',');
    if (comma == std::string::npos || compact.find(',', comma + 1) != std::string::npos) {
      throw InputError(where, line.substr(0, 60), "expected two comma-separated numbers x,y");
    }
    double v[2];
    const std::string cells[2] = {compact.substr(0, comma), compact.substr(comma + 1)};
    for (int k = 0; k < 2; ++k) {
      if (!finite_decimal(cells[k], &v[k])) {
        throw InputError(where + (k == 0 ? " x" : " y"), cells[k], "must be a finite number");
      }
    }
    out.push_back({v[0], v[1]});
    lines.push_back(line_no);
  }
  // Each point once; only the last may repeat the first (a closed path's closing point).
  size_t n = out.size();
  if (n > 1 && out.front().x == out.back().x && out.front().y == out.back().y) --n;
  std::map<std::pair<double, double>, int> seen;  // point -> its line
  for (size_t i = 0; i < n; ++i) {
    const auto [it, fresh] = seen.emplace(std::pair{out[i].x, out[i].y}, lines[i]);
    if (!fresh) {
      throw InputError(origin + ":" + std::to_string(lines[i]), number_text(out[i].x) + "," + number_text(out[i].y),
                       "repeats the point of line " + std::to_string(it->second) + ": each target point once");
    }
  }
  return out;
}

std::vector<geometry::Point2> load_points_file(const std::string& path) {
  const std::string text = read_text_file(path, "points_file");
  return parse_points_csv(text, path);
}

}  // namespace synth
