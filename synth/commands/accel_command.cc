#include "synth/commands/accel_command.h"

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/number_list.h"
#include "common/option_range.h"
#include "common/number_text.h"
#include "common/read_file.h"
#include "common/read_json.h"
#include "common/units.h"
#include "problems/sensing/sensor_study.h"
#include "synth/io/atomic_file.h"
#include "synth/io/csv_table.h"
#include "synth/commands/unsolved_exit.h"

namespace synth {
namespace {

using nlohmann::json;
using geometry::Vec2;

const std::vector<std::string> kEncoderColumns = {"theta1_deg", "omega1", "alpha1", "theta2_deg", "omega2", "alpha2"};
const std::vector<std::string> kSegmentColumns = {"omega3", "alpha3", "theta03_deg", "omega4", "alpha4", "theta04_deg"};
const std::vector<std::string> kReadingColumns = {"a_c1x", "a_c1y", "a_c2x", "a_c2y", "a_t1x", "a_t1y", "a_t2x", "a_t2y"};

double positive(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key)) throw InputError(where + "." + key, "", "missing");
  if (!j.at(key).is_number()) throw InputError(where + "." + key, j.at(key).dump().substr(0, 40), "must be a number");
  const double v = j.at(key).get<double>();
  // In the document's own unit (m or cm): no ergometer is a thousand kilometres.
  if (!(v > 0) || !(v <= 1e8)) throw InputError(where + "." + key, number_text(v), "must be > 0 and at most 1e8");
  return v;
}

Vec2<double> point(const json& j, const char* key, const std::string& where) {
  if (!j.contains(key) || !j.at(key).is_array() || j.at(key).size() != 2 || !j.at(key)[0].is_number() ||
      !j.at(key)[1].is_number()) {
    throw InputError(where + "." + key, "", "must be [x, y]");
  }
  return {j.at(key)[0].get<double>(), j.at(key)[1].get<double>()};
}

// An accelerometer must sit on its segment: 0 >= x >= -length (the proximal
// joint at the frame origin, the distal one at (-length, 0)), |y| <= length / 2.
void check_on_segment(const Vec2<double>& r, double length, const std::string& name) {
  if (!(r.x <= 0 && r.x >= -length && std::abs(r.y) <= length / 2)) {
    throw InputError(name, "[" + number_text(r.x) + ", " + number_text(r.y) + "]",
                     "lies outside its segment (x in [-" + number_text(length) + ", 0], |y| <= " + number_text(length / 2) + ")");
  }
}

void check_params(const geometry::AccelParams& p, const std::string& where) {
  check_on_segment(p.rc1, p.calf, where + ": rc1");
  check_on_segment(p.rc2, p.calf, where + ": rc2");
  check_on_segment(p.rt1, p.thigh, where + ": rt1");
  check_on_segment(p.rt2, p.thigh, where + ": rt2");
  if (p.rc1.x == p.rc2.x && p.rc1.y == p.rc2.y) {
    throw InputError(where + ": rc2", "", "coincides with rc1: zero separation makes the 2x2 system of Eq. 3.19 singular");
  }
  if (p.rt1.x == p.rt2.x && p.rt1.y == p.rt2.y) {
    throw InputError(where + ": rt2", "", "coincides with rt1: zero separation makes the 2x2 system of Eq. 3.19 singular");
  }
}

std::vector<double> parse_list(const std::string& text, const std::string& option) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string cell;
  while (std::getline(ss, cell, ',')) v.push_back(parse_number_list(cell, ',', 1, option, "comma-separated numbers")[0]);
  if (v.empty()) throw InputError(option, text, "expected comma-separated numbers");
  return v;
}

// Bounds on the work of one error analysis (crank angles x draws, about
// 0.3 s at the defaults 360 x 2000).
constexpr int kMaxCrankSamples = 36000;
constexpr int kMaxMonteCarlo = 100000;

}  // namespace

