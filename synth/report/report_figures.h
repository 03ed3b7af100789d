#pragma once
// The data behind the report's figures, computed from the stages of a
// design (everything the page plots is here; the page computes nothing).
#include <nlohmann/json.hpp>

#include "problems/machine/machine_extent.h"
#include "trainer/cam_stage.h"
#include "trainer/linkage_stage.h"
#include "trainer/timing_stage.h"

namespace synth {

// The machine with its legs through one cycle in `frames` steps:
// {"coupler_curve", "animation": {"frames": [{"right"|"left": {"linkage",
// "coupler", "leg"}}], "cycle_percent_per_frame"}, "machine": machine_figure()}.
nlohmann::json machine_drawing(const LinkageStage& linkage, const CamStage& cam, const problems::MachineExtent& machine,
                               int frames);

nlohmann::json report_figures(const LinkageStage& linkage, const TimingStage& timing, const CamStage& cam,
                              const problems::MachineExtent& machine);

}  // namespace synth
