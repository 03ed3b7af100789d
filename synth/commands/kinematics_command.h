#pragma once
// `synth kinematics` (a recording in, limb kinematics per sample out) and
// `synth simulate-recording` (a recording of the pedalling model).
#include <cstdint>
#include <iosfwd>
#include <string>

#include <vector>

#include "problems/sensing/recording.h"
#include "synth/commands/accel_command.h"
#include "synth/io/csv_table.h"

namespace synth {

struct KinematicsCommandOptions {
  std::string recording_file;
  std::string preset, params_file;  // accelerometer parameters, as synth accel (default: thesis)
  double counts_per_rev = 2048;
  double half_window = 0.1;         // s: the differentiator fits a quadratic over +- this
  bool fill_gaps = false;
  std::string output_file;          // .csv or .json
  bool json_stdout = false;
  bool quiet = false;
};

int run_kinematics(const KinematicsCommandOptions& o, std::ostream& out, std::ostream& err);

// The samples of a recording table (origin names it in errors): its
// columns, encoder unwrapping, and timestamps in seconds (1 Hz to 1 MHz).
std::vector<problems::RecordingSample> recording_samples(const CsvTable& t, double counts_per_rev, const std::string& origin);

struct SimulateRecordingOptions {
  MotionOptions motion;
  std::string preset = "consistent";  // motion: thesis | consistent
  double separation = 0.20;  // m: the `thesis` accelerometer preset of synth kinematics
  double rate = 200, seconds = 5, noise_percent = 1.0, counts_per_rev = 2048;
  uint64_t seed = 1;
  std::string output_file;
  bool quiet = false;
};

int run_simulate_recording(const SimulateRecordingOptions& o, std::ostream& out, std::ostream& err);

}  // namespace synth
