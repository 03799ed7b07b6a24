// SPDX-License-Identifier: Apache-2.0
#include "nav/imu_sample_check.hpp"

#include <cmath>

namespace nav {

ImuSampleFault check_imu_sample(const ImuSample& s) {
  if (!s.dtheta_b_rad.allFinite() || !s.dvel_b_mps.allFinite() || !std::isfinite(s.dt_s))
    return ImuSampleFault::NonFinite;
  if (!(s.dt_s > 0.0 && s.dt_s <= kMaxImuInterval_s)) return ImuSampleFault::BadInterval;
  if (s.dtheta_b_rad.norm() > kMaxImuRateRadps * s.dt_s ||
      s.dvel_b_mps.norm() > kMaxImuSpecificForceMps2 * s.dt_s)
    return ImuSampleFault::Implausible;
  return ImuSampleFault::None;
}

const char* to_string(ImuSampleFault f) {
  switch (f) {
    case ImuSampleFault::None: return "none";
    case ImuSampleFault::NonFinite: return "non_finite";
    case ImuSampleFault::BadInterval: return "bad_interval";
    case ImuSampleFault::Implausible: return "implausible";
  }
  return "?";
}

}  // namespace nav
