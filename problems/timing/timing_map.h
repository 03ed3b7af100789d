#pragma once
// Discrete timing map of a linkage (dissertation §3.3): each gait sample's
// ankle target gets the crank angle of its closest coupler point, in order
// round the curve, and theta_out(i) = theta_i - theta_ref is the crank
// rotation (in the crank's own direction) at gait time
// theta_in(i) = (i - 1) 360 / N.
#include <vector>

#include "geometry/fourbar.h"
#include "geometry/leg.h"
#include "geometry/ordered_match.h"

namespace synth::problems {

struct TimingMap {
  int direction = 1;           // +1: the crank turns CCW (theta increases), -1: CW
  double theta_ref = 0.0;      // rad, crank angle at the first gait sample
  std::vector<double> theta;   // rad, absolute crank angle per distinct target
  std::vector<double> distance;  // m, target to its matched coupler point
  // The closed cycle: N + 1 samples, x from 0 to 360 deg and crank_out from
  // 0 to 360 deg (the last repeats the first, one turn later).
  std::vector<double> x_deg, crank_out_deg;
  // Crank angle for a given rotation from theta_ref, in degrees.
  double crank_at(double out_deg) const;
};

// Throws synth::InfeasibleError if the linkage does not close over a full
// turn or no ordered match exists.
TimingMap timing_map(const geometry::FourBar& fb, const std::vector<geometry::Point2>& targets);

// The map of given crank angles (rad, one per target, visited in `direction`);
// throws synth::InputError if they do not go once round in order.
TimingMap timing_map_from_angles(const geometry::FourBar& fb, const std::vector<geometry::Point2>& targets,
                                 const std::vector<double>& theta, int direction);

// Hip and knee (rad) with the ankle at the coupler point for crank angle
// theta; false where the leg cannot reach it or the loop does not close.
bool joints_at_crank(const geometry::FourBar& fb, const geometry::LegLengths& leg, double theta,
                     double* hip, double* knee);

}  // namespace synth::problems
