#pragma once
// A table of JSON rows as CSV: one column per key, in order; numbers at
// full precision, booleans as true/false, text with its commas turned into
// semicolons, absent or null cells empty.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace synth {

std::string json_rows_to_csv(const std::vector<std::string>& columns, const nlohmann::json& rows);

}  // namespace synth
