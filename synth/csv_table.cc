#include "synth/csv_table.h"

#include <cmath>
#include <iomanip>
#include <sstream>

#include "common/input_error.h"

namespace synth {
namespace {

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    const size_t a = cell.find_first_not_of(" \t\r"), b = cell.find_last_not_of(" \t\r");
    out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

}  // namespace

size_t CsvTable::column(const std::string& name, const std::string& origin) const {
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  throw InputError(origin + ": header", "", "missing column " + name);
}

CsvTable parse_csv_table(const std::string& text, const std::string& origin) {
  CsvTable t;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos || line[line.find_first_not_of(" \t")] == '#') continue;
    const std::vector<std::string> cells = split(line);
    if (t.header.empty()) {
      t.header = cells;
      continue;
    }
    if (cells.size() != t.header.size()) {
      throw InputError(origin + ":" + std::to_string(number), std::to_string(cells.size()) + " cells",
                       "expected " + std::to_string(t.header.size()) + " (one per header column)");
    }
    std::vector<double> row;
    for (size_t c = 0; c < cells.size(); ++c) {
      size_t used = 0;
      double v = 0;
      try {
        v = std::stod(cells[c], &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != cells[c].size() || !std::isfinite(v)) {
        throw InputError(origin + ":" + std::to_string(number) + " column " + t.header[c], cells[c],
                         "must be a finite number");
      }
      row.push_back(v);
    }
    t.rows.push_back(row);
    t.lines.push_back(number);
  }
  if (t.header.empty()) throw InputError(origin, "", "empty file: expected a header row");
  if (t.rows.empty()) throw InputError(origin, "", "no data rows");
  return t;
}

std::string format_csv_table(const std::vector<std::string>& header, const std::vector<std::vector<double>>& rows) {
  std::ostringstream s;
  for (size_t i = 0; i < header.size(); ++i) s << (i ? "," : "") << header[i];
  s << "\n" << std::setprecision(15);
  for (const auto& r : rows) {
    for (size_t i = 0; i < r.size(); ++i) s << (i ? "," : "") << r[i];
    s << "\n";
  }
  return s.str();
}

}  // namespace synth