problems::PedallingSetup pedalling_setup(const MotionOptions& m, problems::MotionMode mode, double separation) {
  problems::PedallingSetup s = problems::thesis_setup(separation, mode);
  const std::vector<double> hip = parse_number_list(m.hip, ',', 2, "--hip", "X,Y in metres");
  s.hip = {hip[0], hip[1]};
  const std::pair<const char*, double> lengths[] = {{"--crank-length", m.crank_length}, {"--pedal-length", m.pedal_length},
                                                    {"--calf-length", m.calf_length}, {"--thigh-length", m.thigh_length}};
  for (const auto& [name, v] : lengths) {
    if (!(v > 0) || !std::isfinite(v)) throw InputError(name, number_text(v), "must be a length > 0 in m");
    require_in_range(name, v, 1e-3, 10.0, "m");
  }
  if (!std::isfinite(m.crank_speed)) throw InputError("--crank-speed", number_text(m.crank_speed), "must be a finite number");
  if (m.crank_speed == 0) throw InputError("--crank-speed", number_text(m.crank_speed), "must be non-zero");
  require_in_range("--crank-speed", std::abs(m.crank_speed), 1e-3, 1000.0, "rad/s in magnitude (negative: backwards)");
  s.params.crank = m.crank_length;
  s.params.pedal = m.pedal_length;
  s.params.calf = m.calf_length;
  s.params.thigh = m.thigh_length;
  s.crank_speed = m.crank_speed;
  // The hip must reach the foot joint all round the crank.
  for (int i = 0; i < 360; ++i) {
    try {
      problems::pedalling_state(s, kTwoPi * i / 360);
    } catch (const InfeasibleError& e) {
      // Too far (the hip's fault) or too near for segments this unequal (the longer one's).
      const double th = kTwoPi * i / 360;
      const double dist = std::hypot(s.hip.x - m.crank_length * std::cos(th) - m.pedal_length * std::cos(s.pedal_angle),
                                     s.hip.y - m.crank_length * std::sin(th) - m.pedal_length * std::sin(s.pedal_angle));
      if (dist < std::abs(m.calf_length - m.thigh_length)) {
        const bool thigh = m.thigh_length > m.calf_length;
        throw InputError(thigh ? "--thigh-length" : "--calf-length", number_text(thigh ? m.thigh_length : m.calf_length),
                         std::string("longer than ") + (thigh ? "--calf-length" : "--thigh-length") + " by more than the hip's distance to the foot joint (" +
                             number_text(dist) + " m at crank " + std::to_string(i) + " deg): the leg cannot fold that far");
      }
      throw InputError("--hip", m.hip, std::string("the leg cannot follow the pedal: ") + e.what());
    }
  }
  return s;
}

geometry::AccelParams accel_params_from_json(const json& j, const std::string& origin) {
  if (!j.is_object()) throw InputError(origin, j.dump().substr(0, 40), "must be a JSON object");
  geometry::AccelParams p;
  p.crank = positive(j, "crank", origin);
  p.pedal = positive(j, "pedal", origin);
  p.calf = positive(j, "calf", origin);
  p.thigh = positive(j, "thigh", origin);
  p.rc1 = point(j, "rc1", origin);
  p.rc2 = point(j, "rc2", origin);
  p.rt1 = point(j, "rt1", origin);
  p.rt2 = point(j, "rt2", origin);
  p.g = positive(j, "g", origin);
  check_params(p, origin);
  return p;
}

geometry::AccelParams accel_params(const std::string& preset, const std::string& params_file) {
  if (!preset.empty() && !params_file.empty()) throw InputError("--params", params_file, "give either --preset or --params");
  if (!params_file.empty()) return accel_params_from_json(read_json_file(params_file, "--params"), params_file);
  if (preset.empty() || preset == "appendix") return geometry::appendix_accel_params();
  if (preset == "thesis") return problems::thesis_setup(0.20, problems::MotionMode::kThesis).params;
  throw InputError("--preset", preset, "must be appendix or thesis");
}

