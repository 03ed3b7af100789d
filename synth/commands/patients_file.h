#pragma once
// The patients of `synth sweep patients`: a CSV file with a header row and
// the columns id and height_m, or id, thigh_m and shank_m (metres); a UTF-8
// byte-order mark, CRLF line ends, blank lines and '#' comments accepted.
// Errors name file:line and the column (synth::InputError).
#include <string>
#include <vector>

#include "synth/commands/design_cases.h"

namespace synth {

constexpr int kMaxPatients = 10000;
constexpr size_t kMaxPatientIdBytes = 64;

// One case per patient, in the file's order; each case's origins are
// "FILE:LINE". Ids are unique, non-empty, without quotes or control
// characters; values within the ranges synth design accepts.
std::vector<DesignCase> parse_patients_csv(const std::string& text, const std::string& origin);
std::vector<DesignCase> load_patients_file(const std::string& path, const std::string& option);

}  // namespace synth
