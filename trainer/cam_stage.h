#pragma once
// The cam stage: the smallest cam for a timing, its simulation with the
// linkage, and the whole mechanism's layout, and the stage's document.
#include <iosfwd>
#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "common/outcome.h"
#include "problems/cam/cam_design.h"
#include "problems/cam/cam_simulation.h"
#include "problems/machine/machine_layout.h"
#include "problems/timing/timing_json.h"

namespace synth {

struct CamStageOptions {
  std::string timing_file;  // recorded in the document's input (empty: handed over by the pipeline)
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
  // The convex pitch curve's least radius of curvature over the roller
  // radius (k: the profile's own is (k - 1) R_r). 1.1 keeps the profile
  // from a point; practice is 2-3 (docs/stages.md).
  double min_pitch_radius_ratio = 2.0;
  double shaft_radius_m = 0.015;
  // The gears' module, mm (ISO 54 first choice). Sun and planet in direct
  // mesh are m z apart: the cam is solved again at that pivot distance.
  double gear_module_mm = 2.0;
  // Least clearance between the turning cam and the main input shaft (m);
  // unset: none asked (the cam may sweep over the shaft in a plane of its own).
  std::optional<double> min_shaft_clearance_m;
  int samples = 3600;
  bool cross_check = true;  // also solve the pressure-only problem with Ipopt and compare with CGAL
  bool quiet = false;       // no progress on the error stream
};

// "cw" -1, "ccw" +1; throws InputError naming `direction`.
int cam_direction_sign(const std::string& direction);
// "timing" or "refit"; throws InputError naming `profile`.
problems::CamProfile::Source cam_profile_source(const std::string& profile);
// What every cam problem shares (the pressure sweep's too), each value
// checked (throws InputError naming the option's key): objective, L,
// roller, undercut and the pitch radius ratio, samples.
problems::CamSpec cam_geometry_spec(const std::string& objective, double follower_length, double roller_ratio,
                                    bool allow_undercut, double min_pitch_radius_ratio, int samples);
// The largest min_pitch_radius_ratio accepted.
constexpr double kMaxPitchRadiusRatio = 10.0;

// The cam's specification from the options alone, every value checked
// (throws InputError naming the option); the follower motion is unset.
problems::CamSpec cam_options_spec(const CamStageOptions& o);

// The cam stage on a timing (read from a `synth timing` document, or the
// timing stage's handoff; `origin` names it in messages): design, drawing and
// simulation. Not solved if no cam exists within the limits (spec and
// design say how near it came; no document), or if the simulation finds no
// contact (the design and its document are set).
struct CamStage {
  Outcome outcome;
  nlohmann::json doc;
  problems::CamSpec spec;
  problems::CamDesign design;
  problems::CamSimulation simulation;
  problems::MachineLayout machine;  // the whole mechanism, for its footprint and drawing
};
CamStage cam_stage(const CamStageOptions& o, const problems::TimingDocument& timing, const std::string& origin,
                   std::ostream& err);

// The cam stage with its cam already designed (`cam`: one cam for a
// machine at several settings): `cam`'s design simulated and laid out with
// this timing's linkage. The largest difference (deg) between this
// timing's follower profile and the one `cam` was designed for goes to
// *profile_difference_deg (infinite if the crank turns the other way).
CamStage cam_stage_with(const CamStageOptions& o, const problems::TimingDocument& timing, const CamStage& cam,
                        double* profile_difference_deg);

}  // namespace synth
