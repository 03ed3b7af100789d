#pragma once
// The machine's parts weighed from their geometry, for the dynamics: every
// plate of one material and thickness; each link a bar of a width with
// round ends; the coupler two such bars, B-C and B-P (its plate's outline
// is not designed yet); the crank a bar from its pivot out to its joint or
// the roller, whichever is farther, with the roller (a steel cylinder) at
// the follower length; the carrier a bar from the crank pivot to the cam
// centre, with the idler and planet gears (steel discs of their pitch
// circles) on it; the cam plate of its own outline. The sun gear is fixed
// and the shaft turns on its axis: neither adds to the dynamics.
#include <string>
#include <vector>

#include "problems/dynamics/trainer_bodies.h"
#include "problems/machine/machine_layout.h"

namespace synth::problems {

struct MachineMaterial {
  double plate_density = 2700;    // kg/m^3: aluminium
  double plate_thickness = 0.015;  // m
  double link_width = 0.04;        // m
  double steel_density = 7850;     // kg/m^3: the roller and the gears
  double roller_width = 0.02;      // m
};

// A part's mass, its centre of mass in its own frame and its inertia about it.
struct PlanarMass {
  double mass = 0, inertia = 0;
  geometry::Point2 com;
};
PlanarMass bar_mass(geometry::Point2 a, geometry::Point2 b, double width, double thickness, double density);
PlanarMass disc_mass(geometry::Point2 centre, double radius, double thickness, double density);
// A plate of a closed outline (either orientation; no holes).
PlanarMass polygon_mass(const std::vector<geometry::Point2>& outline, double thickness, double density);
PlanarMass combined(const std::vector<PlanarMass>& parts);

struct NamedMass {
  std::string part;
  double mass = 0;
  bool steel = false;    // steel (roller, gears); else a plate of the link material
  double thickness = 0;  // m: the plate's, the gear's face width, the roller's width
};

struct MachineMasses {
  LinkInertia crank, coupler, rocker;  // in their link frames (trainer_bodies.h)
  PlanarMass carrier;  // carrier frame: the bar, the idler and the planet
  PlanarMass cam;      // cam body frame: about its centre, zero turn
  std::vector<NamedMass> parts;  // one leg's, one line a part
  double total() const;
};
MachineMasses machine_masses(const MachineLayout& layout, const MachineMaterial& m);

// The link frame's view of a part given in the hip frame for a link from
// `from` to `to`.
LinkInertia link_inertia(const PlanarMass& part, geometry::Point2 from, geometry::Point2 to);

}  // namespace synth::problems
