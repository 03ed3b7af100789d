#include "problems/sensing/sensor_study.h"

#include <cmath>
#include <sstream>

namespace synth::problems {
namespace {

std::vector<std::string> segments(const SensorStudyOptions& o) {
  std::vector<std::string> out;
  if (o.calf) out.push_back("calf");
  if (o.thigh) out.push_back("thigh");
  return out;
}

}  // namespace

SensorStudy sensor_study(const std::vector<SeparatedSetup>& setups, const SensorStudyOptions& o,
                         const std::function<void(const std::string& step)>& progress) {
  const auto tell = [&](const std::string& step) {
    if (progress) progress(step);
  };
  SensorStudy study;
  SensorErrorOptions eo = o.error;
  for (const SeparatedSetup& s : setups) {
    for (double pr : o.precision_percent) {
      eo.precision = pr / 100.0;
      std::ostringstream step;
      step << "separation " << s.separation << " m, precision " << pr << " %";
      tell(step.str());
      const SensorError e = sensor_error(s.setup, eo);
      for (const std::string& segment : segments(o)) {
        study.errors.push_back({pr, s.separation, segment, segment == "calf" ? e.calf : e.thigh, e.crank_deg});
      }
    }
  }
  if (!o.optimize_placement) return study;
  PlacementOptions po = o.placement;
  po.error = o.error;
  po.error.precision = o.precision_percent.back() / 100.0;
  const SeparatedSetup& reference = setups.back();
  for (const std::string& segment : segments(o)) {
    po.segment = segment;
    tell("optimizing the " + segment + " placement");
    const Placement pl = optimize_placement(reference.setup, po);
    if (!pl.outcome.solved()) {
      study.outcome = pl.outcome;
      return study;
    }
    study.placements.push_back(
        {o.precision_percent.back(), reference.separation, std::hypot(pl.r2.x - pl.r1.x, pl.r2.y - pl.r1.y), pl});
  }
  return study;
}

}  // namespace synth::problems
