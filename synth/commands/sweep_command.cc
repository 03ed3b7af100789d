#include "synth/commands/sweep_command.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "common/input_error.h"
#include "common/number_list.h"
#include "common/option_range.h"
#include "common/number_text.h"
#include "common/read_file.h"
#include "common/read_json.h"
#include "common/units.h"
#include "synth/io/atomic_file.h"
#include "synth/commands/design_cases.h"
#include "synth/commands/family_lookup.h"
#include "synth/io/json_csv.h"
#include "synth/commands/patients_file.h"
#include "synth/io/shard.h"
#include "synth/report/sweep_report.h"
#include "trainer/sweep_similar.h"

namespace synth {
namespace {

using nlohmann::json;

// The columns of the table, in order (CSV header and JSON keys).
const std::vector<std::string> kColumns = {
    "height_m", "thigh_m", "shank_m", "passed", "sum_distance_m", "rms_distance_m", "crank_m", "b_over_a", "c_over_a",
    "d_over_a", "e_over_a", "gamma_deg", "transmission_min_deg", "transmission_max_deg", "timing_lag_range_deg",
    "timing_degree", "hip_F_deg2", "knee_F_deg2", "follower_amplitude_deg", "pivot_distance_m", "prime_radius_m",
    "base_radius_m", "alpha_max_deg", "max_pressure_angle_deg", "max_crank_error_deg", "phase_shift_percent", "shaft_clearance_m",
    "reach_margin_m", "tolerance_reach_margin_m", "machines_overreaching", "hip_window_m", "max_input_torque_nm",
    "max_input_power_w", "max_contact_stress_pa", "spring_preload_nm"};

constexpr int kMaxGridValues = 10000;

// Full precision, so the grid is the one given.
std::string number_text_exact(double v) {
  std::ostringstream s;
  s << std::setprecision(17) << v;
  return s.str();
}

std::vector<double> range_values(const std::string& text, const std::string& option) {
  const std::vector<double> v = parse_number_list(text, ':', 3, option, "A:B:STEP");
  if (!(v[2] > 0) || v[0] > v[1] || (v[1] - v[0]) / v[2] > kMaxGridValues) {
    throw InputError(option, text, "needs A <= B, STEP > 0, at most " + std::to_string(kMaxGridValues + 1) + " values");
  }
  std::vector<double> out;
  const int n = static_cast<int>(std::floor((v[1] - v[0]) / v[2] + 1e-9));
  for (int k = 0; k <= n; ++k) out.push_back(std::round((v[0] + k * v[2]) * 1e9) / 1e9);
  return out;
}

// The columns of a table: a patients table leads with the id, and ends
// with a family's size and settings when its input names a family.
std::vector<std::string> columns_of(bool patients, const json& input) {
  std::vector<std::string> columns = kColumns;
  if (patients) columns.insert(columns.begin(), "id");
  for (const json& c : input.value("family", json::object()).value("columns", json::array())) columns.push_back(c.get<std::string>());
  return columns;
}

std::string csv(const json& rows, std::vector<std::string> columns) {
  columns.push_back("failure");
  return json_rows_to_csv(columns, rows);
}

void sort_rows(json* rows) {
  std::sort(rows->begin(), rows->end(), [](const json& a, const json& b) {
    return std::make_tuple(a.at("height_m").get<double>(), a.at("thigh_m").get<double>(), a.at("shank_m").get<double>()) <
           std::make_tuple(b.at("height_m").get<double>(), b.at("thigh_m").get<double>(), b.at("shank_m").get<double>());
  });
}

// A row of a shard file, checked before anything is merged: every row has
// the design's key and `passed`; a passed row every column; a row whose
// linkage stage ran (sum_distance_m) the linkage columns; any other column
// is a number or null.
void check_shard_row(const json& r, const std::string& where, bool patients) {
  if (!r.is_object()) throw InputError(where, r.dump().substr(0, 40), "must be an object");
  if (patients && (!r.contains("id") || !r.at("id").is_string() || r.at("id").get<std::string>().empty())) {
    throw InputError(where + ".id", r.value("id", json()).dump().substr(0, 40), "must be the patient's id (a non-empty string)");
  }
  if (!r.contains("passed")) throw InputError(where + ".passed", "", "missing");
  if (!r.at("passed").is_boolean()) throw InputError(where + ".passed", r.at("passed").dump().substr(0, 40), "must be true or false");
  const bool passed = r.at("passed").get<bool>();
  const bool linkage = r.contains("sum_distance_m");
  for (const std::string& k : kColumns) {
    if (k == "passed") continue;
    const std::string at = where + "." + k;
    const bool required = passed || k == "height_m" || k == "thigh_m" || k == "shank_m" ||
                          (linkage && (k == "sum_distance_m" || k == "crank_m" || k == "b_over_a" || k == "c_over_a" ||
                                       k == "d_over_a" || k == "e_over_a" || k == "gamma_deg" || k == "timing_lag_range_deg"));
    if (!r.contains(k)) {
      if (required) throw InputError(at, "", "missing");
      continue;
    }
    const json& v = r.at(k);
    // A cam whose roller does not fit its profile somewhere has no finite contact stress.
    if (v.is_null() && (!required || k == "max_contact_stress_pa")) {
      continue;
    } else if (!v.is_number() || !std::isfinite(v.get<double>())) {
      throw InputError(at, v.dump().substr(0, 40), "must be a finite number");
    }
  }
  if (r.contains("failure") && !r.at("failure").is_string()) {
    throw InputError(where + ".failure", r.at("failure").dump().substr(0, 40), "must be a string");
  }
}

// The "K/N" label of a shard file's input.shard.
std::string shard_label(const json& doc, const std::string& file, const std::string& producer) {
  const json input = doc.value("input", json());
  if (!input.is_object() || !input.contains("shard") || !input.at("shard").is_string()) {
    throw InputError(file + ": input.shard", "", "missing: not a shard written by " + producer);
  }
  return input.at("shard").get<std::string>();
}

// A table's kind: "patients" (sweep patients), or none (sweep heights).
bool patients_table(const json& doc, const std::string& file) {
  const json kind = doc.value("kind", json());
  if (kind.is_null()) return false;
  if (kind != "patients") {
    throw InputError(file + ": kind", kind.dump().substr(0, 40), "must be \"patients\" or absent (a height sweep): not a sweep table");
  }
  return true;
}

// input.patients of a patients shard: the file's ids in order (and their values).
std::vector<std::string> patient_ids(const json& input, const std::string& file) {
  const json list = input.value("patients", json());
  const std::string at = file + ": input.patients";
  if (!list.is_array() || list.size() > static_cast<size_t>(kMaxPatients)) {
    throw InputError(at, "", "missing: not a shard written by synth sweep patients");
  }
  std::vector<std::string> ids;
  for (const json& p : list) {
    if (!p.is_object() || !p.contains("id") || !p.at("id").is_string()) {
      throw InputError(at, p.dump().substr(0, 40), "every patient must be an object with its id");
    }
    ids.push_back(p.at("id").get<std::string>());
  }
  return ids;
}

// The patients as input.patients records them: id and the file's values.
json patients_json(const std::vector<DesignCase>& cases) {
  json list = json::array();
  for (const DesignCase& c : cases) {
    list.push_back(c.measured ? json{{"id", c.id}, {"thigh_m", c.thigh}, {"shank_m", c.shank}} : json{{"id", c.id}, {"height_m", c.height}});
  }
  return list;
}

int write_table(json rows, const json& input, bool patients, const std::string& output_file, const std::string& csv_file,
                const std::string& report_file, bool json_stdout, const std::vector<std::string>& inputs,
                std::ostream& out, std::ostream& err) {
  if (!patients) sort_rows(&rows);  // a patients table keeps the file's order
  json doc;
  doc["synth_version"] = SYNTH_VERSION;
  if (patients) doc["kind"] = "patients";
  doc["input"] = input;
  const std::vector<std::string> columns = columns_of(patients, input);
  doc["columns"] = columns;
  doc["rows"] = rows;
  const std::string text = doc.dump(1) + "\n";
  write_outputs({{"-o", output_file, text},
                 {"--csv", csv_file, csv_file.empty() ? "" : csv(rows, columns)},
                 {"--report", report_file, report_file.empty() ? "" : sweep_report_html(doc)}},
                inputs);
  int passed = 0;
  for (const json& r : rows) passed += r.at("passed").get<bool>() ? 1 : 0;
  // Every design failed: the table is written (it says why), the status is 3.
  const int status = !rows.empty() && passed == 0 ? 3 : 0;
  if (status != 0) err << "synth sweep: none of the " << rows.size() << " designs passed every check\n";
  if (json_stdout) {
    out << text;
    return status;
  }
  out << std::fixed << std::setprecision(4);
  if (patients) out << std::left << std::setw(12) << "id" << std::right;
  out << "  H (m)  thigh  shank  pass      J (m)  crank (m)   b/a    c/a    d/a    e/a  gamma  lag (deg)  cam pivot (m)\n";
  for (const json& r : rows) {
    if (patients) out << std::left << std::setw(12) << r.at("id").get<std::string>() << std::right;
    out << std::setw(7) << r.at("height_m").get<double>() << std::setw(7) << r.at("thigh_m").get<double>() << std::setw(7)
        << r.at("shank_m").get<double>() << std::setw(6) << (r.at("passed").get<bool>() ? "yes" : "NO");
    if (!r.contains("sum_distance_m")) {
      out << "  " << r.value("failure", std::string()) << "\n";
      continue;
    }
    out << std::setw(11) << r.at("sum_distance_m").get<double>() << std::setw(11) << r.at("crank_m").get<double>()
        << std::setprecision(3);
    for (const char* k : {"b_over_a", "c_over_a", "d_over_a", "e_over_a"}) out << std::setw(7) << r.at(k).get<double>();
    out << std::setprecision(2) << std::setw(7) << r.at("gamma_deg").get<double>() << std::setw(11)
        << r.at("timing_lag_range_deg").get<double>() << std::setprecision(4);
    if (r.contains("pivot_distance_m")) out << std::setw(15) << r.at("pivot_distance_m").get<double>();
    if (r.contains("size")) out << "  size " << (r.at("size").is_string() ? r.at("size").get<std::string>() : r.at("size").dump());
    if (!r.at("passed").get<bool>()) out << "  " << r.value("failure", std::string());
    out << "\n";
  }
  out << passed << " of " << rows.size() << " designs passed every check\n";
  if (!output_file.empty()) out << "written to " << output_file << "\n";
  if (!report_file.empty()) out << "report: " << report_file << "\n";
  return status;
}

}  // namespace

const std::vector<std::string>& sweep_columns() { return kColumns; }

json sweep_row(double height, double thigh, double shank, const DesignRun* run, const std::string& failure) {
  json r = {{"height_m", height}, {"thigh_m", thigh}, {"shank_m", shank}, {"passed", run != nullptr && failure.empty()}};
  if (!failure.empty()) r["failure"] = failure;
  if (!run) return r;
  const problems::LinkageEvaluation& ev = run->linkage.result.evaluation;
  const geometry::FourBar& fb = run->linkage.result.design.linkage;
  r["sum_distance_m"] = ev.sum_distance;
  r["rms_distance_m"] = ev.rms_distance;
  r["crank_m"] = fb.crank();
  r["b_over_a"] = fb.coupler() / fb.crank();
  r["c_over_a"] = fb.rocker() / fb.crank();
  r["d_over_a"] = fb.frame() / fb.crank();
  r["e_over_a"] = fb.p[geometry::kPointDistance] / fb.crank();
  r["gamma_deg"] = rad_to_deg(std::remainder(fb.p[geometry::kPointAngle], kTwoPi));
  r["transmission_min_deg"] = rad_to_deg(ev.transmission_min);
  r["transmission_max_deg"] = rad_to_deg(ev.transmission_max);
  r["timing_lag_range_deg"] = rad_to_deg(ev.lag_range);
  r["timing_degree"] = run->timing.timing.degree;
  r["hip_F_deg2"] = run->timing.timing.joints.hip_F_deg2;
  r["knee_F_deg2"] = run->timing.timing.joints.knee_F_deg2;
  r["follower_amplitude_deg"] = run->timing.follower.fit.amplitude_deg;
  const problems::CamDesign& d = run->cam.design;
  r["pivot_distance_m"] = d.pivot_distance;
  r["prime_radius_m"] = d.prime_radius;
  r["base_radius_m"] = d.base_radius;
  r["alpha_max_deg"] = rad_to_deg(run->cam.spec.alpha_max);
  r["max_pressure_angle_deg"] = rad_to_deg(d.max_pressure_angle);
  r["max_crank_error_deg"] = run->cam.simulation.max_crank_error_deg;
  r["phase_shift_percent"] = run->cam.simulation.phase_shift_percent;
  r["shaft_clearance_m"] = run->cam.simulation.shaft_clearance_m;
  // The safety stage's (absent for a design that never reached it).
  if (!run->safety.doc.is_null()) {
    const SafetyStage& s = run->safety;
    r["reach_margin_m"] = s.motion.reach_margin;
    r["tolerance_reach_margin_m"] = s.tolerance.worst_reach_margin;
    r["machines_overreaching"] = s.tolerance.overreaching;
    r["hip_window_m"] = s.window.box_half_width;
  }
  // The dynamics stage's (likewise).
  if (!run->dynamics.doc.is_null()) {
    const json& d = run->dynamics.doc;
    r["max_input_torque_nm"] = d["max_input_torque_nm"];
    r["max_input_power_w"] = d["max_input_power_w"];
    r["max_contact_stress_pa"] = d["contact"]["max_stress_pa"];
    r["spring_preload_nm"] = d["spring"]["preload_nm"];
  }
  return r;
}

namespace {

// The options' checks every sweep makes first, and this run's shard.
Shard check_run_options(const SweepRunOptions& o, const std::vector<std::string>& inputs) {
  check_outputs({{"-o", o.output_file, ""}, {"--csv", o.csv_file, ""}, {"--report", o.report_file, ""}}, inputs);
  require_jobs(o.jobs);
  return parse_shard(o.shard, "--shard");
}

// The configuration every design of a sweep starts from.
DesignConfig sweep_base_config(const SweepRunOptions& o) {
  DesignConfig base;
  base.cam.cross_check = false;  // the Ipopt cross-check of every cam is for single designs (set it back with --set)
  load_design_config(o.config_file, o.settings, &base);
  base.linkage.quiet = base.timing.quiet = base.cam.quiet = true;
  base.cam.samples = std::min(base.cam.samples, 3600);
  return base;
}

}  // namespace

int run_sweep_heights(const SweepHeightsOptions& o, std::ostream& out, std::ostream& err) {
  const Shard shard = check_run_options(o, {o.config_file});
  require_in_range("--from", o.from, 0.5, 2.5, "m (heights within 0.5-2.5 m)");
  require_in_range("--to", o.to, 0.5, 2.5, "m (heights within 0.5-2.5 m)");
  require_in_range("--step", o.step, 0.0, 2.0, "m");
  if (!(o.step > 0)) throw InputError("--step", number_text(o.step), "must be > 0 m");
  if (o.from > o.to) throw InputError("--from", number_text(o.from), "must be <= --to (" + number_text(o.to) + " m)");
  if ((o.to - o.from) / o.step > kMaxGridValues) {
    throw InputError("--step", number_text(o.step), "gives " + number_text(std::floor((o.to - o.from) / o.step) + 1) +
                                                        " heights from " + number_text(o.from) + " to " + number_text(o.to) +
                                                        " m: at most " + std::to_string(kMaxGridValues + 1));
  }
  const std::vector<double> heights = range_values(number_text_exact(o.from) + ":" + number_text_exact(o.to) + ":" +
                                                       number_text_exact(o.step), "--from/--to/--step");
  for (double h : heights) {
    if (h < kMinHeightM || h > kMaxHeightM) throw InputError("--from/--to", std::to_string(h), "heights must be within 0.5-2.5 m");
  }
  const std::vector<double> thigh = o.thigh_ratio.empty() ? std::vector<double>{problems::kThighOverHeight} : range_values(o.thigh_ratio, "--thigh-ratio");
  const std::vector<double> shank = o.shank_ratio.empty() ? std::vector<double>{problems::kShankOverHeight} : range_values(o.shank_ratio, "--shank-ratio");
  if (heights.size() * thigh.size() * shank.size() > static_cast<size_t>(kMaxGridValues + 1)) {
    throw InputError("--from/--to/--step x --thigh-ratio x --shank-ratio",
                     std::to_string(heights.size()) + " x " + std::to_string(thigh.size()) + " x " + std::to_string(shank.size()),
                     "at most " + std::to_string(kMaxGridValues + 1) + " designs in one grid (each shard runs a slice of it)");
  }
  const DesignConfig base = sweep_base_config(o);
  // The whole grid, then this shard's interleaved slice of it.
  const bool measured = !o.thigh_ratio.empty() || !o.shank_ratio.empty();
  std::vector<DesignCase> cases;
  for (double h : heights) {
    for (double t : thigh) {
      for (double s : shank) cases.push_back({h, t * h, s * h, measured, "", "--from/--to/--step", "--thigh-ratio", "--shank-ratio"});
    }
  }
  const std::vector<json> rows = design_cases(cases, shard.slice(cases), base, o.jobs, o.independent, o.quiet, err);
  json input = {{"from", o.from}, {"to", o.to}, {"step", o.step}, {"thigh_ratio", o.thigh_ratio},
                {"shank_ratio", o.shank_ratio}, {"config", config_to_json(base)}, {"shard", o.shard},
                {"mode", o.independent ? "independent" : "similar"}};
  return write_table(json(rows), input, false, o.output_file, o.csv_file, o.report_file, o.json_stdout, {o.config_file}, out, err);
}

int run_sweep_patients(const SweepPatientsOptions& o, std::ostream& out, std::ostream& err) {
  const Shard shard = check_run_options(o, {o.config_file, o.patients_file, o.family_file});
  const std::vector<DesignCase> cases = load_patients_file(o.patients_file, "FILE");
  const DesignConfig base = sweep_base_config(o);
  const std::vector<DesignCase> mine = shard.slice(cases);
  std::optional<FamilyLookup> family;
  if (!o.family_file.empty()) family = load_family(read_json_file(o.family_file, "--family"), o.family_file);
  std::vector<json> rows = design_cases(cases, mine, base, o.jobs, o.independent, o.quiet, err);
  for (size_t i = 0; i < rows.size(); ++i) {
    rows[i]["id"] = mine[i].id;
    if (family) rows[i].update(family_fields(*family, rows[i].at("height_m").get<double>()));
  }
  json input = {{"patients_file", o.patients_file}, {"patients", patients_json(cases)}, {"config", config_to_json(base)},
                {"shard", o.shard}, {"mode", o.independent ? "independent" : "similar"}};
  if (family) input["family"] = {{"file", o.family_file}, {"columns", family_columns(*family)}};
  return write_table(json(rows), input, true, o.output_file, o.csv_file, o.report_file, o.json_stdout,
                     {o.config_file, o.patients_file, o.family_file}, out, err);
}

int run_sweep_merge(const SweepMergeOptions& o, std::ostream& out, std::ostream& err) {
  if (o.inputs.empty()) throw InputError("FILES", "", "give the shard JSON files to merge");
  check_outputs({{"-o", o.output_file, ""}, {"--csv", o.csv_file, ""}, {"--report", o.report_file, ""}}, o.inputs);
  std::vector<std::pair<std::string, json>> shards;
  for (const std::string& f : o.inputs) shards.emplace_back(f, read_json_file(f, "FILES"));
  const MergedSweep merged = merge_sweep_shards(shards);
  return write_table(merged.rows, merged.input, merged.patients, o.output_file, o.csv_file, o.report_file, o.json_stdout,
                     o.inputs, out, err);
}

namespace {

// The rows of patients shards in the order of input.patients, each patient exactly once.
json rows_by_id(const json& rows, const std::vector<std::string>& ids) {
  std::map<std::string, const json*> by_id;
  for (const json& r : rows) {
    const std::string id = r.at("id").get<std::string>();
    if (!by_id.emplace(id, &r).second) throw InputError("FILES", "", "patient " + id + " appears in two shards");
  }
  json ordered = json::array();
  for (const std::string& id : ids) {
    const auto it = by_id.find(id);
    if (it == by_id.end()) throw InputError("FILES", "", "patient " + id + " is in no shard");
    ordered.push_back(*it->second);
    by_id.erase(it);
  }
  if (!by_id.empty()) throw InputError("FILES", "", "patient " + by_id.begin()->first + " of a shard is not in the patients file");
  return ordered;
}

}  // namespace

MergedSweep merge_sweep_shards(const std::vector<std::pair<std::string, json>>& files) {
  if (files.empty()) throw InputError("FILES", "", "give the shard JSON files to merge");
  json rows = json::array(), input;
  bool patients = false;
  std::vector<std::string> ids;
  ShardSet labels;
  for (const auto& [f, doc] : files) {
    if (!doc.is_object()) throw InputError(f, "", "must be a JSON object: not a sweep table");
    const bool mine = patients_table(doc, f);
    if (input.is_null()) {
      patients = mine;
    } else if (mine != patients) {
      throw InputError(f + ": kind", mine ? "patients" : "heights", std::string("the first shard is of sweep ") +
                                                                       (patients ? "patients" : "heights") +
                                                                       ": heights and patients shards do not mix");
    }
    const std::string producer = patients ? "synth sweep patients" : "synth sweep heights";
    if (!doc.contains("rows")) throw InputError(f + ": rows", "", "missing: not a sweep table");
    if (!doc.at("rows").is_array()) throw InputError(f + ": rows", doc.at("rows").dump().substr(0, 40), "must be an array of rows");
    for (size_t i = 0; i < doc.at("rows").size(); ++i) {
      check_shard_row(doc.at("rows")[i], f + ": rows[" + std::to_string(i) + "]", patients);
    }
    labels.add(f, shard_label(doc, f, producer), producer);
    if (input.is_null()) {
      input = doc.value("input", json());
      if (patients) ids = patient_ids(input, f);
    } else if (doc.value("input", json()).value("config", json()) != input.value("config", json())) {
      throw InputError(f + ": input.config", "", "differs from the first shard's: these shards are not one sweep");
    } else if (patients && doc.at("input").value("patients", json()) != input.value("patients", json())) {
      throw InputError(f + ": input.patients", "", "differs from the first shard's: these shards are not of one patients file");
    } else if (doc.value("input", json()).value("family", json()) != input.value("family", json())) {
      throw InputError(f + ": input.family", "", "differs from the first shard's: these shards are not of one family");
    } else if (doc.value("input", json()).value("mode", json()) != input.value("mode", json())) {
      throw InputError(f + ": input.mode", doc.value("input", json()).value("mode", json()).dump(),
                       "differs from the first shard's (" + input.value("mode", json()).dump() + "): these shards are not one sweep");
    }
    for (const json& r : doc.at("rows")) rows.push_back(r);
  }
  labels.require_complete();
  if (patients) {
    rows = rows_by_id(rows, ids);
  } else {
    sort_rows(&rows);
    for (size_t i = 1; i < rows.size(); ++i) {
      if (rows[i].at("height_m") == rows[i - 1].at("height_m") && rows[i].at("thigh_m") == rows[i - 1].at("thigh_m") &&
          rows[i].at("shank_m") == rows[i - 1].at("shank_m")) {
        throw InputError("FILES", "", "the same design appears in two shards (height " + rows[i].at("height_m").dump() + ")");
      }
    }
  }
  input["shard"] = "merged from " + std::to_string(files.size()) + " files";
  return {rows, input, patients};
}

}  // namespace synth
