#include "synth/commands/tradeoff_command.h"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "common/input_error.h"
#include "common/number_list.h"
#include "common/number_text.h"
#include "common/option_range.h"
#include "common/read_json.h"
#include "common/units.h"
#include "problems/machine/tradeoff_front.h"
#include "synth/io/atomic_file.h"
#include "synth/commands/design_cases.h"
#include "synth/io/json_csv.h"
#include "synth/io/shard.h"
#include "synth/commands/sweep_command.h"
#include "synth/report/tradeoff_report.h"

namespace synth {
namespace {

using nlohmann::json;

// The pressure-angle check of synth design allows the limit plus this.
constexpr double kAlphaToleranceDeg = 0.01;
// A size bound without a base radius bound takes the dissertation's built cam's proportion.
constexpr double kBaseOverPivot = 0.086 / 0.291;
constexpr int kMaxCells = 1000;
constexpr double kMaxPivotBound = 10.0;  // m

// The columns of the front (CSV header and JSON keys), in order.
const std::vector<std::string> kColumns = {
    "alpha_max_deg", "max_pivot_distance_m", "max_base_radius_m", "passed", "sum_distance_m", "pivot_distance_m",
    "base_radius_m", "max_pressure_angle_deg", "cam_direction", "carried", "designed_alpha_max_deg",
    "designed_max_pivot_distance_m", "designed_max_base_radius_m", "rms_distance_m", "crank_m", "b_over_a", "c_over_a",
    "d_over_a", "e_over_a", "gamma_deg", "transmission_min_deg", "transmission_max_deg", "timing_lag_range_deg",
    "prime_radius_m", "max_crank_error_deg", "phase_shift_percent", "shaft_clearance_m", "reach_margin_m",
    "tolerance_reach_margin_m", "machines_overreaching", "hip_window_m", "max_input_torque_nm", "max_input_power_w",
    "max_contact_stress_pa", "spring_preload_nm", "failure"};
const char* const kBoundKeys[] = {"alpha_max_deg", "max_pivot_distance_m", "max_base_radius_m"};

struct Bounds {
  double alpha_deg, pivot, base;
};

std::vector<double> parse_alphas(const std::string& text) {
  std::vector<double> out;
  std::stringstream ss(text);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    double a = 0;
    try {
      a = parse_number_list(cell, ',', 1, "--alpha", "")[0];
    } catch (const InputError&) {
      throw InputError("--alpha", text, "expected degrees separated by commas, e.g. 35,40,50");
    }
    problems::require_alpha_max("--alpha", a);
    if (std::find(out.begin(), out.end(), a) != out.end()) {
      throw InputError("--alpha", text, number_text(a) + " deg is given twice: each limit once (a cell would be designed twice)");
    }
    out.push_back(a);
  }
  if (out.empty() || text.back() == ',') throw InputError("--alpha", text, "expected degrees separated by commas, e.g. 35,40,50");
  return out;
}

// "PIVOT[/BASE],...": metres.
std::vector<std::pair<double, double>> parse_size_bounds(const std::string& text) {
  const std::string expected = "PIVOT[/BASE] in m separated by commas, e.g. 0.291/0.086,0.5";
  std::vector<std::pair<double, double>> out;
  std::stringstream ss(text);
  std::string cell;
  while (std::getline(ss, cell, ',')) {
    const bool base_given = cell.find('/') != std::string::npos;
    std::vector<double> v;
    try {
      v = parse_number_list(cell, '/', base_given ? 2 : 1, "--size-bounds", expected);
    } catch (const InputError&) {
      throw InputError("--size-bounds", text, "expected " + expected);
    }
    const double pivot = v[0], base = base_given ? v[1] : kBaseOverPivot * v[0];
    if (!(pivot > 0 && pivot <= kMaxPivotBound)) {
      throw InputError("--size-bounds", text, "a pivot distance bound must be in (0, " + number_text(kMaxPivotBound) + "] m, got " + number_text(pivot));
    }
    if (!(base > 0 && base < pivot)) {
      throw InputError("--size-bounds", text, "a base radius bound must be in (0, the pivot bound " + number_text(pivot) + ") m, got " + number_text(base));
    }
    if (std::find(out.begin(), out.end(), std::make_pair(pivot, base)) != out.end()) {
      throw InputError("--size-bounds", text, number_text(pivot) + "/" + number_text(base) + " m is given twice: each bound once");
    }
    out.emplace_back(pivot, base);
  }
  if (out.empty() || text.back() == ',') throw InputError("--size-bounds", text, "expected " + expected);
  return out;
}

std::vector<Bounds> grid_of(const json& input) {
  std::vector<Bounds> g;
  for (const json& a : input.at("alpha_deg")) {
    for (const json& s : input.at("size_bounds")) g.push_back({a.get<double>(), s.at(0).get<double>(), s.at(1).get<double>()});
  }
  return g;
}

bool same_cell(const json& row, const Bounds& b) {
  return row.at("alpha_max_deg").get<double>() == b.alpha_deg && row.at("max_pivot_distance_m").get<double>() == b.pivot &&
         row.at("max_base_radius_m").get<double>() == b.base;
}

json cell_row(const Bounds& b, const DesignRun* run, const std::string& failure) {
  json r = sweep_row(0, 0, 0, run, failure);
  for (const char* k : {"height_m", "thigh_m", "shank_m"}) r.erase(k);
  r["alpha_max_deg"] = b.alpha_deg;
  r["max_pivot_distance_m"] = b.pivot;
  r["max_base_radius_m"] = b.base;
  if (run) r["cam_direction"] = run->cam.spec.cam_direction > 0 ? "ccw" : "cw";
  return r;
}

problems::TradeoffCell front_cell(const json& r) {
  problems::TradeoffCell c;
  c.alpha_max_deg = r.at("alpha_max_deg").get<double>();
  c.max_pivot_distance = r.at("max_pivot_distance_m").get<double>();
  c.max_base_radius = r.at("max_base_radius_m").get<double>();
  c.passed = r.at("passed").get<bool>();
  if (c.passed) {
    c.sum_distance = r.at("sum_distance_m").get<double>();
    c.max_pressure_angle_deg = r.at("max_pressure_angle_deg").get<double>();
    c.pivot_distance = r.at("pivot_distance_m").get<double>();
    c.base_radius = r.at("base_radius_m").get<double>();
  }
  return c;
}

// The published designs apply to the patient and follower they were made for.
bool references_apply(const json& config) {
  const json& l = config.at("linkage");
  const json& c = config.at("cam");
  const auto unset = [&l](const char* key) {
    const json v = l.value(key, json());
    return v.is_null() || v == json("");
  };
  const json height = l.value("height_m", json());  // null: the default, 1.75 m
  const bool patient = (height.is_null() || height == json(1.75)) && unset("thigh_m") && unset("shank_m") &&
                       unset("gait_file") && unset("points_file");
  return patient && c.value("follower_length_m", json()) == json(0.2) && c.value("roller_ratio", json()) == json(0.2);
}

// The cells as they were run; a complete grid also gets its front.
int write_tradeoff(json doc, const std::string& output_file, const std::string& csv_file, const std::string& report_file,
                   bool json_stdout, const std::vector<std::string>& inputs, std::ostream& out, std::ostream& err) {
  const std::string label = doc.at("input").at("shard").get<std::string>();
  const bool whole = label == "1/1" || label.rfind("merged", 0) == 0;
  if (whole) doc = with_tradeoff_front(std::move(doc));
  if (!whole && !report_file.empty()) {
    throw InputError("--report", report_file, "needs the whole grid: merge the shards (synth tradeoff merge) and report that");
  }
  const std::string text = doc.dump(1) + "\n";
  const json& table = whole ? doc.at("front") : doc.at("cells");
  write_outputs({{"-o", output_file, text},
                 {"--csv", csv_file, csv_file.empty() ? "" : json_rows_to_csv(kColumns, table)},
                 {"--report", report_file, report_file.empty() ? "" : tradeoff_report_html(doc)}},
                inputs);
  int passed = 0;
  for (const json& r : table) passed += r.at("passed").get<bool>() ? 1 : 0;
  const int status = !table.empty() && passed == 0 ? 3 : 0;
  if (status != 0) err << "synth tradeoff: no cell of the " << table.size() << " has a design that passes every check\n";
  if (json_stdout) {
    out << text;
    return status;
  }
  out << (whole ? "front (each cell: the best design of the grid that meets its bounds)\n"
                : "cells of this shard (merge every shard for the front)\n");
  out << "  alpha_max  pivot <=  base <=      J (m)  cam  pivot (m)  base (m)  max alpha  designed at\n";
  for (const json& r : table) {
    out << std::fixed << std::setprecision(1) << std::setw(11) << r.at("alpha_max_deg").get<double>() << std::setprecision(3)
        << std::setw(10) << r.at("max_pivot_distance_m").get<double>() << std::setw(9) << r.at("max_base_radius_m").get<double>();
    if (!r.at("passed").get<bool>()) {
      out << "  none: " << r.value("failure", std::string()) << "\n";
      continue;
    }
    out << std::setprecision(4) << std::setw(11) << r.at("sum_distance_m").get<double>() << std::setw(5)
        << r.at("cam_direction").get<std::string>() << std::setw(11) << r.at("pivot_distance_m").get<double>() << std::setw(10)
        << r.at("base_radius_m").get<double>() << std::setprecision(2) << std::setw(11) << r.at("max_pressure_angle_deg").get<double>();
    if (r.value("carried", false)) {
      out << "  " << std::setprecision(1) << r.at("designed_alpha_max_deg").get<double>() << " deg, " << std::setprecision(3)
          << r.at("designed_max_pivot_distance_m").get<double>() << "/" << r.at("designed_max_base_radius_m").get<double>();
    } else {
      out << "  this cell";
    }
    out << "\n";
  }
  for (const json& ref : doc.value("references", json::array())) {
    out << "  " << ref.at("label").get<std::string>() << " (J " << std::setprecision(4) << ref.at("sum_distance_m").get<double>()
        << " m, " << std::setprecision(0) << ref.at("alpha_max_deg").get<double>() << " deg, pivot " << std::setprecision(3)
        << ref.at("pivot_distance_m").get<double>() << " m, base " << ref.at("base_radius_m").get<double>() << " m): ";
    const json& by = ref.at("matched_or_beaten_by");
    if (by.is_null()) {
      out << "no design of the grid matches it in every figure\n";
    } else {
      out << "matched or beaten by the design at " << std::setprecision(1) << by.at("designed_alpha_max_deg").get<double>()
          << " deg, " << std::setprecision(3) << by.at("designed_max_pivot_distance_m").get<double>() << "/"
          << by.at("designed_max_base_radius_m").get<double>() << " m (J " << std::setprecision(4)
          << by.at("sum_distance_m").get<double>() << " m)\n";
    }
  }
  out << passed << " of " << table.size() << (whole ? " cells have a design that passes every check\n" : " cells passed\n");
  if (!output_file.empty()) out << "written to " << output_file << "\n";
  if (!report_file.empty()) out << "report: " << report_file << "\n";
  return status;
}

// A cell row of a shard file, checked before anything is merged.
void check_cell_row(const json& r, const std::string& where) {
  if (!r.is_object()) throw InputError(where, r.dump().substr(0, 40), "must be an object");
  if (!r.contains("passed") || !r.at("passed").is_boolean()) {
    throw InputError(where + ".passed", r.value("passed", json()).dump().substr(0, 40), "must be true or false");
  }
  std::vector<std::string> numbers(std::begin(kBoundKeys), std::end(kBoundKeys));
  if (r.at("passed").get<bool>()) {
    for (const char* k : {"sum_distance_m", "max_pressure_angle_deg", "pivot_distance_m", "base_radius_m"}) numbers.push_back(k);
    if (!r.contains("cam_direction") || (r.at("cam_direction") != "cw" && r.at("cam_direction") != "ccw")) {
      throw InputError(where + ".cam_direction", r.value("cam_direction", json()).dump().substr(0, 40), "must be \"cw\" or \"ccw\"");
    }
  }
  for (const std::string& k : numbers) {
    if (!r.contains(k)) throw InputError(where + "." + k, "", "missing");
    const json& v = r.at(k);
    if (!v.is_number() || !std::isfinite(v.get<double>())) throw InputError(where + "." + k, v.dump().substr(0, 40), "must be a finite number");
  }
  for (const auto& [k, v] : r.items()) {
    const bool text = k == "failure" || k == "cam_direction";
    if (text ? !v.is_string() : !(v.is_null() || v.is_boolean() || (v.is_number() && std::isfinite(v.get<double>())))) {
      throw InputError(where + "." + k, v.dump().substr(0, 40), text ? "must be a string" : "must be a finite number");
    }
  }
}

// The grid of a shard's input: alpha_deg and size_bounds as run_tradeoff writes them.
void check_grid(const json& input, const std::string& file) {
  const json a = input.value("alpha_deg", json()), s = input.value("size_bounds", json());
  if (!a.is_array() || a.empty() || a.size() > kMaxCells) throw InputError(file + ": input.alpha_deg", "", "must be an array of limits (deg)");
  if (!s.is_array() || s.empty() || a.size() * s.size() > kMaxCells) {
    throw InputError(file + ": input.size_bounds", "", "must be an array of [pivot, base] bounds (m)");
  }
  const auto within = [](const json& v, double lo, double hi) { return v.is_number() && v.get<double>() > lo && v.get<double>() < hi; };
  for (const json& v : a) {
    if (!v.is_number()) throw InputError(file + ": input.alpha_deg", v.dump(), "must be a limit in deg");
    problems::require_alpha_max(file + ": input.alpha_deg", v.get<double>());
  }
  for (const json& v : s) {
    if (!v.is_array() || v.size() != 2 || !within(v[0], 0, kMaxPivotBound * (1 + 1e-12)) || !within(v[1], 0, kMaxPivotBound)) {
      throw InputError(file + ": input.size_bounds", v.dump().substr(0, 40),
                       "must be [pivot, base], each in (0, " + number_text(kMaxPivotBound) + "] m");
    }
  }
  if (!input.contains("config") || !input.at("config").is_object()) {
    throw InputError(file + ": input.config", "", "missing: not a shard written by synth tradeoff");
  }
  for (const char* section : {"linkage", "cam"}) {
    if (!input.at("config").contains(section) || !input.at("config").at(section).is_object()) {
      throw InputError(file + ": input.config." + section, "", "missing: not a shard written by synth tradeoff");
    }
  }
}

}  // namespace

