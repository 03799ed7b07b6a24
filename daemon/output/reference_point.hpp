// SPDX-License-Identifier: Apache-2.0
// The navigation solution moved from the IMU to the configured output reference point (the
// vessel's reference point, a sonar head), as PHINS-class INS offer: position, velocity and
// their sigma all refer to that point. Pure.
//
// With l the lever arm in body FRD and C_n_b from roll/pitch/yaw (nav/rotation.hpp):
//   p_ref = p_imu + C_n_b l                    (NED offset, to lat/lon/h with Earth::displace)
//   v_ref = v_imu + C_n_b (w_ib_b x l)         (rigid-body rotation term)
// w_ib_b is the bias-corrected gyro rate; using it instead of w_nb_b = w_ib_b - C_b_n w_in_n
// neglects Earth and transport rate, at most 7.3e-5 rad/s x |l| (0.7 mm/s for 10 m).
// Sigma: the IMU's sigma plus, in quadrature, the attitude error's share: a NED tilt/heading
// error psi moves the lever by psi x r (r = C_n_b l), so per axis, with independent psi
// components, sigma_N^2 += sE^2 rD^2 + sD^2 rE^2 (and cyclic). Each term is bounded by
// sigma_att x |l|. The velocity sigma gets the same term with r = C_n_b (w x l).
#pragma once

#include "nav/solution.hpp"

namespace navd {

struct ReferenceSolution {
  nav::Geodetic position;
  nav::Vec3 velocity_n_mps = nav::Vec3::Zero();
  nav::Vec3 sigma_position_ned_m = nav::Vec3::Zero();
  nav::Vec3 sigma_velocity_ned_mps = nav::Vec3::Zero();
};

ReferenceSolution reference_solution(const nav::Solution& s, const nav::Vec3& lever_b_m);

}  // namespace navd
