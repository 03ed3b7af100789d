#include "problems/dynamics/bill_of_materials.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "common/units.h"
#include "problems/cam/cam_design.h"
#include "problems/dynamics/drive_dynamics.h"
#include "problems/machine/machine_layout.h"
#include "tests/support/timing_fixture.h"

namespace synth::problems {
namespace {

// The shipped linkage's machine with its cam turning either way: the
// bill's moving parts weigh what the dynamics moves, both legs; every made
// part is weighed, every gear named by its teeth, every pin has a bearing.
TEST(BillOfMaterials, ItsMovingPartsWeighTheDynamicsMachineAndEveryPartIsListed) {
  const TimingDocument t = fixture_timing();
  for (int dir : {-1, 1}) {
    CamSpec spec;
    spec.follower = cam_profile(t, CamProfile::Source::kTiming);
    spec.crank_direction = t.direction;
    spec.cam_direction = dir;
    spec.alpha_max = deg_to_rad(58);
    spec.cross_check = false;
    CamSpec geared;
    const CamDesign cam = cam_on_gears(spec, design_cam(spec), 2e-3, 1.0, &geared);
    ASSERT_TRUE(cam.feasible()) << cam.outcome.reason;
    const MachineLayout layout = machine_layout(t, geared, cam, 0.015, 2e-3, "module");
    const MachineMaterial m;
    const MachineMasses masses = machine_masses(layout, m);
    const TimingAssembly assembly = timing_assembly(layout, masses, true);
    ASSERT_GT(assembly.counterweight_kg, 0);
    BomLoads loads;
    loads.pin_n = {1000, 2000, 3000, 4000};
    loads.roller_n = 140;
    const BillOfMaterials b = bill_of_materials(layout, m, assembly.counterweight_kg, assembly.counterweight_radius_m, 0.01, loads);
    EXPECT_NEAR(b.moving_mass_kg(), 2 * (masses.total() + assembly.counterweight_kg), 1e-12 * b.moving_mass_kg());
    std::set<std::string> parts;
    for (const BomLine& l : b.lines) {
      EXPECT_EQ(l.quantity, 2) << l.part;
      EXPECT_TRUE(parts.insert(l.part).second) << l.part << " twice";
      if (l.material != "bought") {
        ASSERT_TRUE(l.mass_kg.has_value()) << l.part;
        EXPECT_GT(*l.mass_kg, 0) << l.part;
      }
    }
    for (const TrainGear& g : layout.gears.gears) {
      ASSERT_TRUE(parts.count(g.name + " gear")) << g.name;
      for (const BomLine& l : b.lines) {
        if (l.part == g.name + " gear") {
          EXPECT_EQ(l.spec.rfind(std::to_string(g.teeth) + " teeth, module 2 mm", 0), 0u) << l.spec;
        }
      }
    }
    // The fixed sun: a steel disc of its pitch circle, the face width thick, not moved by the drive.
    const TrainGear& sun = layout.gears.gears.front();
    for (const BomLine& l : b.lines) {
      if (l.part != "sun gear") continue;
      EXPECT_FALSE(l.moving);
      EXPECT_NEAR(*l.mass_kg, 7850 * kPi * sun.pitch_radius * sun.pitch_radius * 0.02, 1e-12);
    }
    for (const char* pin : {"crank_pivot", "crank_coupler", "coupler_rocker", "rocker_pivot"}) {
      EXPECT_TRUE(parts.count(std::string("bearing, ") + pin + " pin")) << pin;
    }
    for (const char* p : {"cam", "coupler", "rocker", "carrier", "crank and follower arm", "roller", "counterweight", "spring"}) {
      EXPECT_TRUE(parts.count(p)) << p;
    }
  }
}

}  // namespace
}  // namespace synth::problems
