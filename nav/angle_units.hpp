// SPDX-License-Identifier: Apache-2.0
// Degree <-> radian factors, defined once for the whole project (the core, the simulator, the
// drivers' and the daemon's edges): radians inside, degrees only where a person or a protocol
// reads them. Header-only and dependency-free, so the drivers may use it without the core.
#pragma once

#include <numbers>

namespace nav {

inline constexpr double kDegToRad = std::numbers::pi / 180.0;
inline constexpr double kRadToDeg = 180.0 / std::numbers::pi;

}  // namespace nav
