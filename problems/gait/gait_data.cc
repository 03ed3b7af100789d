#include "problems/gait/gait_data.h"

#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/decimal_number.h"
#include "common/input_error.h"
#include "common/number_text.h"
#include "common/read_file.h"
#include "common/read_json.h"
#include "problems/gait/embedded_data.h"

namespace synth::problems {
namespace {

constexpr size_t kMinSamples = 8;

struct Range {
  const char* name;
  double lo, hi;
};
// Plausible sagittal ranges (degrees): wide enough for pathological gait,
// narrow enough to catch radians or swapped columns.
constexpr Range kHipRange{"hip", -60.0, 120.0};
constexpr Range kKneeRange{"knee", -30.0, 160.0};
constexpr Range kAnkleRange{"ankle", -70.0, 70.0};
constexpr double kMaxSd = 60.0;

void check_series(const JointSeries& s, const Range& r, const std::string& where) {
  if (s.mean_deg.size() != s.sd_deg.size()) {
    throw InputError(where + ".sd", std::to_string(s.sd_deg.size()) + " values",
                     "must have as many values as " + where + ".mean (" + std::to_string(s.mean_deg.size()) + ")");
  }
  for (size_t i = 0; i < s.mean_deg.size(); ++i) {
    const double m = s.mean_deg[i], sd = s.sd_deg[i];
    const std::string at = "[" + std::to_string(i) + "]";
    if (!std::isfinite(m)) throw InputError(where + ".mean" + at, number_text(m), "must be a finite number");
    if (!std::isfinite(sd)) throw InputError(where + ".sd" + at, number_text(sd), "must be a finite number");
    if (sd < 0.0) throw InputError(where + ".sd" + at, number_text(sd), "standard deviation must be >= 0");
    if (sd > kMaxSd) throw InputError(where + ".sd" + at, number_text(sd), "implausibly large (> " + number_text(kMaxSd) + " deg)");
    if (m < r.lo || m > r.hi) {
      throw InputError(where + ".mean" + at, number_text(m),
                       std::string(r.name) + " angle outside the plausible range [" + number_text(r.lo) + ", " + number_text(r.hi) + "] deg (degrees expected)");
    }
  }
}

void validate(const GaitTable& t, const std::string& origin, const std::string& hip_name,
              const std::string& knee_name, const std::string& ankle_name) {
  check_series(t.hip, kHipRange, origin + ": " + hip_name);
  check_series(t.knee, kKneeRange, origin + ": " + knee_name);
  if (t.has_ankle) check_series(t.ankle, kAnkleRange, origin + ": " + ankle_name);
  if (t.knee.mean_deg.size() != t.hip.mean_deg.size()) {
    throw InputError(origin + ": " + knee_name + ".mean", std::to_string(t.knee.mean_deg.size()) + " values",
                     "must have as many samples as " + hip_name + " (" + std::to_string(t.hip.mean_deg.size()) + ")");
  }
  if (t.has_ankle && t.ankle.mean_deg.size() != t.hip.mean_deg.size()) {
    throw InputError(origin + ": " + ankle_name + ".mean", std::to_string(t.ankle.mean_deg.size()) + " values",
                     "must have as many samples as " + hip_name + " (" + std::to_string(t.hip.mean_deg.size()) + ")");
  }
  if (t.hip.mean_deg.size() < kMinSamples) {
    throw InputError(origin + ": " + hip_name + ".mean", std::to_string(t.hip.mean_deg.size()) + " samples",
                     "a gait cycle needs at least " + std::to_string(kMinSamples) + " samples");
  }
  if (t.hip.mean_deg.size() > kMaxGaitSamples) {
    throw InputError(origin + ": " + hip_name + ".mean", std::to_string(t.hip.mean_deg.size()) + " samples",
                     "at most " + std::to_string(kMaxGaitSamples) + " samples (1000 distinct targets)");
  }
}

std::vector<double> json_numbers(const nlohmann::json& j, const std::string& path) {
  if (!j.is_array()) throw InputError(path, j.dump().substr(0, 40), "must be an array of numbers");
  std::vector<double> out;
  for (size_t i = 0; i < j.size(); ++i) {
    if (!j[i].is_number()) {
      throw InputError(path + "[" + std::to_string(i) + "]", j[i].dump().substr(0, 40), "must be a number");
    }
    out.push_back(j[i].get<double>());
  }
  return out;
}

JointSeries json_series(const nlohmann::json& doc, const std::string& key, const std::string& origin) {
  if (!doc.contains(key)) throw InputError(origin + ": " + key, "", "missing");
  const nlohmann::json& s = doc.at(key);
  if (!s.is_object()) throw InputError(origin + ": " + key, "", "must be an object with \"mean\" and \"sd\" arrays");
  for (const char* f : {"mean", "sd"}) {
    if (!s.contains(f)) throw InputError(origin + ": " + key + "." + f, "", "missing");
  }
  return {json_numbers(s.at("mean"), origin + ": " + key + ".mean"),
          json_numbers(s.at("sd"), origin + ": " + key + ".sd")};
}

}  // namespace

GaitTable parse_gait_json(const std::string& text, const std::string& origin) {
  const nlohmann::json doc = parse_json_text(text, origin, "");
  if (!doc.is_object()) throw InputError(origin, "", "must be a JSON object");
  GaitTable t;
  t.source = origin;
  t.hip = json_series(doc, "hip_flexion_deg", origin);
  t.knee = json_series(doc, "knee_flexion_deg", origin);
  if (doc.contains("ankle_dorsiflexion_deg")) {
    t.ankle = json_series(doc, "ankle_dorsiflexion_deg", origin);
    t.has_ankle = true;
  }
  validate(t, origin, "hip_flexion_deg", "knee_flexion_deg", "ankle_dorsiflexion_deg");
  return t;
}

GaitTable parse_gait_csv(const std::string& text, const std::string& origin) {
  std::istringstream in(without_utf8_bom(text));
  std::string line;
  int line_no = 0;
  std::vector<std::string> header;
  auto split = [](const std::string& s) {
    std::vector<std::string> cells;
    std::string cell;
    std::istringstream ss(s);
    while (std::getline(ss, cell, ',')) {
      const size_t a = cell.find_first_not_of(" \t\r");
      const size_t b = cell.find_last_not_of(" \t\r");
      cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
    }
    return cells;
  };
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    header = split(line);
    break;
  }
  const std::vector<std::string> required{"hip_mean_deg", "hip_sd_deg", "knee_mean_deg", "knee_sd_deg"};
  const std::vector<std::string> ankle_cols{"ankle_mean_deg", "ankle_sd_deg"};
  if (header.size() != 4 && header.size() != 6) {
    throw InputError(origin + ":" + std::to_string(line_no), line.substr(0, 60),
                     "header must be hip_mean_deg,hip_sd_deg,knee_mean_deg,knee_sd_deg[,ankle_mean_deg,ankle_sd_deg]");
  }
  for (size_t k = 0; k < header.size(); ++k) {
    const std::string& want = k < 4 ? required[k] : ankle_cols[k - 4];
    if (header[k] != want) {
      throw InputError(origin + ":" + std::to_string(line_no) + " column " + std::to_string(k + 1), header[k],
                       "expected \"" + want + "\"");
    }
  }
  GaitTable t;
  t.source = origin;
  t.has_ankle = header.size() == 6;
  std::vector<double>* cols[6] = {&t.hip.mean_deg, &t.hip.sd_deg, &t.knee.mean_deg, &t.knee.sd_deg,
                                  &t.ankle.mean_deg, &t.ankle.sd_deg};
  while (std::getline(in, line)) {
    ++line_no;
    if (line.find_first_not_of(" \t\r") == std::string::npos || line[0] == '#') continue;
    const std::vector<std::string> cells = split(line);
    const std::string where = origin + ":" + std::to_string(line_no);
    if (cells.size() != header.size()) {
      throw InputError(where, line.substr(0, 60),
                       "expected " + std::to_string(header.size()) + " comma-separated values, found " + std::to_string(cells.size()));
    }
    for (size_t k = 0; k < cells.size(); ++k) {
      double v = 0.0;
      if (!finite_decimal(cells[k], &v)) {
        throw InputError(where + " column " + header[k], cells[k], "must be a finite number");
      }
      cols[k]->push_back(v);
    }
  }
  validate(t, origin, "hip", "knee", "ankle");
  return t;
}

