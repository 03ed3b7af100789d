#pragma once
#include <cmath>

#include "geometry/ordered_match.h"

namespace synth::geometry {

// a turned by t (rad) counter-clockwise about the origin.
inline Point2 rotate(double t, Point2 a) {
  const double c = std::cos(t), s = std::sin(t);
  return {c * a.x - s * a.y, s * a.x + c * a.y};
}

}  // namespace synth::geometry
