#pragma once
// The cam-centre problem behind design_cam (problems/cam/cam_design.h), with the
// follower length L as unit: the sampled follower states it is posed on, and
// Ipopt's nearest centre under the sampled pressure-angle and
// pitch-curvature conditions.
#include <vector>

#include "geometry/cam.h"
#include "solvers/constrained_lsq.h"

namespace synth::problems {

// Follower states at cam angles theta (rad), index by index.
struct CamSamples {
  std::vector<double> theta;
  std::vector<geometry::FollowerState> state;
  void add(double t, const geometry::FollowerState& s) {
    theta.push_back(t);
    state.push_back(s);
  }
};

// One cam-size problem in the design frame, L = 1.
struct UnitCamProblem {
  int sigma = 1;               // cam rotation relative to the follower frame
  double alpha_max = 0;        // rad
  double roller_ratio = 0;     // R_r / L
  double kappa_max = 0;        // the undercut bound on the convex pitch curvature, 1 / L
  double box = 0;              // half width of the region's clip box
  geometry::Point2 b0{1.0, 0.0};  // the roller centre at zero displacement
  geometry::Point2 target;     // b0 (smallest prime circle) or the pivot (smallest pivot distance)
  geometry::CamSetup cam(geometry::Point2 center) const { return {1.0, roller_ratio, sigma, center}; }
};

// The cam centre nearest the target under |alpha| <= alpha_max at every
// `pressure` sample and, when `curvature` is given, pitch curvature <=
// kappa_max at its samples. Starts from *center and writes the answer there.
solvers::SolveResult solve_cam_center(const UnitCamProblem& problem, const CamSamples& pressure,
                                      const CamSamples* curvature, geometry::Point2* center);

}  // namespace synth::problems
