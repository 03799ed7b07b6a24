// SPDX-License-Identifier: Apache-2.0
#include "daemon/output/reference_point.hpp"

#include <cmath>

#include "nav/earth.hpp"
#include "nav/rotation.hpp"

namespace navd {
namespace {

/// sigma of psi x r per NED axis, psi components independent with sigmas s.
nav::Vec3 rotation_sigma(const nav::Vec3& s, const nav::Vec3& r) {
  const nav::Vec3 s2 = s.cwiseAbs2();
  const nav::Vec3 r2 = r.cwiseAbs2();
  return nav::Vec3(s2.y() * r2.z() + s2.z() * r2.y(), s2.z() * r2.x() + s2.x() * r2.z(),
                   s2.x() * r2.y() + s2.y() * r2.x());
}

nav::Vec3 quadrature(const nav::Vec3& sigma, const nav::Vec3& extra_var) {
  return (sigma.cwiseAbs2() + extra_var).cwiseSqrt();
}

}  // namespace

ReferenceSolution reference_solution(const nav::Solution& s, const nav::Vec3& lever_b_m) {
  ReferenceSolution r;
  const nav::Mat3 C_n_b = nav::dcm_from_euler(s.rpy_rad.x(), s.rpy_rad.y(), s.rpy_rad.z());
  const nav::Vec3 lever_n = C_n_b * lever_b_m;
  const nav::Vec3 rot_n = C_n_b * s.angular_rate_b_radps.cross(lever_b_m);
  // Earth::displace uses the curvature radii at the IMU: the error of the flat step is of
  // order |l|^2 / R, 1.6e-5 m for a 10 m lever.
  r.position = nav::Earth::wgs84().displace(s.position, lever_n);
  r.velocity_n_mps = s.velocity_n_mps + rot_n;
  r.sigma_position_ned_m = quadrature(s.sigma_position_ned_m, rotation_sigma(s.sigma_attitude_rad, lever_n));
  r.sigma_velocity_ned_mps = quadrature(s.sigma_velocity_ned_mps, rotation_sigma(s.sigma_attitude_rad, rot_n));
  return r;
}

}  // namespace navd
