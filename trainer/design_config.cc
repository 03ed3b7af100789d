#include "trainer/design_config.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <type_traits>

#include "common/input_error.h"
#include "common/read_json.h"

namespace synth {
namespace {

using nlohmann::json;

json opt(const std::optional<double>& v) { return v ? json(*v) : json(nullptr); }
json opt(const std::optional<int>& v) { return v ? json(*v) : json(nullptr); }

// One typed field of the configuration: read from JSON with the path in
// errors. A whole-number field takes only a whole number in its type's
// range (nlohmann would truncate 20.5 and wrap 1e30 or -1 silently).
template <typename T>
void read(const json& j, const std::string& key, const std::string& where, T* out) {
  if constexpr (std::is_integral_v<T> && !std::is_same_v<T, bool>) {
    const double v = j.is_number() ? j.get<double>() : std::nan("");
    const bool whole = j.is_number_integer() || (j.is_number_float() && std::isfinite(v) && v == std::floor(v));
    const bool in_range = j.is_number_unsigned() ? j.get<unsigned long long>() <= std::numeric_limits<T>::max()
                          : j.is_number_integer()
                              ? j.get<long long>() >= static_cast<long long>(std::numeric_limits<T>::min()) &&
                                    (j.get<long long>() < 0 ||
                                     static_cast<unsigned long long>(j.get<long long>()) <= std::numeric_limits<T>::max())
                              : v >= static_cast<double>(std::numeric_limits<T>::min()) &&
                                    v < static_cast<double>(std::numeric_limits<T>::max());
    if (!whole || !in_range) {
      throw InputError(where + "." + key, j.dump(),
                       "must be a whole number in [" + std::to_string(std::numeric_limits<T>::min()) + ", " +
                           std::to_string(std::numeric_limits<T>::max()) + "]");
    }
  } else if constexpr (std::is_floating_point_v<T>) {
    if (!j.is_number()) throw InputError(where + "." + key, j.dump(), "must be a number");
  }
  try {
    *out = j.get<T>();
  } catch (const json::exception&) {
    throw InputError(where + "." + key, j.dump(), "has the wrong type");
  }
}
template <typename T>
void read(const json& j, const std::string& key, const std::string& where, std::optional<T>* out) {
  if (j.is_null()) {
    out->reset();
    return;
  }
  T v{};
  read(j, key, where, &v);
  *out = v;
}

struct Field {
  const char* name;
  std::function<json(const DesignConfig&)> get;
  std::function<void(const json&, const std::string&, DesignConfig*)> set;
};

#define SYNTH_FIELD(section, key, member)                                                              \
  Field {                                                                                              \
    key, [](const DesignConfig& c) { return json_of(c.section.member); },                              \
        [](const json& j, const std::string& where, DesignConfig* c) { read(j, key, where, &c->section.member); } \
  }

template <typename T>
json json_of(const T& v) {
  return json(v);
}
json json_of(const std::optional<double>& v) { return opt(v); }
json json_of(const std::optional<int>& v) { return opt(v); }
json json_of(const problems::Objective& v) { return problems::to_string(v); }
json json_of(const solvers::Backend& v) { return solvers::to_string(v); }

void read(const json& j, const std::string& key, const std::string& where, problems::Objective* out) {
  if (j == "distance") {
    *out = problems::Objective::kDistance;
  } else if (j == "joints") {
    *out = problems::Objective::kJoints;
  } else if (j == "sum") {
    *out = problems::Objective::kSum;
  } else {
    throw InputError(where + "." + key, j.dump(), "must be \"distance\", \"sum\" or \"joints\"");
  }
}
void read(const json& j, const std::string& key, const std::string& where, solvers::Backend* out) {
  if (j == "ceres") {
    *out = solvers::Backend::kCeres;
  } else if (j == "ipopt") {
    *out = solvers::Backend::kIpopt;
  } else {
    throw InputError(where + "." + key, j.dump(), "must be \"ceres\" or \"ipopt\"");
  }
}

const std::vector<std::pair<std::string, std::vector<Field>>>& sections() {
  static const std::vector<std::pair<std::string, std::vector<Field>>> s = {
      {"linkage",
       {SYNTH_FIELD(linkage, "height_m", height_m), SYNTH_FIELD(linkage, "thigh_m", thigh_m),
        SYNTH_FIELD(linkage, "shank_m", shank_m), SYNTH_FIELD(linkage, "gait_file", gait_file),
        SYNTH_FIELD(linkage, "seed", seed), SYNTH_FIELD(linkage, "starts", starts), SYNTH_FIELD(linkage, "refine", refine),
        SYNTH_FIELD(linkage, "min_transmission_deg", min_transmission_deg), SYNTH_FIELD(linkage, "band_sd", band_sd),
        SYNTH_FIELD(linkage, "knee_margin_deg", knee_margin_deg), SYNTH_FIELD(linkage, "reach_margin_m", reach_margin_m), SYNTH_FIELD(linkage, "pivot_region", pivot_region),
        SYNTH_FIELD(linkage, "max_lag_range_deg", max_lag_range_deg),
        SYNTH_FIELD(linkage, "max_size_m", max_size_m), SYNTH_FIELD(linkage, "objective", objective),
        SYNTH_FIELD(linkage, "backend", backend), SYNTH_FIELD(linkage, "cam_aware", cam_aware),
        SYNTH_FIELD(linkage, "cam_harmonics", cam_harmonics)}},
      {"timing",
       {SYNTH_FIELD(timing, "crank_angles", crank_angles), SYNTH_FIELD(timing, "degree", degree),
        SYNTH_FIELD(timing, "degree_range", degree_range), SYNTH_FIELD(timing, "follower_degree", follower_degree),
        SYNTH_FIELD(timing, "follower_degree_range", follower_degree_range), SYNTH_FIELD(timing, "continuity", continuity),
        SYNTH_FIELD(timing, "basis", basis), SYNTH_FIELD(timing, "p0_slope", p0_slope),
        SYNTH_FIELD(timing, "pin_start_weight", pin_start_weight)}},
      {"cam",
       {SYNTH_FIELD(cam, "alpha_max_deg", alpha_max_deg),
        SYNTH_FIELD(cam, "max_pivot_distance_m", max_pivot_distance_m),
        SYNTH_FIELD(cam, "max_base_radius_m", max_base_radius_m), SYNTH_FIELD(cam, "direction", direction),
        SYNTH_FIELD(cam, "follower_length_m", follower_length_m), SYNTH_FIELD(cam, "roller_ratio", roller_ratio),
        SYNTH_FIELD(cam, "objective", objective), SYNTH_FIELD(cam, "profile", profile),
        SYNTH_FIELD(cam, "allow_undercut", allow_undercut),
        SYNTH_FIELD(cam, "min_pitch_radius_ratio", min_pitch_radius_ratio), SYNTH_FIELD(cam, "shaft_radius_m", shaft_radius_m),
        SYNTH_FIELD(cam, "gear_module_mm", gear_module_mm), SYNTH_FIELD(cam, "min_shaft_clearance_m", min_shaft_clearance_m),
        SYNTH_FIELD(cam, "samples", samples), SYNTH_FIELD(cam, "cross_check", cross_check)}},
      {"tolerance",
       {SYNTH_FIELD(tolerance, "length_m", length_m), SYNTH_FIELD(tolerance, "machines", machines),
        SYNTH_FIELD(tolerance, "seed", seed), SYNTH_FIELD(tolerance, "hip_box_m", hip_box_m),
        SYNTH_FIELD(tolerance, "enforce", enforce)}},
      {"dynamics",
       {SYNTH_FIELD(dynamics, "patient_mass_kg", patient_mass_kg), SYNTH_FIELD(dynamics, "cycle_time_s", cycle_time_s),
        SYNTH_FIELD(dynamics, "stance_weight_share", stance_weight_share),
        SYNTH_FIELD(dynamics, "spring_prewind_deg", spring_prewind_deg),
        SYNTH_FIELD(dynamics, "spring_safety_factor", spring_safety_factor),
        SYNTH_FIELD(dynamics, "roller_width_m", roller_width_m), SYNTH_FIELD(dynamics, "machine_masses", machine_masses),
        SYNTH_FIELD(dynamics, "plate_density_kg_m3", plate_density_kg_m3),
        SYNTH_FIELD(dynamics, "plate_thickness_m", plate_thickness_m), SYNTH_FIELD(dynamics, "link_width_m", link_width_m),
        SYNTH_FIELD(dynamics, "counterweight", counterweight), SYNTH_FIELD(dynamics, "friction", friction),
        SYNTH_FIELD(dynamics, "pin_radius_m", pin_radius_m),
        SYNTH_FIELD(dynamics, "max_input_torque_nm", max_input_torque_nm), SYNTH_FIELD(dynamics, "max_power_w", max_power_w),
        SYNTH_FIELD(dynamics, "allowable_contact_stress_pa", allowable_contact_stress_pa),
        SYNTH_FIELD(dynamics, "instants", instants)}}};
  return s;
}

#undef SYNTH_FIELD

}  // namespace

DesignConfig::DesignConfig() {
  // The machine as a whole: the linkage is designed for a cam at the
  // dissertation's limit and no larger than its built one (alpha_max 50
  // deg, pivot distance 0.291 m, base radius 0.086 m, follower 0.2 m,
  // roller 0.2 L), the timing fitted as the proxy assumes, the smallest J.
  linkage.cam_aware = true;
  linkage.objective = problems::Objective::kSum;
  timing.crank_angles = "design";
  timing.basis = "fourier";
  cam.alpha_max_deg = 50.0;
  cam.max_pivot_distance_m = 0.291;
  cam.max_base_radius_m = 0.086;
  cam.direction = "either";
}

json config_to_json(const DesignConfig& c) {
  json j = json::object();
  for (const auto& [section, fields] : sections()) {
    for (const Field& f : fields) j[section][f.name] = f.get(c);
  }
  return j;
}

void apply_config_json(const json& j, const std::string& origin, DesignConfig* c) {
  if (!j.is_object()) throw InputError(origin, "", "the configuration must be a JSON object");
  for (const auto& item : j.items()) {
    const std::string section = item.key();
    const json& value = item.value();
    const auto s = std::find_if(sections().begin(), sections().end(), [&](const auto& x) { return x.first == section; });
    if (s == sections().end()) throw InputError(origin + ": " + section, "", "unknown section (linkage, timing, cam, tolerance, dynamics)");
    if (!value.is_object()) throw InputError(origin + ": " + section, "", "must be an object");
    for (const auto& entry : value.items()) {
      const std::string key = entry.key();
      const json& v = entry.value();
      const auto f = std::find_if(s->second.begin(), s->second.end(), [&](const Field& x) { return key == x.name; });
      if (f == s->second.end()) throw InputError(origin + ": " + section + "." + key, "", "unknown option");
      f->set(v, origin + ": " + section, c);
      c->origin[section + "." + key] = origin;
    }
  }
}

void apply_config_setting(const std::string& setting, DesignConfig* c, const std::string& origin) {
  const size_t eq = setting.find('='), dot = setting.find('.');
  if (eq == std::string::npos || dot == std::string::npos || dot > eq) {
    throw InputError(origin, setting, "expected section.key=value, e.g. cam.alpha_max_deg=55");
  }
  const std::string section = setting.substr(0, dot), key = setting.substr(dot + 1, eq - dot - 1);
  const std::string text = setting.substr(eq + 1);
  json value;
  try {
    value = parse_json_text(text, origin, setting);
  } catch (const InputError&) {
    value = text;  // a bare word: a string
  }
  apply_config_json(json{{section, {{key, value}}}}, origin, c);
}

namespace {

// A value given by a flag of its own (a shortcut: --height), not by --set or a file.
bool is_flag(const std::string& origin) { return origin != "--set" && origin.rfind("--", 0) == 0; }

}  // namespace

InputError named_by_origin(const InputError& e, const std::string& section, const DesignConfig& c) {
  // The options the reason refers to: by the flag that gave them, else by
  // their place in the configuration.
  const auto in_config = [&](const std::string& k) {
    for (const auto& [name, fields] : sections()) {
      for (const Field& f : fields) {
        if (name != section || f.name != k) continue;
        const std::string key = name + "." + k;
        const auto o = c.origin.find(key);
        return o != c.origin.end() && is_flag(o->second) ? o->second : key;
      }
    }
    return std::string();
  };
  const std::string why = with_keys_named(e.why(), in_config);
  for (const auto& [name, fields] : sections()) {
    for (const Field& f : fields) {
      const std::string key = name + "." + f.name;
      // A stage names its option by key.
      const bool own = name == section && e.field() == f.name;
      if (!own && e.field() != key) continue;
      const auto o = c.origin.find(key);
      std::string label = key;
      if (o != c.origin.end()) label = is_flag(o->second) ? o->second : o->second + ": " + key;
      return InputError(label, e.value(), why);
    }
  }
  return InputError(e.field(), e.value(), why);
}

}  // namespace synth
