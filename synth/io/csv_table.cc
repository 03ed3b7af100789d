#include "synth/io/csv_table.h"

#include <charconv>
#include <cmath>
#include <string_view>

#include "common/input_error.h"
#include "common/number_text.h"
#include "common/read_file.h"

namespace synth {
namespace {

std::string_view trim(std::string_view s) {
  const size_t a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return {};
  const size_t b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

// Cells of one line (trimmed); a trailing comma makes an empty last cell.
void split(std::string_view line, std::vector<std::string_view>* out) {
  out->clear();
  size_t start = 0;
  while (true) {
    const size_t comma = line.find(',', start);
    out->push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
}

}  // namespace

size_t CsvTable::column(const std::string& name, const std::string& origin) const {
  for (size_t i = 0; i < header.size(); ++i) {
    if (header[i] == name) return i;
  }
  throw InputError(origin + ": header", "", "missing column " + name);
}

CsvCells parse_csv_cells(const std::string& input, const std::string& origin) {
  CsvCells t;
  std::vector<std::string_view> cells;
  const std::string text = without_utf8_bom(input);
  const std::string_view all(text);
  size_t pos = 0;
  int number = 0;
  while (pos <= all.size()) {
    const size_t end = all.find('\n', pos);
    const std::string_view raw = all.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
    pos = end == std::string_view::npos ? all.size() + 1 : end + 1;
    ++number;
    const std::string_view line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    split(line, &cells);
    if (t.header.empty()) {
      for (std::string_view c : cells) {
        for (size_t k = 0; k < t.header.size(); ++k) {
          if (t.header[k] == c) {
            throw InputError(origin + ":" + std::to_string(number) + " column " + std::to_string(t.header.size() + 1),
                             std::string(c), "repeats column " + std::to_string(k + 1) + ": each column once");
          }
        }
        t.header.emplace_back(c);
      }
      continue;
    }
    if (cells.size() != t.header.size()) {
      throw InputError(origin + ":" + std::to_string(number), std::to_string(cells.size()) + " cells",
                       "expected " + std::to_string(t.header.size()) + " (one per header column)");
    }
    t.rows.emplace_back(cells.begin(), cells.end());
    t.lines.push_back(number);
  }
  if (t.header.empty()) throw InputError(origin, "", "empty file: expected a header row");
  if (t.rows.empty()) throw InputError(origin, "", "no data rows");
  return t;
}

double parse_csv_number(const std::string& cell, const std::string& where) {
  double v = 0;
  const char* first = cell.data();
  if (!cell.empty() && *first == '+') ++first;
  const auto [ptr, ec] = std::from_chars(first, cell.data() + cell.size(), v);
  if (cell.empty() || ec != std::errc() || ptr != cell.data() + cell.size() || !std::isfinite(v)) {
    throw InputError(where, cell, "must be a finite number");
  }
  return v;
}

CsvTable parse_csv_table(const std::string& input, const std::string& origin) {
  CsvCells cells = parse_csv_cells(input, origin);
  CsvTable t;
  t.header = std::move(cells.header);
  t.lines = std::move(cells.lines);
  t.rows.reserve(cells.rows.size());
  for (size_t i = 0; i < cells.rows.size(); ++i) {
    std::vector<double> row(t.header.size());
    for (size_t c = 0; c < row.size(); ++c) {
      row[c] = parse_csv_number(cells.rows[i][c], origin + ":" + std::to_string(t.lines[i]) + " column " + t.header[c]);
    }
    t.rows.push_back(std::move(row));
  }
  return t;
}

void require_finite_rows(const std::vector<std::string>& header, const std::vector<std::vector<double>>& rows,
                         const std::vector<int>& lines, const std::string& origin) {
  for (size_t i = 0; i < rows.size(); ++i) {
    for (size_t c = 0; c < rows[i].size(); ++c) {
      if (std::isfinite(rows[i][c])) continue;
      const std::string where = i < lines.size() ? origin + ":" + std::to_string(lines[i]) : origin + " row " + std::to_string(i + 1);
      throw InputError(where + " column " + (c < header.size() ? header[c] : std::to_string(c + 1)), number_text(rows[i][c]),
                       "the result for this row is not finite (the input is outside the model's range)");
    }
  }
}

std::string format_csv_table(const std::vector<std::string>& header, const std::vector<std::vector<double>>& rows) {
  std::string s;
  for (size_t i = 0; i < header.size(); ++i) s += (i ? "," : "") + header[i];
  s += '\n';
  s.reserve(s.size() + rows.size() * header.size() * 20);
  char buf[64];
  for (const auto& r : rows) {
    for (size_t i = 0; i < r.size(); ++i) {
      if (i) s += ',';
      // Shortest text that reads back to the same double.
      const auto res = std::to_chars(buf, buf + sizeof buf, r[i]);
      s.append(buf, res.ptr);
    }
    s += '\n';
  }
  return s;
}

}  // namespace synth