int run_accel(const AccelCommandOptions& o, std::ostream& out, std::ostream& err) {
  check_outputs({{"-o", o.output_file, ""}}, {o.input_file, o.params_file});
  const geometry::AccelParams p = accel_params(o.preset, o.params_file);
  if (o.input_file.empty()) throw InputError("--input", "", "required: a CSV file with a header row");
  if (o.omega_sign != "positive" && o.omega_sign != "continuity") {
    throw InputError("--omega-sign", o.omega_sign, "must be positive or continuity");
  }
  const CsvTable t = parse_csv_table(read_text_file(o.input_file, "--input", kMaxRecordingBytes), o.input_file);
  std::vector<size_t> enc, seg, rd;
  for (const auto& c : kEncoderColumns) enc.push_back(t.column(c, o.input_file));
  std::vector<std::string> header = kEncoderColumns;
  std::vector<std::vector<double>> rows;
  if (!o.inverse) {
    for (const auto& c : kSegmentColumns) seg.push_back(t.column(c, o.input_file));
    header.insert(header.end(), kSegmentColumns.begin(), kSegmentColumns.end());
    header.insert(header.end(), kReadingColumns.begin(), kReadingColumns.end());
    for (const auto& r : t.rows) {
      const geometry::LimbState<double> s{deg_to_rad(r[enc[0]]), r[enc[1]], r[enc[2]], deg_to_rad(r[enc[3]]), r[enc[4]],
                                          r[enc[5]], r[seg[0]], r[seg[1]], deg_to_rad(r[seg[2]]), r[seg[3]], r[seg[4]],
                                          deg_to_rad(r[seg[5]])};
      const geometry::Readings<double> a = geometry::accelerometer_readings(p, s);
      std::vector<double> row;
      for (size_t k : enc) row.push_back(r[k]);
      for (size_t k : seg) row.push_back(r[k]);
      for (double v : {a.c1.x, a.c1.y, a.c2.x, a.c2.y, a.t1.x, a.t1.y, a.t2.x, a.t2.y}) row.push_back(v);
      rows.push_back(row);
    }
  } else {
    for (const auto& c : kReadingColumns) rd.push_back(t.column(c, o.input_file));
    header.insert(header.end(), kSegmentColumns.begin(), kSegmentColumns.end());
    for (const char* c : {"knee_ax", "knee_ay", "hip_ax", "hip_ay", "calf_mismatch", "thigh_mismatch"}) header.push_back(c);
    // omega's sign is not in the readings: positive, or continued along the rows.
    const bool continuity = o.omega_sign == "continuity";
    geometry::OmegaContinuity calf_sign, thigh_sign;
    auto signed_omega = [&](double w2, geometry::OmegaContinuity* c) {
      return continuity ? c->next(w2) : std::sqrt(std::max(0.0, w2));
    };
    for (size_t i = 0; i < t.rows.size(); ++i) {
      const auto& r = t.rows[i];
      const geometry::Readings<double> a{{r[rd[0]], r[rd[1]]}, {r[rd[2]], r[rd[3]]}, {r[rd[4]], r[rd[5]]}, {r[rd[6]], r[rd[7]]}};
      geometry::LimbSolution<double> s;
      if (!geometry::limb_inverse(p, deg_to_rad(r[enc[0]]), r[enc[1]], r[enc[2]], deg_to_rad(r[enc[3]]), r[enc[4]],
                                  r[enc[5]], a, &s)) {
        throw InputError("accelerometer positions", "", "singular placement (zero separation)");
      }
      std::vector<double> row;
      for (size_t k : enc) row.push_back(r[k]);
      row.push_back(signed_omega(s.calf.omega2, &calf_sign));
      row.push_back(s.calf.alpha);
      row.push_back(rad_to_deg(s.calf.theta));
      row.push_back(signed_omega(s.thigh.omega2, &thigh_sign));
      row.push_back(s.thigh.alpha);
      row.push_back(rad_to_deg(s.thigh.theta));
      for (double v : {s.calf.proximal.x, s.calf.proximal.y, s.thigh.proximal.x, s.thigh.proximal.y,
                       s.calf.magnitude_mismatch, s.thigh.magnitude_mismatch}) {
        row.push_back(v);
      }
      rows.push_back(row);
    }
  }
  require_finite_rows(header, rows, t.lines, o.input_file);
  const std::string text = format_csv_table(header, rows);
  if (!o.output_file.empty()) {
    write_outputs({{"-o", o.output_file, text}}, {o.input_file, o.params_file});
    if (!o.quiet) err << "synth accel: " << rows.size() << " rows written to " << o.output_file << "\n";
  } else {
    out << text;
  }
  return 0;
}

