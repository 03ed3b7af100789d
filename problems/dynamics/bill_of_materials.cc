#include "problems/dynamics/bill_of_materials.h"

#include <cmath>

#include "common/number_text.h"
#include "common/units.h"

namespace synth::problems {

namespace {

constexpr int kLegs = 2;

std::string mm(double m) { return number_text(std::round(1e4 * m) / 10) + " mm"; }

std::string plate_material(const MachineMaterial& m) {
  return m.plate_density == 2700 ? "aluminium plate" : "plate of " + number_text(m.plate_density) + " kg/m^3";
}

// What a made part is made by.
std::string made_spec(const NamedMass& p, const MachineLayout& layout) {
  for (const TrainGear& g : layout.gears.gears) {
    if (p.part == g.name + " gear") {
      return std::to_string(g.teeth) + " teeth, module " + mm(layout.gears.module) + ", 20 deg, tip diameter " +
             mm(2 * g.tip_radius);
    }
  }
  if (p.part == "roller") return "diameter " + mm(2 * layout.roller_radius) + " at " + mm(layout.follower_length) + " on the arm";
  if (p.part == "cam") return "profile in cam.dxf; turns on the planet's axis";
  return "outline to come; link lengths in design.json";
}

}  // namespace

double BillOfMaterials::moving_mass_kg() const {
  double sum = 0;
  for (const BomLine& l : lines) {
    if (l.moving && l.mass_kg) sum += *l.mass_kg * l.quantity;
  }
  return sum;
}

BillOfMaterials bill_of_materials(const MachineLayout& layout, const MachineMaterial& material, double counterweight_kg,
                                  double counterweight_radius_m, double pin_radius_m, const std::optional<BomLoads>& loads) {
  BillOfMaterials b;
  for (const NamedMass& p : machine_masses(layout, material).parts) {
    b.lines.push_back({p.part, p.steel ? "steel" : plate_material(material), p.thickness, p.mass, kLegs, true,
                       made_spec(p, layout)});
  }
  const TrainGear& sun = layout.gears.gears.front();
  const double face = layout.gears.face_width;
  b.lines.push_back({"sun gear", "steel", face, material.steel_density * kPi * sun.pitch_radius * sun.pitch_radius * face,
                     kLegs, false,
                     std::to_string(sun.teeth) + " teeth, module " + mm(layout.gears.module) +
                         ", 20 deg; fixed to the frame about the input shaft (a disc of its pitch circle)"});
  if (counterweight_kg > 0) {
    b.lines.push_back({"counterweight", "steel", 0, counterweight_kg, kLegs, true,
                       "on the carrier " + mm(counterweight_radius_m) + " from the crank pivot, opposite the cam centre"});
  }
  for (int p : {kCrankPivotPin, kCrankCouplerPin, kCouplerRockerPin, kRockerPivotPin}) {
    std::string spec = "bore " + mm(2 * pin_radius_m);
    if (loads) spec += ", peak radial load " + number_text(std::round(loads->pin_n[static_cast<size_t>(p)])) + " N";
    b.lines.push_back({std::string("bearing, ") + trainer_pin_name(p) + " pin", "bought", 0, std::nullopt, kLegs, false, spec});
  }
  b.lines.push_back({"bearing, roller", "bought", 0, std::nullopt, kLegs, false,
                     "inside the roller" + (loads ? ", peak radial load " + number_text(std::round(loads->roller_n)) + " N" : std::string())});
  b.lines.push_back({"bearing, cam on the carrier", "bought", 0, std::nullopt, kLegs, false, "the planet's and the cam's axis"});
  if (layout.gears.gears.size() > 2) {
    b.lines.push_back({"bearing, idler on the carrier", "bought", 0, std::nullopt, kLegs, false, "the idler's axis"});
  }
  std::string spring = "torsion, between the carrier and the crank at their pivot";
  if (loads) {
    spring += ": preload " + number_text(loads->spring_preload_nm) + " N m, rate " + number_text(loads->spring_rate_nm_per_rad) +
              " N m/rad";
  }
  b.lines.push_back({"spring", "bought", 0, std::nullopt, kLegs, false, spring});
  return b;
}

}  // namespace synth::problems
