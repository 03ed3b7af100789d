#pragma once
// A cam's conditions between its samples. The pressure angle and the pitch
// curvature are smooth in the cam angle, but a sharp cam's curvature peaks
// within a hundredth of a degree: the largest value on the fine samples
// can miss the true one (the default design's 44 mm pitch radius was
// 43.9 mm between them). Each local maximum over the samples is refined by
// golden-section search between its neighbours, so what is reported and
// held is the cam's own extreme, not the samples'.
#include <vector>

#include "geometry/cam.h"
#include "problems/cam/cam_center.h"
#include "problems/cam/cam_design.h"

namespace synth::problems {

struct CamPeak {
  double theta = 0;  // rad, design frame
  geometry::FollowerState state;
  double value = 0;
};

// The samples must be equally spaced over the whole turn (sample_follower).
// A sample whose value is infinite (the pitch curve stops there) is a peak
// as it stands, so no sampled violation is ever lost to the refinement.
// |pressure angle| at each of its local maxima over `samples`, refined.
std::vector<CamPeak> pressure_peaks(const geometry::CamSetup& cam, const CamProfile& follower, const CamSamples& samples);
// Convex pitch curvature (1 / L, positive) at each of its local maxima, refined.
std::vector<CamPeak> curvature_peaks(const geometry::CamSetup& cam, const CamProfile& follower, const CamSamples& samples);

}  // namespace synth::problems
