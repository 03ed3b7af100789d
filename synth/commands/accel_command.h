#pragma once
// `synth accel forward|inverse` (the thesis's TEST.M and KINET.M on CSV
// files) and `synth sensors` (angle uncertainty over the pedal cycle).
#include <cstdint>
#include <iosfwd>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "geometry/limb_accel.h"
#include "problems/sensing/pedalling_motion.h"

namespace synth {

struct AccelCommandOptions {
  bool inverse = false;
  std::string input_file;
  std::string preset;       // appendix | thesis; empty: appendix unless --params
  std::string params_file;  // JSON: crank, pedal, calf, thigh, rc1, rc2, rt1, rt2, g, units
  std::string omega_sign = "positive";  // inverse: positive | continuity (rows form a time series)
  std::string output_file;
  bool quiet = false;
};

// Parameters of a preset or a params file; throws InputError naming the field.
geometry::AccelParams accel_params(const std::string& preset, const std::string& params_file);
// A --params document (origin names it in errors); checks every field.
geometry::AccelParams accel_params_from_json(const nlohmann::json& j, const std::string& origin);

int run_accel(const AccelCommandOptions& o, std::ostream& out, std::ostream& err);

// The five-bar of the pedalling model (defaults: problems::thesis_setup).
struct MotionOptions {
  std::string hip = "-0.15,0.60";  // m from the crank centre, x forward, y up
  double crank_length = 0.175, pedal_length = 0.10, calf_length = 0.40, thigh_length = 0.40;  // m
  double crank_speed = 6.0;  // rad/s
};
// The setup for a separation of the second accelerometer on each segment;
// throws InputError naming the option.
problems::PedallingSetup pedalling_setup(const MotionOptions& m, problems::MotionMode mode, double separation);

struct SensorsCommandOptions {
  MotionOptions motion;
  std::string preset = "thesis";  // thesis | consistent (the motion model's rates)
  std::string precision = "1,3,5,10";  // percent
  std::string separation = "0.2:0.3:0.1";  // m, A:B:STEP
  std::string segment = "both";
  std::string basis = "relative";  // relative | full-scale
  int samples = 360;
  int monte_carlo = 2000;
  uint64_t seed = 1;
  bool optimize = false;            // also the placement minimizing the worst case
  double joint_margin = 0.0;        // m, with --optimize
  std::string offset_band = "-0.07,-0.03";  // m, allowed skin offsets y, with --optimize
  double min_separation = 0.02;     // m, with --optimize
  std::string output_file;
  bool json_stdout = false;
  bool quiet = false;
};

int run_sensors(const SensorsCommandOptions& o, std::ostream& out, std::ostream& err);

}  // namespace synth
