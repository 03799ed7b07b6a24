// SPDX-License-Identifier: Apache-2.0
// Degree <-> radian factors for the drivers' edges (sensor units, NMEA):
// radians inside navd, degrees only where a protocol speaks them.
#pragma once

#include <numbers>

namespace drivers {

inline constexpr double kDegToRad = std::numbers::pi / 180.0;
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;

}  // namespace drivers
