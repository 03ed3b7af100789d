#pragma once
// The bill of materials of a designed machine, both legs: each part made
// (the plates of the link material, the steel roller, gears and
// counterweight) weighed as the dynamics weighs it, the fixed sun gear, and
// the parts bought by what they must carry: a bearing at each pin of the
// linkage (bore from the pin radius, load from the dynamics when it ran)
// and the torsion spring that closes the cam.
#include <array>
#include <optional>
#include <string>
#include <vector>

#include "problems/dynamics/machine_masses.h"
#include "problems/dynamics/trainer_bodies.h"

namespace synth::problems {

struct BomLine {
  std::string part, material;
  double thickness_m = 0;         // plates; the gears' face width; the roller's width; 0: none
  std::optional<double> mass_kg;  // one piece; none: bought, not weighed
  int quantity = 0;               // both legs
  bool moving = false;            // part of the machine mass the dynamics moves
  std::string spec;               // what it is made or bought by
};

// What the dynamics found the parts must carry.
struct BomLoads {
  std::array<double, kNumTrainerPins> pin_n{};  // peak |F| at each pin
  double roller_n = 0;                          // peak cam contact force
  double spring_preload_nm = 0, spring_rate_nm_per_rad = 0;
};

struct BillOfMaterials {
  std::vector<BomLine> lines;
  // Both legs' moving parts: twice the machine mass of one leg's dynamics.
  double moving_mass_kg() const;
};

// `counterweight_kg` at `counterweight_radius_m` on each carrier (0: none);
// `pin_radius_m` the linkage's pins; loads when the dynamics ran.
BillOfMaterials bill_of_materials(const MachineLayout& layout, const MachineMaterial& material, double counterweight_kg,
                                  double counterweight_radius_m, double pin_radius_m, const std::optional<BomLoads>& loads);

}  // namespace synth::problems
