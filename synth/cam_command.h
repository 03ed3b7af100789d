#pragma once
// `synth cam` and `synth sweep pressure`: the smallest cam for a timing
// result, its drawing and the simulation that closes the loop.
#include <iosfwd>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "problems/cam_design.h"
#include "problems/cam_simulation.h"
#include "problems/machine_layout.h"
#include "problems/timing_json.h"

namespace synth {

struct CamCommandOptions {
  std::string timing_file;
  // Largest pressure angle, deg; unset ("auto"): the smallest, to 0.1 deg,
  // whose cam fits max_pivot_distance_m.
  std::optional<double> alpha_max_deg;
  double max_pivot_distance_m = 0.5;  // cam centre to follower pivot, m
  std::optional<double> max_base_radius_m;  // cam surface at zero displacement, m; unset: no bound
  std::string direction = "cw";  // cam rotation relative to the carrier
  double follower_length_m = 0.2;
  double roller_ratio = 0.2;
  std::string objective = "prime-radius";
  std::string profile = "timing";  // timing: P = x - Y(x) + shift; refit: the follower fit
  bool allow_undercut = false;
  double shaft_radius_m = 0.015;
  // Least clearance between the turning cam and the main input shaft (m);
  // unset: none asked (the cam may sweep over the shaft in a plane of its own).
  std::optional<double> min_shaft_clearance_m;
  int samples = 3600;
  bool cross_check = true;  // also solve the pressure-only problem with Ipopt and compare with CGAL
  std::string dxf_file, csv_file, output_file;
  bool json_stdout = false;
  bool quiet = false;
};

// The cam's specification from the options alone, every value checked
// (throws InputError naming the option); the follower motion is unset.
problems::CamSpec cam_options_spec(const CamCommandOptions& o);

// The cam stage on a timing (read from a `synth timing` document, or the
// timing stage's handoff; `origin` names it in messages): design, drawing and
// simulation. Throws InfeasibleError if no cam exists within the limits.
struct CamStage {
  nlohmann::json doc;
  problems::CamSpec spec;
  problems::CamDesign design;
  problems::CamSimulation simulation;
  problems::MachineLayout machine;  // the whole mechanism, for its footprint and drawing
};
CamStage cam_stage(const CamCommandOptions& o, const problems::TimingDocument& timing, const std::string& origin,
                   std::ostream& err);

// The cam stage with its cam already designed (`cam`: one cam for a
// machine at several settings): `cam`'s design simulated and laid out with
// this timing's linkage. The largest difference (deg) between this
// timing's follower profile and the one `cam` was designed for goes to
// *profile_difference_deg (infinite if the crank turns the other way).
CamStage cam_stage_with(const CamCommandOptions& o, const problems::TimingDocument& timing, const CamStage& cam,
                        double* profile_difference_deg);

// "auto" -> unset, else the number (InputError naming --alpha-max).
std::optional<double> parse_alpha_max(const std::string& text);

// Exit status: 0 designed, 3 infeasible (no output file). Throws InputError.
int run_cam(const CamCommandOptions& o, std::ostream& out, std::ostream& err);

struct SweepPressureOptions {
  std::string timing_file;
  std::string alpha = "43:60:1";  // A:B:STEP, degrees
  std::string direction = "both";
  double follower_length_m = 0.2;
  double roller_ratio = 0.2;
  std::string objective = "prime-radius";
  std::string profile = "timing";
  bool allow_undercut = false;
  bool unit_length = false;  // report lengths in units of L
  int samples = 3600;
  std::string output_file, csv_file, report_file;
  bool json_stdout = false;
  bool quiet = false;
};

int run_sweep_pressure(const SweepPressureOptions& o, std::ostream& out, std::ostream& err);

}  // namespace synth
