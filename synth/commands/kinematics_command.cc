#include "synth/commands/kinematics_command.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include <nlohmann/json.hpp>

#include "common/input_error.h"
#include "common/option_range.h"
#include "common/number_text.h"
#include "common/read_file.h"
#include "common/units.h"
#include "problems/sensing/pedalling_motion.h"
#include "problems/sensing/recording.h"
#include "synth/commands/accel_command.h"
#include "synth/io/atomic_file.h"
#include "synth/io/csv_table.h"

namespace synth {
namespace {

using nlohmann::json;

const char* kReadings[] = {"a_c1x", "a_c1y", "a_c2x", "a_c2y", "a_t1x", "a_t1y", "a_t2x", "a_t2y"};

bool has_column(const CsvTable& t, const std::string& name) {
  for (const std::string& h : t.header) {
    if (h == name) return true;
  }
  return false;
}

// Angle column: `<name>_counts` (encoder counts, unwrapped if the counter
// rolls over) or `<name>_deg`, not both (which one to believe?).
std::vector<double> angles(const CsvTable& t, const std::string& name, double cpr, const std::string& origin) {
  std::vector<double> out;
  if (has_column(t, name + "_counts") && has_column(t, name + "_deg")) {
    throw InputError(origin + ": header", name + "_counts, " + name + "_deg", "give the " + name + " angle once: counts or degrees");
  }
  if (has_column(t, name + "_counts")) {
    const size_t c = t.column(name + "_counts", origin);
    double offset = 0, previous = NAN;
    for (const auto& r : t.rows) {
      const double v = r[c];
      if (std::isfinite(previous) && std::abs(v - previous) > cpr / 2) offset += (v < previous ? cpr : -cpr);
      previous = v;
      out.push_back(kTwoPi * (v + offset) / cpr);
    }
    return out;
  }
  if (!has_column(t, name + "_deg")) {
    throw InputError(origin + ": header", "", "missing column " + name + "_counts (or " + name + "_deg)");
  }
  const size_t c = t.column(name + "_deg", origin);
  for (const auto& r : t.rows) out.push_back(deg_to_rad(r[c]));
  return out;
}

// An error about "sample K" of the recording, named by the file and its line.
InputError at_file_line(const InputError& e, const CsvTable& t, const std::string& file) {
  const std::string prefix = "sample ";
  if (e.field().rfind(prefix, 0) == 0) {
    const size_t k = std::stoul(e.field().substr(prefix.size()));
    if (k >= 1 && k <= t.lines.size()) {
      return InputError(file + ": line " + std::to_string(t.lines[k - 1]), e.value(), e.why());
    }
  }
  return InputError(file, "", e.what());
}

}  // namespace

constexpr double kMinPeriod = 1e-6, kMaxPeriod = 1.0;  // s
constexpr double kMaxTruth = 1e9;                      // deg or rad/s

std::vector<problems::RecordingSample> recording_samples(const CsvTable& t, double counts_per_rev, const std::string& origin) {
  const size_t tc = t.column("time_s", origin);
  std::vector<size_t> rc;
  for (const char* c : kReadings) rc.push_back(t.column(c, origin));
  const std::vector<double> crank = angles(t, "crank", counts_per_rev, origin);
  const std::vector<double> pedal = angles(t, "pedal", counts_per_rev, origin);
  const bool truth = has_column(t, "theta03_true_deg") && has_column(t, "theta04_true_deg") &&
                     has_column(t, "omega3_true") && has_column(t, "omega4_true");
  std::vector<problems::RecordingSample> samples;
  for (size_t i = 0; i < t.rows.size(); ++i) {
    const auto& r = t.rows[i];
    problems::RecordingSample s;
    s.time = r[tc];
    s.crank = crank[i];
    s.pedal = pedal[i];
    s.readings = {{r[rc[0]], r[rc[1]]}, {r[rc[2]], r[rc[3]]}, {r[rc[4]], r[rc[5]]}, {r[rc[6]], r[rc[7]]}};
    if (truth) {
      // Far beyond any recording's (unwrapped) angle or rate, so that the errors against them stay finite.
      const auto value = [&](const char* column) {
        const double v = r[t.column(column, origin)];
        if (std::abs(v) > kMaxTruth) {
          throw InputError(origin + ": line " + std::to_string(t.lines[i]) + " column " + column, number_text(v),
                           "must be within +-" + number_text(kMaxTruth));
        }
        return v;
      };
      s.has_truth = true;
      s.theta03_true = deg_to_rad(value("theta03_true_deg"));
      s.theta04_true = deg_to_rad(value("theta04_true_deg"));
      s.omega3_true = value("omega3_true");
      s.omega4_true = value("omega4_true");
    }
    samples.push_back(s);
  }
  // An accelerometer in the sagittal plane reads gravity at least: one
  // that reads (0, 0) at every sample is not connected.
  for (size_t a = 0; a < rc.size(); a += 2) {
    bool silent = true;
    for (size_t i = 0; i < t.rows.size() && silent; ++i) silent = t.rows[i][rc[a]] == 0 && t.rows[i][rc[a + 1]] == 0;
    if (silent) {
      throw InputError(origin + ": columns " + kReadings[a] + ", " + kReadings[a + 1], "0 at every sample",
                       "an accelerometer reads gravity at least (1 g): is it connected?");
    }
  }
  // Seconds, at 1 Hz to 1 MHz: milliseconds or nanoseconds read as seconds
  // would give rates off by 10^3 or 10^9.
  if (t.rows.size() >= 2) {
    std::vector<double> periods;
    for (size_t i = 1; i < t.rows.size(); ++i) periods.push_back(t.rows[i][tc] - t.rows[i - 1][tc]);
    std::nth_element(periods.begin(), periods.begin() + periods.size() / 2, periods.end());
    const double median = periods[periods.size() / 2];
    if (median > 0 && (median < kMinPeriod || median > kMaxPeriod)) {
      throw InputError(origin + ": time_s", number_text(median) + " s median period",
                       "must be seconds at a rate of 1 Hz to 1 MHz (milliseconds or nanoseconds?)");
    }
  }
  return samples;
}

int run_kinematics(const KinematicsCommandOptions& o, std::ostream& out, std::ostream& err) {
  check_outputs({{"-o", o.output_file, ""}}, {o.recording_file, o.params_file});
  if (o.recording_file.empty()) throw InputError("--recording", "", "required: a CSV recording");
  require_in_range("--counts-per-rev", o.counts_per_rev, 1.0, 1e9, "");
  require_in_range("--window", o.half_window, 1e-4, 10.0, "s");
  const geometry::AccelParams params = accel_params(o.preset.empty() && o.params_file.empty() ? "thesis" : o.preset, o.params_file);
  const CsvTable t = parse_csv_table(read_text_file(o.recording_file, "--recording", kMaxRecordingBytes), o.recording_file);
  std::vector<problems::RecordingSample> samples = recording_samples(t, o.counts_per_rev, o.recording_file);
  problems::IntegrityOptions io;
  io.counts_per_rev = o.counts_per_rev;
  std::vector<problems::IntegrityIssue> issues;
  try {
    issues = problems::check_integrity(samples, io);
  } catch (const InputError& e) {
    throw at_file_line(e, t, o.recording_file);
  }
  if (!issues.empty()) {
    std::ostringstream s;
    for (size_t k = 0; k < issues.size() && k < 5; ++k) {
      const auto& is = issues[k];
      s << (k ? "; " : "") << is.kind << " at sample " << is.sample << " (line " << t.lines[static_cast<size_t>(is.sample - 1)]
        << "): " << is.value << " > " << is.bound;
    }
    if (issues.size() > 5) s << "; and " << issues.size() - 5 << " more";
    if (!o.fill_gaps) throw InputError(o.recording_file, "", "recording integrity: " + s.str() + " (--fill-gaps interpolates)");
    if (!o.quiet) err << "synth kinematics: filling: " << s.str() << "\n";
    samples = problems::fill_gaps(samples, issues, io);
  }
  const std::vector<problems::KinematicsSample> k = [&] {
    try {
      return problems::process_recording(params, samples, o.half_window);
    } catch (const InputError& e) {
      throw at_file_line(e, t, o.recording_file);
    }
  }();
  std::vector<std::string> header = {"time_s",  "theta1_deg", "omega1",      "alpha1",  "theta2_deg", "omega2",
                                     "alpha2",  "omega3",     "alpha3",      "theta03_deg", "omega4", "alpha4",
                                     "theta04_deg", "knee_ax", "knee_ay",    "hip_ax",  "hip_ay"};
  std::vector<std::vector<double>> rows;
  for (const auto& x : k) {
    rows.push_back({x.time, rad_to_deg(x.theta1), x.omega1, x.alpha1, rad_to_deg(x.theta2), x.omega2, x.alpha2, x.omega3,
                    x.alpha3, rad_to_deg(x.theta03), x.omega4, x.alpha4, rad_to_deg(x.theta04), x.knee.x, x.knee.y, x.hip.x,
                    x.hip.y});
  }
  json summary = {{"samples", k.size()},
                  {"input_samples", t.rows.size()},
                  {"issues_filled", issues.size()},
                  {"omega_sign", "continuity (alpha integrated), overall sign from d omega/dt against alpha"},
                  {"differentiator", "local quadratic least squares over +-" + std::to_string(o.half_window) + " s"}};
  if (const std::optional<problems::TruthErrors> e = problems::truth_errors(samples, k)) {
    summary["theta03_rms_error_deg"] = rad_to_deg(e->theta03);
    summary["theta04_rms_error_deg"] = rad_to_deg(e->theta04);
    summary["omega3_rms_error"] = e->omega3;
    summary["omega4_rms_error"] = e->omega4;
  }
  require_finite_rows(header, rows, samples.size() == t.rows.size() ? t.lines : std::vector<int>{}, o.recording_file);
  const bool as_json = o.json_stdout || (o.output_file.size() >= 5 && o.output_file.substr(o.output_file.size() - 5) == ".json");
  std::string text;
  if (as_json) {
    json doc;
    doc["synth_version"] = SYNTH_VERSION;
    doc["summary"] = summary;
    doc["columns"] = header;
    doc["rows"] = rows;
    text = doc.dump(1) + "\n";
  } else {
    text = format_csv_table(header, rows);
  }
  write_outputs({{"-o", o.output_file, text}}, {o.recording_file, o.params_file});
  if (o.output_file.empty() || o.json_stdout) out << text;
  if (!o.quiet) err << "synth kinematics: " << summary.dump() << "\n";
  return 0;
}

// 10^7 samples: about 2.3 GB of CSV.
constexpr double kMaxRecordingSamples = 1e7;

int run_simulate_recording(const SimulateRecordingOptions& o, std::ostream& out, std::ostream& err) {
  const problems::MotionMode mode = problems::motion_mode(o.preset, "--preset");
  require_in_range("--separation", o.separation, 1e-3, 0.3, "m");
  require_in_range("--rate", o.rate, 1.0, 1e6, "Hz");
  if (!(o.seconds > 0) || !std::isfinite(o.seconds)) throw InputError("--seconds", number_text(o.seconds), "must be a finite number > 0");
  if (o.rate * o.seconds < 2) {
    throw InputError("--seconds", number_text(o.seconds), "--rate x --seconds = " + number_text(o.rate * o.seconds) + " samples: at least 2");
  }
  require_in_range("--counts-per-rev", o.counts_per_rev, 1.0, 1e9, "");
  if (o.rate * o.seconds > kMaxRecordingSamples) {
    throw InputError("--seconds", number_text(o.seconds), "--rate x --seconds = " + number_text(o.rate * o.seconds) +
                                                             " samples: at most " + number_text(kMaxRecordingSamples));
  }
  require_in_range("--noise", o.noise_percent, 0.0, 100.0, "percent");
  problems::SimulatedRecordingOptions so;
  so.rate = o.rate;
  so.seconds = o.seconds;
  so.noise = o.noise_percent / 100.0;
  so.counts_per_rev = o.counts_per_rev;
  so.seed = o.seed;
  const std::vector<problems::RecordingSample> s = problems::simulate_recording(pedalling_setup(o.motion, mode, o.separation), so);
  std::vector<std::string> header = {"time_s", "crank_counts", "pedal_counts"};
  for (const char* c : kReadings) header.push_back(c);
  header.push_back("theta03_true_deg");
  header.push_back("theta04_true_deg");
  header.push_back("omega3_true");
  header.push_back("omega4_true");
  std::vector<std::vector<double>> rows;
  for (const auto& x : s) {
    const auto& r = x.readings;
    rows.push_back({x.time, std::round(x.crank / kTwoPi * o.counts_per_rev), std::round(x.pedal / kTwoPi * o.counts_per_rev),
                    r.c1.x, r.c1.y, r.c2.x, r.c2.y, r.t1.x, r.t1.y, r.t2.x, r.t2.y, rad_to_deg(x.theta03_true),
                    rad_to_deg(x.theta04_true), x.omega3_true, x.omega4_true});
  }
  const std::string text = format_csv_table(header, rows);
  if (o.output_file.empty()) {
    out << text;
  } else {
    write_outputs({{"-o", o.output_file, text}}, {});
    if (!o.quiet) err << "synth simulate-recording: " << rows.size() << " samples written to " << o.output_file << "\n";
  }
  return 0;
}

}  // namespace synth
