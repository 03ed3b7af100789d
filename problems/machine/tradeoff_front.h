#pragma once
// The trade-off front between path fit and cam: a grid of cells, each a
// pressure-angle limit and a cam size bound with the design synthesized
// for it, made monotone by letting every cell use the best design of any
// cell whose design also meets its bounds (a design for a tighter bound is
// a design for every looser one), and each design marked when no other is
// as good in all of J, pressure angle and cam size and better in one.
#include <cstddef>
#include <string>
#include <vector>

namespace synth::problems {

// The bounds of a cell and what its design achieved (the exact stages' figures).
struct TradeoffCell {
  double alpha_max_deg = 0, max_pivot_distance = 0, max_base_radius = 0;  // the bounds
  bool passed = false;  // the design passed every check of synth design
  double sum_distance = 0, max_pressure_angle_deg = 0, pivot_distance = 0, base_radius = 0;
};

// The design a cell is served by.
struct TradeoffEntry {
  static constexpr size_t kNone = static_cast<size_t>(-1);
  size_t design = kNone;  // index of the cell whose design it is; kNone: no design meets the bounds
  bool carried = false;   // the design is another cell's
};

// A design meets a cell's bounds as the checks of synth design test them
// (the pressure angle within alpha_tolerance_deg of the limit).
bool meets_bounds(const TradeoffCell& design, const TradeoffCell& bounds, double alpha_tolerance_deg);

// a at least as good as b in J, largest pressure angle, pivot distance and
// base radius, and better in one.
bool dominates(const TradeoffCell& a, const TradeoffCell& b);

// For every cell, the passed design of least J among all cells' designs
// that meet its bounds (ties: its own, else the first). Such a design is
// never dominated by another: one as good in every figure meets the same bounds.
std::vector<TradeoffEntry> tradeoff_front(const std::vector<TradeoffCell>& cells, double alpha_tolerance_deg);

// For every cell, whether its own design passed and no other passed design dominates it.
std::vector<bool> non_dominated(const std::vector<TradeoffCell>& cells);

// A published design to hold the front against.
struct TradeoffReference {
  std::string label;
  double sum_distance, alpha_max_deg, pivot_distance, base_radius;
};
// The dissertation's built machine and the hand-tuned lag-limit designs of
// SPEC.md (H = 1.75 m, L = 0.2 m, roller 0.2 L).
const std::vector<TradeoffReference>& tradeoff_references();

// The passed design of least J that matches or beats the reference in
// every figure (J, pressure angle, pivot distance, base radius); kNone if none.
size_t dominating_design(const std::vector<TradeoffCell>& cells, const TradeoffReference& r, double alpha_tolerance_deg);

}  // namespace synth::problems
