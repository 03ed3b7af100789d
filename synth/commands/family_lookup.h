#pragma once
// A family of machine sizes (the document of `synth family`) as a lookup
// for patients: the size whose height interval holds a patient, and that
// size's settings at the nearest height of its settings table.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace synth {

struct FamilySize {
  double from = 0, to = 0;                 // m
  std::vector<double> heights;             // the settings table's heights, m
  std::vector<nlohmann::json> settings;    // each height's settings (name -> number)
};

struct FamilyLookup {
  std::vector<FamilySize> sizes;
  std::vector<std::string> setting_names;  // of every size's settings
  double step = 0.01;                      // m: the family's height step
};

// Reads a synth family document; InputError naming `file: field` and the
// value when it is not one (no sizes, an interval or a settings table
// missing or not numbers, sizes out of order or overlapping).
FamilyLookup load_family(const nlohmann::json& doc, const std::string& file);

// The table columns the lookup adds to a patient's row, in order: size,
// size_from_m, size_to_m, settings_height_m, then setting_NAME per setting.
std::vector<std::string> family_columns(const FamilyLookup& f);

// Those fields for a patient of `height` m: the size (1, 2, ...) whose
// interval, widened by half the family's step each side (the sizes serve
// heights at that step), holds the height, and its settings at the nearest
// height of its table; size "none" and nulls outside every interval.
nlohmann::json family_fields(const FamilyLookup& f, double height);

}  // namespace synth
