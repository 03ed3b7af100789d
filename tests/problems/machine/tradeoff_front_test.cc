// The trade-off front: cells served by the best design meeting their bounds,
// monotone in every bound, and the non-dominated marks.
#include "problems/machine/tradeoff_front.h"

#include <gtest/gtest.h>

namespace synth::problems {
namespace {

TradeoffCell cell(double alpha, double pivot_bound, double base_bound, double j, double max_alpha, double pivot, double base) {
  return {alpha, pivot_bound, base_bound, true, j, max_alpha, pivot, base};
}
TradeoffCell failed(double alpha, double pivot_bound, double base_bound) { return {alpha, pivot_bound, base_bound, false, 0, 0, 0, 0}; }

constexpr double kTol = 0.01;

TEST(TradeoffFront, ALooserCellUsesATighterCellsBetterDesign) {
  // The search at 50 deg found a worse design than the one at 45 deg.
  const std::vector<TradeoffCell> cells = {cell(45, 0.3, 0.09, 0.060, 44.9, 0.28, 0.08), cell(50, 0.3, 0.09, 0.065, 49.0, 0.29, 0.07)};
  const std::vector<TradeoffEntry> f = tradeoff_front(cells, kTol);
  EXPECT_EQ(f[0].design, 0u);
  EXPECT_FALSE(f[0].carried);
  EXPECT_EQ(f[1].design, 0u);
  EXPECT_TRUE(f[1].carried);
  // The 50 deg design is not beaten in every figure (its base radius is smaller).
  EXPECT_EQ(non_dominated(cells), (std::vector<bool>{true, true}));
}

TEST(TradeoffFront, ADesignIsNeverCarriedToBoundsItMisses) {
  // The 50 deg design is better but its pressure angle exceeds 45 deg: the 45 deg cell keeps its own.
  const std::vector<TradeoffCell> cells = {cell(45, 0.3, 0.09, 0.060, 44.99, 0.28, 0.08), cell(50, 0.3, 0.09, 0.050, 45.02, 0.28, 0.08),
                                           cell(45, 0.5, 0.15, 0.058, 45.005, 0.31, 0.08)};
  const std::vector<TradeoffEntry> f = tradeoff_front(cells, kTol);
  EXPECT_EQ(f[0].design, 0u);  // cell 2's pivot 0.31 > 0.3; cell 1's 45.02 deg > 45 + tol
  EXPECT_EQ(f[1].design, 1u);
  EXPECT_EQ(f[2].design, 2u);  // 45.005 deg is within the check's tolerance
  EXPECT_FALSE(f[2].carried);
  // Base radius bound: a design whose base radius is over the bound is not carried.
  const std::vector<TradeoffCell> base = {cell(40, 0.5, 0.2, 0.05, 39, 0.3, 0.15), cell(50, 0.5, 0.1, 0.07, 49, 0.3, 0.09)};
  EXPECT_EQ(tradeoff_front(base, kTol)[1].design, 1u);
}

TEST(TradeoffFront, AFailedCellIsServedByAnyDesignMeetingItsBounds) {
  const std::vector<TradeoffCell> cells = {failed(35, 0.291, 0.086), cell(35, 0.5, 0.15, 0.13, 35, 0.45, 0.1),
                                           failed(40, 0.5, 0.15), cell(35, 0.25, 0.07, 0.2, 34.5, 0.24, 0.06)};
  const std::vector<TradeoffEntry> f = tradeoff_front(cells, kTol);
  EXPECT_EQ(f[0].design, 3u);  // the 0.25 m cell's design fits 0.291 m
  EXPECT_TRUE(f[0].carried);
  EXPECT_EQ(f[2].design, 1u);
  EXPECT_EQ(tradeoff_front({failed(35, 0.2, 0.05)}, kTol)[0].design, TradeoffEntry::kNone);
}

TEST(TradeoffFront, JIsNonIncreasingAsAnyBoundLoosens) {
  // A grid whose own designs are not monotone (a seeded search's).
  std::vector<TradeoffCell> cells;
  const double alphas[] = {35, 40, 45, 50}, pivots[] = {0.25, 0.291, 0.5};
  double j = 0.2;
  for (double a : alphas) {
    for (double p : pivots) {
      j *= (static_cast<int>(a + 100 * p) % 3 == 0) ? 1.1 : 0.8;  // up and down
      cells.push_back(cell(a, p, 0.3 * p, j, a - 0.5, 0.95 * p, 0.25 * p));
    }
  }
  const std::vector<TradeoffEntry> f = tradeoff_front(cells, kTol);
  for (size_t i = 0; i < cells.size(); ++i) {
    for (size_t k = 0; k < cells.size(); ++k) {
      const bool looser = cells[k].alpha_max_deg >= cells[i].alpha_max_deg && cells[k].max_pivot_distance >= cells[i].max_pivot_distance &&
                          cells[k].max_base_radius >= cells[i].max_base_radius;
      if (looser) EXPECT_LE(cells[f[k].design].sum_distance, cells[f[i].design].sum_distance) << i << " -> " << k;
    }
    EXPECT_TRUE(meets_bounds(cells[f[i].design], cells[i], kTol));
  }
}

TEST(TradeoffFront, DominanceNeedsEveryFigureNoWorseAndOneBetter) {
  const TradeoffCell a = cell(50, 1, 1, 0.05, 49, 0.28, 0.07);
  EXPECT_FALSE(dominates(a, a));
  TradeoffCell b = a;
  b.base_radius = 0.071;
  EXPECT_TRUE(dominates(a, b));
  b.sum_distance = 0.049;
  EXPECT_FALSE(dominates(a, b));
  EXPECT_FALSE(dominates(b, a));
  // The 0.06 design is beaten by the 0.05 one in J and matched in the rest;
  // the failed cell's design is no design.
  const std::vector<TradeoffCell> cells = {a, cell(50, 1, 1, 0.06, 49, 0.28, 0.07), failed(50, 1, 1)};
  EXPECT_EQ(non_dominated(cells), (std::vector<bool>{true, false, false}));
  // The front serves the 0.06 cell with the better design, and that one is not dominated.
  const std::vector<TradeoffEntry> f = tradeoff_front(cells, kTol);
  EXPECT_EQ(f[1].design, 0u);
  EXPECT_TRUE(f[1].carried);
  EXPECT_EQ(f[2].design, 0u);
}

TEST(TradeoffFront, APublishedDesignIsMatchedOnlyByADesignNoWorseInEveryFigure) {
  const TradeoffReference built{"built", 0.118, 50, 0.291, 0.086};
  const std::vector<TradeoffCell> cells = {cell(50, 0.291, 0.086, 0.0531, 49.91, 0.283, 0.0756),
                                           cell(50, 0.5, 0.15, 0.0505, 50, 0.336, 0.138),
                                           cell(45, 0.291, 0.086, 0.0595, 45, 0.270, 0.0705)};
  EXPECT_EQ(dominating_design(cells, built, kTol), 0u);  // the least J among those within its size
  const TradeoffReference small{"small", 0.0851, 50, 0.226, 0.057};
  EXPECT_EQ(dominating_design(cells, small, kTol), TradeoffEntry::kNone);
  const TradeoffReference tight{"tight", 0.055, 50, 0.291, 0.086};
  EXPECT_EQ(dominating_design(cells, tight, kTol), 0u);
  const TradeoffReference tighter{"tighter", 0.053, 50, 0.291, 0.086};
  EXPECT_EQ(dominating_design(cells, tighter, kTol), TradeoffEntry::kNone);
  EXPECT_EQ(tradeoff_references().front().sum_distance, 0.118);
}

}  // namespace
}  // namespace synth::problems
