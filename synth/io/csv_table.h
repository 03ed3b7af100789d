#pragma once
// A numeric CSV table with a header row: every cell a finite number, each
// column once; a UTF-8 byte-order mark and CRLF line ends are accepted.
// Errors name the file, line and column (synth::InputError).
#include <string>
#include <vector>

namespace synth {

struct CsvTable {
  std::vector<std::string> header;
  std::vector<std::vector<double>> rows;
  std::vector<int> lines;  // source line of each row
  // Index of a column; throws InputError naming `origin` if it is absent.
  size_t column(const std::string& name, const std::string& origin) const;
};

// Blank lines and lines starting with '#' are skipped.
CsvTable parse_csv_table(const std::string& text, const std::string& origin);

// The same file read as text cells (trimmed; no quoting): a header, each
// column once, every row as many cells, at least one row.
struct CsvCells {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::vector<int> lines;  // source line of each row
};
CsvCells parse_csv_cells(const std::string& text, const std::string& origin);

// A cell as a finite number; InputError "`where` = cell: must be a finite number" otherwise.
double parse_csv_number(const std::string& cell, const std::string& where);

// Every output cell finite, or an InputError naming the input row (lines[i]
// of origin, else the row number) and the output column: no output file
// holds NaN or infinity.
void require_finite_rows(const std::vector<std::string>& header, const std::vector<std::vector<double>>& rows,
                         const std::vector<int>& lines, const std::string& origin);

// A text cell as RFC 4180 writes it: in double quotes, its quotes doubled,
// when it holds a comma, a quote or a line end; as it is otherwise.
std::string csv_cell(const std::string& text);

// Writes a header and rows with full precision.
std::string format_csv_table(const std::vector<std::string>& header, const std::vector<std::vector<double>>& rows);

}  // namespace synth