GaitTable load_gait_file(const std::string& path, const std::string& option) {
  const std::string text = read_text_file(path, option);
  auto ends_with = [&](const char* ext) {
    const size_t n = std::char_traits<char>::length(ext);
    return path.size() >= n && path.compare(path.size() - n, n, ext) == 0;
  };
  // .csv and .json by name; any other name by content (a JSON table is an object).
  const std::string body = without_utf8_bom(text);
  const size_t first = body.find_first_not_of(" \t\r\n");
  const bool csv = ends_with(".csv") || (!ends_with(".json") && (first == std::string::npos || body[first] != '{'));
  return csv ? parse_gait_csv(text, path) : parse_gait_json(text, path);
}

GaitTable default_gait_table() {
  GaitTable t = parse_gait_json(data::default_gait_json(), "embedded:normative_gait_young.json");
  t.source = "embedded:normative_gait_young.json";
  return t;
}

void close_cycle(GaitTable* t) {
  const size_t last = t->samples() - 1;
  t->replaced_hip_deg = t->hip.mean_deg[last];
  t->replaced_knee_deg = t->knee.mean_deg[last];
  for (JointSeries* s : {&t->hip, &t->knee, &t->ankle}) {
    if (s->mean_deg.empty()) continue;
    s->mean_deg[last] = s->mean_deg[0];
    s->sd_deg[last] = s->sd_deg[0];
  }
  t->closed = true;
}

}  // namespace synth::problems
