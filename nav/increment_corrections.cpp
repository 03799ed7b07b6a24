// SPDX-License-Identifier: Apache-2.0
#include "nav/increment_corrections.hpp"

namespace nav {

CorrectedIncrement IncrementCorrector::next(const Vec3& dth, const Vec3& dv) {
  CorrectedIncrement c;
  c.rotation_b_rad = dth + prev_dtheta_b_rad_.cross(dth) / 12.0;
  c.dvel_b_mps = dv + 0.5 * dth.cross(dv) + dth.cross(dth.cross(dv)) / 6.0;
  c.dvel_b_mps += (prev_dtheta_b_rad_.cross(dv) + prev_dvel_b_mps_.cross(dth)) / 12.0;
  prev_dtheta_b_rad_ = dth;
  prev_dvel_b_mps_ = dv;
  return c;
}

void IncrementCorrector::reset() {
  prev_dtheta_b_rad_.setZero();
  prev_dvel_b_mps_.setZero();
}

}  // namespace nav
