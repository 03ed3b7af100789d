#include "problems/machine/tradeoff_front.h"

namespace synth::problems {

bool meets_bounds(const TradeoffCell& design, const TradeoffCell& bounds, double alpha_tolerance_deg) {
  return design.passed && design.max_pressure_angle_deg <= bounds.alpha_max_deg + alpha_tolerance_deg &&
         design.pivot_distance <= bounds.max_pivot_distance && design.base_radius <= bounds.max_base_radius;
}

bool dominates(const TradeoffCell& a, const TradeoffCell& b) {
  const bool no_worse = a.sum_distance <= b.sum_distance && a.max_pressure_angle_deg <= b.max_pressure_angle_deg &&
                        a.pivot_distance <= b.pivot_distance && a.base_radius <= b.base_radius;
  const bool better = a.sum_distance < b.sum_distance || a.max_pressure_angle_deg < b.max_pressure_angle_deg ||
                      a.pivot_distance < b.pivot_distance || a.base_radius < b.base_radius;
  return no_worse && better;
}

std::vector<TradeoffEntry> tradeoff_front(const std::vector<TradeoffCell>& cells, double alpha_tolerance_deg) {
  std::vector<TradeoffEntry> out(cells.size());
  for (size_t i = 0; i < cells.size(); ++i) {
    TradeoffEntry& e = out[i];
    if (meets_bounds(cells[i], cells[i], alpha_tolerance_deg)) e.design = i;
    for (size_t j = 0; j < cells.size(); ++j) {
      if (!meets_bounds(cells[j], cells[i], alpha_tolerance_deg)) continue;
      if (e.design == TradeoffEntry::kNone || cells[j].sum_distance < cells[e.design].sum_distance) e.design = j;
    }
    e.carried = e.design != TradeoffEntry::kNone && e.design != i;
  }
  return out;
}

std::vector<bool> non_dominated(const std::vector<TradeoffCell>& cells) {
  std::vector<bool> out(cells.size(), false);
  for (size_t i = 0; i < cells.size(); ++i) {
    if (!cells[i].passed) continue;
    out[i] = true;
    for (const TradeoffCell& other : cells) {
      if (other.passed && dominates(other, cells[i])) out[i] = false;
    }
  }
  return out;
}

const std::vector<TradeoffReference>& tradeoff_references() {
  static const std::vector<TradeoffReference> refs = {
      {"dissertation's built machine", 0.118, 50, 0.291, 0.086},
      {"lag limit 80 deg, CCW (SPEC.md)", 0.0537, 50, 0.297, 0.101},
      {"lag limit 80 deg, CW (SPEC.md)", 0.0537, 50, 0.375, 0.205},
      {"lag limit 79 deg (SPEC.md)", 0.0560, 50, 0.289, 0.093},
      {"lag limit 78 deg, objective sum (SPEC.md)", 0.0579, 50, 0.280, 0.084},
      {"lag limit 77 deg, CCW (SPEC.md)", 0.0625, 50, 0.273, 0.078},
      {"lag limit 77 deg, CW (SPEC.md)", 0.0625, 50, 0.290, 0.119},
      {"lag limit 75 deg (SPEC.md)", 0.0713, 50, 0.260, 0.090},
      {"lag limit 72 deg (SPEC.md)", 0.0851, 50, 0.226, 0.057},
  };
  return refs;
}

size_t dominating_design(const std::vector<TradeoffCell>& cells, const TradeoffReference& r, double alpha_tolerance_deg) {
  const TradeoffCell bounds{r.alpha_max_deg, r.pivot_distance, r.base_radius, true, r.sum_distance, r.alpha_max_deg,
                            r.pivot_distance, r.base_radius};
  size_t best = TradeoffEntry::kNone;
  for (size_t j = 0; j < cells.size(); ++j) {
    if (!meets_bounds(cells[j], bounds, alpha_tolerance_deg) || cells[j].sum_distance > r.sum_distance) continue;
    if (best == TradeoffEntry::kNone || cells[j].sum_distance < cells[best].sum_distance) best = j;
  }
  return best;
}

}  // namespace synth::problems
