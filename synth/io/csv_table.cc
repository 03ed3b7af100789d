#include "synth/io/csv_table.h"

#include <cmath>
#include <string_view>
#include <unordered_map>

#include "common/decimal_number.h"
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

namespace {

// Every row of a CSV text with a header, cells as views into `text`: the
// header once (each column once), then each data row with as many cells
// and its line number. At least one row.
template <typename OnHeader, typename OnRow>
void scan_csv(const std::string& text, const std::string& origin, OnHeader on_header, OnRow on_row) {
  std::vector<std::string_view> cells;
  std::unordered_map<std::string_view, size_t> columns;
  size_t width = 0, rows = 0;
  const std::string_view all(text);
  size_t pos = utf8_bom_size(all);
  int number = 0;
  while (pos <= all.size()) {
    const size_t end = all.find('\n', pos);
    const std::string_view raw = all.substr(pos, end == std::string_view::npos ? std::string_view::npos : end - pos);
    pos = end == std::string_view::npos ? all.size() + 1 : end + 1;
    ++number;
    const std::string_view line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    split(line, &cells);
    if (width == 0) {
      for (size_t k = 0; k < cells.size(); ++k) {
        const auto [at, fresh] = columns.emplace(cells[k], k);
        if (!fresh) {
          throw InputError(origin + ":" + std::to_string(number) + " column " + std::to_string(k + 1), std::string(cells[k]),
                           "repeats column " + std::to_string(at->second + 1) + ": each column once");
        }
      }
      width = cells.size();
      on_header(cells);
      continue;
    }
    if (cells.size() != width) {
      throw InputError(origin + ":" + std::to_string(number), std::to_string(cells.size()) + " cells",
                       "expected " + std::to_string(width) + " (one per header column)");
    }
    on_row(cells, number);
    ++rows;
  }
  if (width == 0) throw InputError(origin, "", "empty file: expected a header row");
  if (rows == 0) throw InputError(origin, "", "no data rows");
}

}  // namespace

CsvCells parse_csv_cells(const std::string& text, const std::string& origin) {
  CsvCells t;
  scan_csv(
      text, origin, [&](const std::vector<std::string_view>& h) { t.header.assign(h.begin(), h.end()); },
      [&](const std::vector<std::string_view>& cells, int line) {
        t.rows.emplace_back(cells.begin(), cells.end());
        t.lines.push_back(line);
      });
  return t;
}

double parse_csv_number(const std::string& cell, const std::string& where) {
  double v = 0;
  if (!finite_decimal(cell, &v)) throw InputError(where, cell, "must be a finite number");
  return v;
}

CsvTable parse_csv_table(const std::string& text, const std::string& origin) {
  CsvTable t;
  scan_csv(
      text, origin, [&](const std::vector<std::string_view>& h) { t.header.assign(h.begin(), h.end()); },
      [&](const std::vector<std::string_view>& cells, int line) {
        std::vector<double> row(cells.size());
        for (size_t c = 0; c < row.size(); ++c) {
          if (!finite_decimal(cells[c], &row[c])) {
            parse_csv_number(std::string(cells[c]), origin + ":" + std::to_string(line) + " column " + t.header[c]);
          }
        }
        t.rows.push_back(std::move(row));
        t.lines.push_back(line);
      });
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

std::string csv_cell(const std::string& text) {
  if (text.find_first_of(",\"\r\n") == std::string::npos) return text;
  std::string out = "\"";
  for (const char c : text) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

std::string format_csv_table(const std::vector<std::string>& header, const std::vector<std::vector<double>>& rows) {
  std::string s;
  for (size_t i = 0; i < header.size(); ++i) s += (i ? "," : "") + csv_cell(header[i]);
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
