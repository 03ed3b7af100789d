#pragma once
// What design_cam (problems/cam/cam_design.h) reports about a solved cam centre:
// its sizes and extremes on the fine sampling, the constraints that hold
// it, and the curves drawn from it.
#include <vector>

#include "problems/cam/cam_center.h"
#include "problems/cam/cam_design.h"

namespace synth::problems {

// Centre, sizes, extreme radii, pressure angle and convex pitch radius
// (those two at the cam's own extremes between the fine samples), undercut
// and base-circle flags (metres, physical frame where CamDesign says so).
void measure_cam(const UnitCamProblem& problem, const CamProfile& follower, const CamSamples& fine,
                 geometry::Point2 center, double follower_length, int crank_direction, CamDesign* d);

// The pressure, undercut and clip-box constraints active at the centre, one
// per kind and place. With `same_problem` they are the exact region
// optimum's; otherwise those met with equality among the sampled ones.
std::vector<CamActive> binding_constraints(const UnitCamProblem& problem, const geometry::PermissibleRegion& region,
                                           bool same_problem, const CamSamples& pressure, const CamSamples& curvature,
                                           geometry::Point2 center);

// The envelopes of the pressure lines (design frame) and the pitch curve and
// profile (physical frame), one point per sample, in metres.
void draw_cam(const UnitCamProblem& problem, const CamSamples& samples, geometry::Point2 center, double follower_length,
              int crank_direction, CamDesign* d);

}  // namespace synth::problems
