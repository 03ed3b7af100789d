#pragma once
// Planetary train that turns the cam once per cycle relative to the carrier
// (dissertation §3.5.2, Eq. 3.26 to Eq. 3.30, Table 3.4). The carrier turns with
// the crank pivot at unit speed in the crank's direction; the sun is fixed.
// Speeds are in carrier turns per cycle, + CCW.
#include <string>
#include <vector>

#include "geometry/ordered_match.h"

namespace synth::problems {

struct GearOption {
  int cam_relative = 1;        // cam rotation relative to the carrier: +1 CCW, -1 CW
  double carrier_speed = 1.0;  // omega_C
  double cam_speed = 0.0;      // omega_P = omega_cam, absolute (Eq. 3.27)
  double ns_over_np = 0.0;     // (omega_P - omega_C) / (omega_S - omega_C), Eq. 3.29
  // Sun and planet turn the same way relative to the carrier iff the ratio
  // is positive: an odd number of idlers between them (external gears) or
  // an open belt; negative: direct mesh or an even number of idlers.
  std::string idlers;
  bool pulleys_possible = false;  // open belt and pulleys (Eq. 3.30, same direction only)
};

// Both cam directions for a crank turning in `crank_direction` (+1 CCW, -1 CW).
std::vector<GearOption> gear_options(int crank_direction);

// ISO 54 first-choice modules (m): the only ones a train is made of.
const std::vector<double>& iso54_modules();
bool is_iso54_module(double module);
// InputError naming `field` unless `module_mm` (mm) is one of them.
void require_iso54_module(const std::string& field, double module_mm);
// A 20 deg involute gear with fewer teeth is undercut by its cutter.
constexpr int kMinGearTeeth = 17;
constexpr double kGearPressureAngleDeg = 20.0;
// Face width over module: the middle of the usual 8-12.
constexpr double kFaceWidthModules = 10.0;

// One spur gear of the train, its centre in the carrier frame: `along` the
// carrier line from the crank pivot (the carrier's axis) towards the cam
// centre, and `across` it (+ to the left, CCW, of that direction).
struct TrainGear {
  std::string name;  // "sun" (fixed, on the input shaft), "idler", "planet" (carries the cam)
  int teeth = 0;
  double pitch_radius = 0;  // m z / 2
  double tip_radius = 0;    // pitch + m
  double root_radius = 0;   // pitch - 1.25 m
  double along = 0, across = 0;  // m
};

// The whole-tooth train of one gear option: sun and planet of equal teeth
// (the ratio |N_S/N_P| of Table 3.4 is 1 for either cam direction, so the
// cam's timing error from the teeth is zero), in direct mesh (centre
// distance m z) or through one idler whose centre sits where both its
// meshes have their standard centre distance: on the line of centres when
// that distance is half the pivot distance, off it otherwise, so that any
// pivot distance is held.
struct GearTrain {
  double module = 0;          // m
  double face_width = 0;      // m
  double pivot_distance = 0;  // sun centre to planet centre = crank pivot to cam centre, m
  std::string placement;      // "direct mesh", "idler on the line of centres", "idler off the line of centres"
  std::vector<TrainGear> gears;          // sun, [idler,] planet
  std::vector<double> centre_distances;  // one per mesh, m (z1 + z2) / 2, in train order
  // ISO/TR 10064-2's least normal backlash for each mesh, and the play it
  // gives the cam relative to the carrier (the sun held): the transverse
  // backlash of every mesh over the planet's pitch radius.
  std::vector<double> min_backlash;  // m, normal
  double cam_play_deg = 0;
  double ratio() const { return static_cast<double>(gears.front().teeth) / gears.back().teeth; }
};

// The pivot distance nearest `pivot_distance` a train of this option and
// module can have: m z (whole z) in direct mesh, the distance itself with
// an idler.
double train_pivot_distance(const GearOption& g, double pivot_distance, double module);

// The train holding `pivot_distance` (m) exactly. InputError naming
// `module_field` when the module is not ISO 54's; InfeasibleError naming
// the bound when the distance is not one the option can have, or holds no
// sun and planet of kMinGearTeeth.
GearTrain gear_train(const GearOption& g, double pivot_distance, double module, const std::string& module_field);

// One line: placement, module, teeth, centre distances, face width, play.
std::string gear_train_summary(const GearTrain& t);

// A gear's centre in the carrier frame of a cam centred at `cam_centre`.
geometry::Point2 gear_centre(const TrainGear& g, geometry::Point2 cam_centre);

// How a train fits the machine, from its gears' centres alone: what the
// design checks.
struct GearTrainFit {
  double mesh_error = 0;      // m: largest |centre distance - m (z1 + z2) / 2| over the meshes
  double planet_offset = 0;   // m: planet centre to the cam centre the machine turns about
  double ratio_error = 0;     // z_sun / z_planet - |N_S / N_P| of the option
  int min_teeth = 0;
  double tip_clearance = 0;   // m: least gap between the tip circles of gears that do not mesh (infinite if none)
};
GearTrainFit gear_train_fit(const GearTrain& t, const GearOption& g, geometry::Point2 cam_centre);

}  // namespace synth::problems
