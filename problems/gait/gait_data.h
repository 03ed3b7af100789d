#pragma once
// Normative gait table: mean and SD of hip, knee (and optionally ankle)
// sagittal angles at equally spaced samples from one initial contact (0 %) to
// the next (100 %). Degrees here, as in the source tables.
#include <string>
#include <vector>

namespace synth::problems {

struct JointSeries {
  std::vector<double> mean_deg;
  std::vector<double> sd_deg;
};

struct GaitTable {
  std::string source;  // file name or "embedded"
  JointSeries hip, knee, ankle;
  bool has_ankle = false;
  // Cycle closing (dissertation §2.2): the last sample is set equal to the
  // first so the ankle path closes. What it replaced is kept for the report.
  bool closed = false;
  double replaced_hip_deg = 0.0, replaced_knee_deg = 0.0;
  size_t samples() const { return hip.mean_deg.size(); }
};

// Largest table: 1001 samples, so at most 1000 distinct targets (the
// synthesis's limit; its time grows with the square of the target count).
constexpr size_t kMaxGaitSamples = 1001;

// Parsers validate everything (equal lengths, 8 to kMaxGaitSamples samples, finite numbers,
// SD >= 0, plausible angle ranges) and throw synth::InputError naming the
// field or file line. They do not close the cycle.
GaitTable parse_gait_json(const std::string& text, const std::string& origin);
GaitTable parse_gait_csv(const std::string& text, const std::string& origin);
// .csv is CSV, .json JSON, any other name by content ('{' first: JSON).
// Errors of a file that cannot be read name `option`.
GaitTable load_gait_file(const std::string& path, const std::string& option = "gait_file");
GaitTable default_gait_table();

// Sets the last sample equal to the first (mean and SD), recording the old values.
void close_cycle(GaitTable* table);

}  // namespace synth::problems
