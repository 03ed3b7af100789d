#pragma once
// The bill of materials of a design (design.json dynamics.bill_of_materials)
// as CSV: one row a line, both legs' quantities, thickness in mm.
#include <string>

#include <nlohmann/json.hpp>

namespace synth {

std::string bom_csv(const nlohmann::json& bill_of_materials);

}  // namespace synth
