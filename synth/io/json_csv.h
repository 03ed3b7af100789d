#pragma once
// A table of JSON rows as CSV: one column per key, in order; numbers at
// full precision, booleans as true/false, text (and a column name) quoted
// as RFC 4180 says when it holds a comma, a quote or a line end, absent or
// null cells empty.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace synth {

std::string json_rows_to_csv(const std::vector<std::string>& columns, const nlohmann::json& rows);

}  // namespace synth