const std::vector<std::string>& tradeoff_columns() { return kColumns; }

json with_tradeoff_front(json doc) {
  json& cells = doc.at("cells");
  std::vector<problems::TradeoffCell> fc;
  for (const json& r : cells) fc.push_back(front_cell(r));
  const std::vector<bool> best = problems::non_dominated(fc);
  for (size_t i = 0; i < cells.size(); ++i) {
    if (fc[i].passed) cells[i]["non_dominated"] = static_cast<bool>(best[i]);
  }
  const std::vector<problems::TradeoffEntry> entries = problems::tradeoff_front(fc, kAlphaToleranceDeg);
  json front = json::array();
  for (size_t i = 0; i < cells.size(); ++i) {
    const problems::TradeoffEntry& e = entries[i];
    json row;
    if (e.design == problems::TradeoffEntry::kNone) {
      row = {{"passed", false}, {"failure", cells[i].value("failure", std::string("no design meets these bounds"))}};
    } else {
      row = cells[e.design];
      row["carried"] = e.carried;
      for (const char* k : kBoundKeys) row[std::string("designed_") + k] = cells[e.design].at(k);
    }
    for (const char* k : kBoundKeys) row[k] = cells[i].at(k);
    front.push_back(row);
  }
  doc["front"] = front;
  json refs = json::array();
  if (references_apply(doc.at("input").at("config"))) {
    for (const problems::TradeoffReference& r : problems::tradeoff_references()) {
      const size_t j = problems::dominating_design(fc, r, kAlphaToleranceDeg);
      json by = nullptr;
      if (j != problems::TradeoffEntry::kNone) {
        by = {{"sum_distance_m", fc[j].sum_distance}, {"pivot_distance_m", fc[j].pivot_distance},
              {"base_radius_m", fc[j].base_radius}, {"max_pressure_angle_deg", fc[j].max_pressure_angle_deg}};
        for (const char* k : kBoundKeys) by[std::string("designed_") + k] = cells[j].at(k);
      }
      refs.push_back({{"label", r.label}, {"sum_distance_m", r.sum_distance}, {"alpha_max_deg", r.alpha_max_deg},
                      {"pivot_distance_m", r.pivot_distance}, {"base_radius_m", r.base_radius}, {"matched_or_beaten_by", by}});
    }
  }
  doc["references"] = refs;
  return doc;
}

