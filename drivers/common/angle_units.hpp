// SPDX-License-Identifier: Apache-2.0
// Degree <-> radian factors for the drivers' edges (sensor units, NMEA):
// radians inside navd, degrees only where a protocol speaks them.
#pragma once

#include "nav/angle_units.hpp"

namespace drivers {

using nav::kDegToRad;
using nav::kRadToDeg;

}  // namespace drivers
