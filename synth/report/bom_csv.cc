#include "synth/report/bom_csv.h"

#include <sstream>

#include "common/number_text.h"
#include "synth/io/csv_table.h"

namespace synth {

std::string bom_csv(const nlohmann::json& bom) {
  std::ostringstream out;
  out << "part,material,thickness_mm,mass_kg,quantity,moving,spec\n";
  for (const nlohmann::json& l : bom.at("lines")) {
    const double t = l.at("thickness_m").get<double>();
    out << csv_cell(l.at("part").get<std::string>()) << "," << csv_cell(l.at("material").get<std::string>()) << ","
        << (t > 0 ? number_text(1e3 * t) : "") << ","
        << (l.at("mass_kg").is_null() ? "" : exact_number_text(l.at("mass_kg").get<double>())) << ","
        << l.at("quantity").get<int>() << "," << (l.at("moving").get<bool>() ? "yes" : "no") << ","
        << csv_cell(l.at("spec").get<std::string>()) << "\n";
  }
  return out.str();
}

}  // namespace synth