int run_tradeoff(const TradeoffOptions& o, std::ostream& out, std::ostream& err) {
  check_outputs({{"-o", o.output_file, ""}, {"--csv", o.csv_file, ""}, {"--report", o.report_file, ""}}, {o.config_file});
  require_jobs(o.jobs);
  const Shard shard = parse_shard(o.shard, "--shard");
  if (!shard.whole() && !o.report_file.empty()) {
    throw InputError("--report", o.report_file, "needs the whole grid: merge the shards (synth tradeoff merge) and report that");
  }
  const std::vector<double> alphas = parse_alphas(o.alphas);
  const std::vector<std::pair<double, double>> sizes = parse_size_bounds(o.size_bounds);
  if (alphas.size() * sizes.size() > kMaxCells) {
    throw InputError("--alpha", o.alphas, "with --size-bounds gives " + std::to_string(alphas.size() * sizes.size()) +
                                              " designs: at most " + std::to_string(kMaxCells));
  }
  DesignConfig base;
  load_design_config(o.config_file, o.settings, &base, shortcut_settings(o.patient));
  base.linkage.quiet = base.timing.quiet = base.cam.quiet = true;
  json input = {{"alpha_deg", alphas}, {"size_bounds", json::array()}, {"config", config_to_json(base)}, {"shard", o.shard}};
  for (const auto& [p, b] : sizes) input["size_bounds"].push_back({p, b});
  const std::vector<Bounds> mine = shard.slice(grid_of(input));
  std::vector<DesignConfig> configs;
  for (const Bounds& b : mine) {
    DesignConfig c = base;
    c.cam.alpha_max_deg = b.alpha_deg;
    c.cam.max_pivot_distance_m = b.pivot;
    c.cam.max_base_radius_m = b.base;
    c.origin["cam.alpha_max_deg"] = "--alpha";
    c.origin["cam.max_pivot_distance_m"] = c.origin["cam.max_base_radius_m"] = "--size-bounds";
    configs.push_back(c);
  }
  std::vector<json> rows(mine.size());
  CaseInputErrors bad_input(mine.size());  // the configuration's fault, not the cell's
  int done = 0;
#pragma omp parallel for schedule(dynamic) num_threads(o.jobs)
  for (long i = 0; i < static_cast<long>(mine.size()); ++i) {
    const size_t k = static_cast<size_t>(i);
    std::ostringstream quiet;
    std::string failure;
    try {
      const DesignRun run = run_pipeline(configs[k], quiet);
      if (run.outcome.solved()) {
        rows[k] = cell_row(mine[k], &run, "");
      } else {
        failure = run.outcome.reason;
      }
    } catch (const InfeasibleError& e) {  // a dead end no stage turned into its outcome: this cell's
      failure = e.what();
    } catch (const InputError& e) {
      bad_input.set(k, e);
      failure = e.what();
    }
    if (!failure.empty()) rows[k] = cell_row(mine[k], nullptr, failure);
#pragma omp critical
    {
      ++done;
      if (!o.quiet) {
        err << "  " << done << "/" << mine.size() << " alpha_max " << number_text(mine[k].alpha_deg) << " deg, pivot <= "
            << number_text(mine[k].pivot) << " m, base <= " << number_text(mine[k].base) << " m: ";
        if (failure.empty()) {
          err << "J " << number_text(rows[k].at("sum_distance_m").get<double>()) << " m\n";
        } else {
          err << "no design (" << failure << ")\n";
        }
      }
    }
  }
  bad_input.rethrow_first();
  json doc = {{"synth_version", SYNTH_VERSION}, {"kind", "tradeoff"}, {"input", input}, {"columns", kColumns}, {"cells", rows}};
  return write_tradeoff(doc, o.output_file, o.csv_file, o.report_file, o.json_stdout, {o.config_file}, out, err);
}

