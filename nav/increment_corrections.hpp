// SPDX-License-Identifier: Apache-2.0
// Coning, sculling and rotation compensation of IMU increments: the one implementation used by
// the strapdown mechanization and both coarse aligners.
//
// Two-sample, previous-interval form (Savage 1998, "Strapdown inertial navigation integration
// algorithm design", JGCD 21(1)-(2), parts 1-2; Groves 2013 eq. 5.97):
//   rotation vector  phi  = dth + 1/12 dth_prev x dth
//   velocity         dv_b = dv + 1/2 dth x dv + 1/6 dth x (dth x dv)
//                           + 1/12 (dth_prev x dv + dv_prev x dth)
// The 1/6 term is the third-order rotation term, exact for a constant rate
// (int_0^T exp(t [w x]) f dt); it removes a rectified vertical error of ~(w dt)^2 g dt / 6 per
// step under coning. Both two-sample terms vanish for the first interval after a reset.
#pragma once
#include "nav/rotation.hpp"

namespace nav {

/// Rotation of the body frame over one interval and the velocity increment, both resolved in
/// the body frame at the start of that interval.
struct CorrectedIncrement {
  Vec3 rotation_b_rad = Vec3::Zero();
  Vec3 dvel_b_mps = Vec3::Zero();
};

/// Keeps the previous interval's increments that the two-sample terms need.
class IncrementCorrector {
 public:
  friend struct StateAccess;  // a recording's checkpoint (nav/navigator_state.cpp)
  /// Corrects the increments of the next interval (uniform intervals assumed, as the two-sample
  /// formulas are) and remembers them for the one after.
  CorrectedIncrement next(const Vec3& dtheta_b_rad, const Vec3& dvel_b_mps);
  /// The next interval has no predecessor (start, or after a gap in the sample stream).
  void reset();

 private:
  Vec3 prev_dtheta_b_rad_ = Vec3::Zero();
  Vec3 prev_dvel_b_mps_ = Vec3::Zero();
};

}  // namespace nav