int run_sensors(const SensorsCommandOptions& o, std::ostream& out, std::ostream& err) {
  check_outputs({{"-o", o.output_file, ""}}, {});
  const problems::MotionMode mode = problems::motion_mode(o.preset, "--preset");
  if (o.segment != "calf" && o.segment != "thigh" && o.segment != "both") {
    throw InputError("--segment", o.segment, "must be calf, thigh or both");
  }
  const std::vector<double> precision = parse_list(o.precision, "--precision");
  for (double v : precision) {
    if (!(v > 0)) throw InputError("--precision", number_text(v), "must be a percentage > 0");
    require_in_range("--precision", v, 1e-6, 100.0, "percent");
  }
  // The placement's options, checked before the error analysis runs.
  std::vector<double> band;
  if (o.optimize) {
    const double half = std::min(o.motion.calf_length, o.motion.thigh_length) / 2;
    require_in_range("--joint-margin", o.joint_margin, 0.0, half, "m (half the shorter segment)");
    require_in_range("--min-separation", o.min_separation, 1e-3, 2 * half, "m (the shorter segment)");
    band = parse_number_list(o.offset_band, ',', 2, "--offset-band", "MIN,MAX in metres");
    if (!(band[0] < band[1]) || std::abs(band[0]) > half || std::abs(band[1]) > half) {
      throw InputError("--offset-band", o.offset_band, "needs MIN < MAX, both within +-" + number_text(half) + " m of the segment line");
    }
  }
  const std::vector<double> sep = parse_number_list(o.separation, ':', 3, "--separation", "A:B:STEP in metres");
  if (!(sep[2] > 0) || sep[0] > sep[1] || (sep[1] - sep[0]) / sep[2] > 1000) {
    throw InputError("--separation", o.separation, "needs A <= B and STEP > 0 (at most 1000 values)");
  }
  if (!(sep[0] > 0)) {
    throw InputError("--separation", o.separation, "must be > 0: zero separation makes the 2x2 system of Eq. 3.19 singular");
  }
  if (o.samples < 4 || o.samples > kMaxCrankSamples) {
    throw InputError("--samples", std::to_string(o.samples), "must be in [4, " + std::to_string(kMaxCrankSamples) + "]");
  }
  if (o.monte_carlo < 0 || o.monte_carlo > kMaxMonteCarlo) {
    throw InputError("--monte-carlo", std::to_string(o.monte_carlo), "must be in [0, " + std::to_string(kMaxMonteCarlo) + "] (0: none)");
  }
  problems::SensorStudyOptions so;
  so.precision_percent = precision;
  so.calf = o.segment != "thigh";
  so.thigh = o.segment != "calf";
  so.error.crank_samples = o.samples;
  so.error.monte_carlo = o.monte_carlo;
  so.error.seed = o.seed;
  if (o.basis == "full-scale") {
    so.error.basis = problems::PrecisionBasis::kFullScale;
  } else if (o.basis != "relative") {
    throw InputError("--basis", o.basis, "must be relative or full-scale");
  }
  so.optimize_placement = o.optimize;
  if (o.optimize) {
    so.placement.joint_margin = o.joint_margin;
    so.placement.y_min = band[0];
    so.placement.y_max = band[1];
    so.placement.min_separation = o.min_separation;
    so.placement.seed = o.seed;
  }
  std::vector<problems::SeparatedSetup> setups;
  const int count = static_cast<int>(std::floor((sep[1] - sep[0]) / sep[2] + 1e-9)) + 1;
  for (int k = 0; k < count; ++k) {
    const double s = sep[0] + k * sep[2];
    setups.push_back({s, pedalling_setup(o.motion, mode, s)});
    check_params(setups.back().setup.params, "--separation " + number_text(s) + " m");
  }
  const problems::SensorStudy study =
      problems::sensor_study(setups, so, [&](const std::string& step) { if (!o.quiet) err << "  " << step << "\n"; });
  if (!study.outcome.solved()) return unsolved_exit(study.outcome, err);
  const bool monte_carlo = o.monte_carlo > 0;
  json rows = json::array();
  for (const problems::SensorErrorRow& r : study.errors) {
    const problems::SegmentError& x = r.error;
    json row = {{"precision_percent", r.precision_percent},
                {"separation_m", r.separation},
                {"segment", r.segment},
                {"max_deg_linear", x.max_linear},
                {"mean_deg_linear", x.mean_linear},
                {"max_deg_bound", x.max_bound},
                {"max_deg_monte_carlo", monte_carlo ? json(x.max_monte_carlo) : json(nullptr)},
                {"mean_deg_monte_carlo", monte_carlo ? json(x.mean_monte_carlo) : json(nullptr)}};
    if (r.segment == "calf") row["max_deg_thesis_form"] = x.max_thesis_form;
    // Over the cycle, as the thesis's Figures 3.4-3.5 plot it.
    row["curve"] = {{"crank_deg", r.crank_deg}, {"linear_deg", x.linear_deg}, {"monte_carlo_deg", x.monte_carlo_deg}};
    rows.push_back(row);
  }
  json placements = json::array();
  for (const problems::PlacementRow& r : study.placements) {
    const problems::Placement& pl = r.placement;
    placements.push_back({{"segment", pl.segment},
                          {"precision_percent", r.precision_percent},
                          {"r1_m", {pl.r1.x, pl.r1.y}},
                          {"r2_m", {pl.r2.x, pl.r2.y}},
                          {"separation_m", r.separation},
                          {"max_deg", pl.max_deg},
                          {"reference_separation_m", r.reference_separation},
                          {"reference_max_deg", pl.reference_max_deg},
                          {"status", pl.status},
                          {"starts", pl.starts}});
  }
  json doc;
  doc["synth_version"] = SYNTH_VERSION;
  doc["input"] = {{"preset", o.preset}, {"precision", o.precision}, {"separation", o.separation},
                  {"hip_m", o.motion.hip}, {"crank_length_m", o.motion.crank_length},
                  {"pedal_length_m", o.motion.pedal_length}, {"calf_length_m", o.motion.calf_length},
                  {"thigh_length_m", o.motion.thigh_length}, {"crank_speed", o.motion.crank_speed},
                  {"segment", o.segment}, {"basis", o.basis}, {"samples", o.samples},
                  {"monte_carlo", o.monte_carlo}, {"seed", o.seed}};
  doc["error"] = rows;
  if (o.optimize) doc["placement"] = placements;
  const std::string text = doc.dump(1) + "\n";
  write_outputs({{"-o", o.output_file, text}}, {});
  if (o.json_stdout) {
    out << text;
    return 0;
  }
  out << "segment  separation  precision   max (linear)  mean (linear)  max (Monte Carlo)  max (bound)   deg\n"
      << std::fixed << std::setprecision(3);
  for (const problems::SensorErrorRow& r : study.errors) {
    out << std::setw(7) << r.segment << std::setw(12) << r.separation << std::setw(10) << r.precision_percent << " %"
        << std::setw(13) << r.error.max_linear << std::setw(15) << r.error.mean_linear;
    if (monte_carlo) out << std::setw(19) << r.error.max_monte_carlo; else out << std::setw(19) << "-";
    out << std::setw(13) << r.error.max_bound << "\n";
  }
  for (const problems::PlacementRow& r : study.placements) {
    const problems::Placement& pl = r.placement;
    out << "optimal " << pl.segment << " placement at " << r.precision_percent << " %: r1 (" << pl.r1.x << ", " << pl.r1.y
        << "), r2 (" << pl.r2.x << ", " << pl.r2.y << ") m, worst case " << pl.max_deg << " deg against "
        << pl.reference_max_deg << " deg for the thesis's placement at " << r.reference_separation << " m\n";
  }
  if (!o.output_file.empty()) out << "written to " << o.output_file << "\n";
  return 0;
}

}  // namespace synth