json merge_tradeoff_shards(const std::vector<std::pair<std::string, json>>& files) {
  if (files.empty()) throw InputError("FILES", "", "give the shard JSON files to merge");
  ShardSet labels;
  json input;
  std::vector<json> cells;
  for (const auto& [f, doc] : files) {
    if (!doc.is_object() || doc.value("kind", json()) != "tradeoff") {
      throw InputError(f + ": kind", doc.is_object() ? doc.value("kind", json()).dump().substr(0, 40) : "", "must be \"tradeoff\": not a table of synth tradeoff");
    }
    const json in = doc.value("input", json());
    if (!in.is_object()) throw InputError(f + ": input", "", "missing: not a shard written by synth tradeoff");
    if (!in.contains("shard") || !in.at("shard").is_string()) throw InputError(f + ": input.shard", "", "missing: not a shard written by synth tradeoff");
    labels.add(f, in.at("shard").get<std::string>(), "synth tradeoff");
    check_grid(in, f);
    json same = in;
    same.erase("shard");
    if (input.is_null()) {
      input = same;
    } else if (same != input) {
      throw InputError(f + ": input", "", "differs from the first shard's (grid or configuration): these shards are not one run");
    }
    if (!doc.contains("cells") || !doc.at("cells").is_array()) throw InputError(f + ": cells", "", "must be an array of cells");
    const std::vector<Bounds> grid = grid_of(in);
    for (size_t i = 0; i < doc.at("cells").size(); ++i) {
      const json& cell = doc.at("cells")[i];
      const std::string where = f + ": cells[" + std::to_string(i) + "]";
      check_cell_row(cell, where);
      if (std::none_of(grid.begin(), grid.end(), [&](const Bounds& b) { return same_cell(cell, b); })) {
        throw InputError(where, "alpha_max_deg " + number_text(cell.at("alpha_max_deg").get<double>()) + ", max_pivot_distance_m " +
                                    number_text(cell.at("max_pivot_distance_m").get<double>()) + ", max_base_radius_m " +
                                    number_text(cell.at("max_base_radius_m").get<double>()),
                         "is not a cell of the shard's grid (input.alpha_deg x input.size_bounds)");
      }
      cells.push_back(cell);
    }
  }
  labels.require_complete();
  // The grid's cells in grid order, each exactly once.
  json ordered = json::array();
  for (const Bounds& b : grid_of(input)) {
    const json* found = nullptr;
    for (const json& c : cells) {
      if (!same_cell(c, b)) continue;
      if (found) throw InputError("FILES", "", "the cell alpha_max " + number_text(b.alpha_deg) + " deg, pivot <= " + number_text(b.pivot) + " m is in two shards");
      found = &c;
    }
    if (!found) throw InputError("FILES", "", "the cell alpha_max " + number_text(b.alpha_deg) + " deg, pivot <= " + number_text(b.pivot) + " m is in no shard's cells");
    ordered.push_back(*found);
  }
  if (ordered.size() != cells.size()) throw InputError("FILES", "", "a shard holds a cell that is not of the grid");
  input["shard"] = "merged from " + std::to_string(files.size()) + " files";
  json doc = {{"synth_version", SYNTH_VERSION}, {"kind", "tradeoff"}, {"input", input}, {"columns", kColumns}, {"cells", ordered}};
  return doc;
}

int run_tradeoff_merge(const TradeoffMergeOptions& o, std::ostream& out, std::ostream& err) {
  if (o.inputs.empty()) throw InputError("FILES", "", "give the shard JSON files to merge");
  check_outputs({{"-o", o.output_file, ""}, {"--csv", o.csv_file, ""}, {"--report", o.report_file, ""}}, o.inputs);
  std::vector<std::pair<std::string, json>> shards;
  for (const std::string& f : o.inputs) shards.emplace_back(f, read_json_file(f, "FILES"));
  return write_tradeoff(merge_tradeoff_shards(shards), o.output_file, o.csv_file, o.report_file, o.json_stdout, o.inputs, out, err);
}

}  // namespace synth
