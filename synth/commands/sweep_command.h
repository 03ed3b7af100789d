#pragma once
// `synth sweep heights` (whole designs over patient heights and leg
// proportions, in parallel, shardable), `synth sweep patients` (one design
// per patient of a CSV file, likewise), `synth sweep merge` and `synth
// sweep pressure` (the cam over a range of alpha_max, for one timing).
#include <iosfwd>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "synth/commands/design_command.h"
#include "synth/io/shard.h"

namespace synth {

// What every sweep of whole designs takes: the configuration, the parallel
// and sharded run, the outputs.
struct SweepRunOptions {
  std::string config_file;
  std::vector<std::string> settings;
  int jobs = 1;
  std::string shard = "1/1";  // K/N: the K-th of N interleaved slices
  std::string output_file, csv_file, report_file;
  bool json_stdout = false;
  bool quiet = false;
  // Every design searched on its own (false: each leg proportion's anchor
  // is searched and scaled to the other heights, trainer/sweep_similar.h).
  bool independent = false;
};

struct SweepHeightsOptions : SweepRunOptions {
  double from = 1.37, to = 2.13, step = 0.02;
  std::string thigh_ratio, shank_ratio;  // A:B:STEP; empty: Winter's ratios
};

struct SweepPatientsOptions : SweepRunOptions {
  std::string patients_file;  // CSV, see synth/commands/patients_file.h
  std::string family_file;    // a synth family document: each patient's size and settings (synth/commands/family_lookup.h)
};

// The table's columns, in order (CSV header and JSON keys of a row).
const std::vector<std::string>& sweep_columns();

// The table row of one design (or of its failure).
nlohmann::json sweep_row(double height, double thigh, double shank, const DesignRun* run, const std::string& failure);

int run_sweep_heights(const SweepHeightsOptions& o, std::ostream& out, std::ostream& err);
// The rows are those of sweep heights plus the patient's id, in the file's order.
int run_sweep_patients(const SweepPatientsOptions& o, std::ostream& out, std::ostream& err);

using SweepMergeOptions = MergeOptions;

int run_sweep_merge(const SweepMergeOptions& o, std::ostream& out, std::ostream& err);

// Shard documents (file name, parsed JSON) joined into one sweep: every row
// checked, the labels K/N one complete set, one configuration, no design
// twice; InputError naming file: field otherwise. Shards of sweep patients
// (kind "patients") join by id into the patients file's order, each patient
// exactly once; heights and patients shards do not mix.
struct MergedSweep {
  nlohmann::json rows, input;
  bool patients = false;
};
MergedSweep merge_sweep_shards(const std::vector<std::pair<std::string, nlohmann::json>>& shards);

struct SweepPressureOptions {
  std::string timing_file;
  std::string alpha = "43:60:1";  // A:B:STEP, degrees
  std::string direction = "both";
  double follower_length_m = 0.2;
  double roller_ratio = 0.2;
  std::string objective = "prime-radius";
  std::string profile = "timing";
  bool allow_undercut = false;
  double min_pitch_radius_ratio = 2.0;  // as CamStageOptions
  bool unit_length = false;  // report lengths in units of L
  int samples = 3600;
  std::string output_file, csv_file, report_file;
  bool json_stdout = false;
  bool quiet = false;
};

// A cam for each alpha_max and direction, from a `synth timing` document.
int run_sweep_pressure(const SweepPressureOptions& o, std::ostream& out, std::ostream& err);

}  // namespace synth
