// SPDX-License-Identifier: Apache-2.0
// The one plausibility rule for an IMU sample entering the navigation core (mechanization and
// both coarse aligners): a sample that fails it is refused whole and leaves the state untouched.
#pragma once
#include <cstdint>

#include "nav/measurements.hpp"

namespace nav {

/// Beyond any navigation-grade IMU: FOG IMUs range to ~8.7 rad/s (KVH 1750: 490 deg/s) and
/// accelerometers to ~30 g; a sample claiming more is corrupt, not a manoeuvre.
inline constexpr double kMaxImuRateRadps = 10.0;
inline constexpr double kMaxImuSpecificForceMps2 = 300.0;
/// Longer increments cannot be integrated as one interval (the coning/sculling and rate models
/// assume a short, uniform interval); a longer silence is a gap for the caller to handle.
inline constexpr double kMaxImuInterval_s = 1.0;

enum class ImuSampleFault : std::uint8_t {
  None,
  NonFinite,    ///< NaN or infinity in an increment or the interval
  BadInterval,  ///< interval not in (0, kMaxImuInterval_s]
  Implausible,  ///< mean rate or specific force over the interval beyond the limits above
};

ImuSampleFault check_imu_sample(const ImuSample& s);
const char* to_string(ImuSampleFault f);

}  // namespace nav
