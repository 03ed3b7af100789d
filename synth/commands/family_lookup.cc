#include "synth/commands/family_lookup.h"

#include <cmath>

#include "common/input_error.h"

namespace synth {
namespace {

using nlohmann::json;

double number_at(const json& obj, const std::string& key, const std::string& where) {
  if (!obj.is_object() || !obj.contains(key)) throw InputError(where + "." + key, "", "missing: not a synth family document");
  const json& v = obj.at(key);
  if (!v.is_number() || !std::isfinite(v.get<double>())) throw InputError(where + "." + key, v.dump().substr(0, 40), "must be a finite number");
  return v.get<double>();
}

}  // namespace

FamilyLookup load_family(const json& doc, const std::string& file) {
  FamilyLookup f;
  const std::string at = file + ": ";
  if (!doc.is_object() || !doc.contains("sizes")) throw InputError(at + "sizes", "", "missing: not a synth family document");
  const json& sizes = doc.at("sizes");
  if (!sizes.is_array() || sizes.empty()) throw InputError(at + "sizes", sizes.dump().substr(0, 40), "must be a non-empty list of sizes");
  if (doc.contains("range")) f.step = number_at(doc.at("range"), "step_m", at + "range");
  if (!(f.step > 0)) throw InputError(at + "range.step_m", std::to_string(f.step), "must be > 0");
  for (size_t i = 0; i < sizes.size(); ++i) {
    const std::string where = at + "sizes[" + std::to_string(i) + "]";
    FamilySize s;
    s.from = number_at(sizes[i], "from_m", where);
    s.to = number_at(sizes[i], "to_m", where);
    if (s.from > s.to) throw InputError(where + ".to_m", std::to_string(s.to), "must not be below from_m");
    if (!f.sizes.empty() && s.from <= f.sizes.back().to) {
      throw InputError(where + ".from_m", std::to_string(s.from), "must be above the previous size's to_m (sizes in order, not overlapping)");
    }
    const json hs = sizes[i].value("heights", json());
    if (!hs.is_array() || hs.empty()) throw InputError(where + ".heights", hs.dump().substr(0, 40), "must be the size's settings table (a non-empty list)");
    for (size_t k = 0; k < hs.size(); ++k) {
      const std::string row = where + ".heights[" + std::to_string(k) + "]";
      s.heights.push_back(number_at(hs[k], "height_m", row));
      const json settings = hs[k].value("settings", json());
      if (!settings.is_object()) throw InputError(row + ".settings", settings.dump().substr(0, 40), "must be an object of settings");
      if (f.sizes.empty() && k == 0) {
        for (const auto& [name, v] : settings.items()) f.setting_names.push_back(name);
      }
      for (const std::string& name : f.setting_names) number_at(settings, name, row + ".settings");
      if (settings.size() != f.setting_names.size()) {
        throw InputError(row + ".settings", settings.dump().substr(0, 40), "must name the same settings as every other height");
      }
      s.settings.push_back(settings);
    }
    f.sizes.push_back(std::move(s));
  }
  return f;
}

std::vector<std::string> family_columns(const FamilyLookup& f) {
  std::vector<std::string> c = {"size", "size_from_m", "size_to_m", "settings_height_m"};
  for (const std::string& name : f.setting_names) c.push_back("setting_" + name);
  return c;
}

json family_fields(const FamilyLookup& f, double height) {
  json r;
  const double half = f.step / 2;
  for (size_t i = 0; i < f.sizes.size(); ++i) {
    const FamilySize& s = f.sizes[i];
    if (height < s.from - half || height >= s.to + half) continue;
    size_t k = 0;
    for (size_t j = 1; j < s.heights.size(); ++j) {
      if (std::abs(s.heights[j] - height) < std::abs(s.heights[k] - height)) k = j;
    }
    r = {{"size", i + 1}, {"size_from_m", s.from}, {"size_to_m", s.to}, {"settings_height_m", s.heights[k]}};
    for (const std::string& name : f.setting_names) r["setting_" + name] = s.settings[k].at(name);
    return r;
  }
  r = {{"size", "none"}, {"size_from_m", nullptr}, {"size_to_m", nullptr}, {"settings_height_m", nullptr}};
  for (const std::string& name : f.setting_names) r["setting_" + name] = nullptr;
  return r;
}

}  // namespace synth
