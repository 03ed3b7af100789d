#pragma once
// The report's drawing of the whole machine to scale: both legs' cams,
// carriers, follower arms, rollers and gear pitch circles through one cycle,
// placed by problems/machine/machine_layout from the simulated cranks.
#include <cstddef>
#include <vector>

#include <nlohmann/json.hpp>

#include "problems/cam/cam_simulation.h"
#include "problems/machine/machine_extent.h"
#include "problems/machine/machine_layout.h"

namespace synth {

// Frames of the report's animations; the side (0 right, 1 left) is half a
// cycle on. Returns the step of the simulation (of `steps` over the cycle).
constexpr int kAnimationFrames = 100;
size_t animation_step(int frame, int side, size_t steps, int frames = kAnimationFrames);

// Points drawn as closed polylines, in m: a circle, and the cam profile
// (closed, in order) with as few points as keep it within 0.1 mm.
std::vector<geometry::Point2> circle_points(const problems::Circle& c);
std::vector<geometry::Point2> cam_outline(const std::vector<geometry::Point2>& profile);

// {"frames": [{"right"|"left": {"cam", "cam_centre", "cam_mark" (centre to
// the profile at zero cam angle, to show the cam's turn), "carrier", "arm",
// "roller", "roller_centre", "gears"}}], "shaft", "footprint", "view"}:
// `view` holds the footprint and `also_shown` (the legs). The gears' circles
// are one polyline, a point of null coordinates between them. `frames`
// evenly over the cycle.
nlohmann::json machine_figure(const problems::MachineLayout& m, const problems::CamSimulation& sim,
                              const problems::MachineExtent& extent, const std::vector<geometry::Point2>& also_shown,
                              int frames = kAnimationFrames);

}  // namespace synth
