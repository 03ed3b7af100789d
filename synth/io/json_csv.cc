#include "synth/io/json_csv.h"

#include "synth/io/csv_table.h"

#include <iomanip>
#include <sstream>

namespace synth {

std::string json_rows_to_csv(const std::vector<std::string>& columns, const nlohmann::json& rows) {
  std::ostringstream s;
  for (size_t i = 0; i < columns.size(); ++i) s << (i ? "," : "") << csv_cell(columns[i]);
  s << "\n" << std::setprecision(10);
  for (const nlohmann::json& r : rows) {
    for (size_t i = 0; i < columns.size(); ++i) {
      s << (i ? "," : "");
      const nlohmann::json& v = r.value(columns[i], nlohmann::json());
      if (v.is_boolean()) {
        s << (v.get<bool>() ? "true" : "false");
      } else if (v.is_number()) {
        s << v.get<double>();
      } else if (v.is_string()) {
        s << csv_cell(v.get<std::string>());
      }
    }
    s << "\n";
  }
  return s.str();
}

}  // namespace synth
