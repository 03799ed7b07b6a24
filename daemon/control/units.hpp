// SPDX-License-Identifier: Apache-2.0
// Radians inside, degrees at the protocol edge.
#pragma once
#include <cmath>

#include "nav/angle_units.hpp"

namespace navd {

using nav::kRadToDeg;

inline double deg(double rad) { return rad * kRadToDeg; }
/// An angle in degrees, wrapped to [0, 360).
inline double deg_0_360(double rad) {
  double d = std::fmod(rad * kRadToDeg, 360.0);
  if (d < 0.0) d += 360.0;
  return d >= 360.0 ? 0.0 : d;
}

}  // namespace navd
