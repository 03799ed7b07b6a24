// SPDX-License-Identifier: Apache-2.0
// Small rotation helpers. Frames: NED navigation frame n, body FRD b, DVL frame d.
// C_a_b takes b-frame vectors to frame a (v_a = C_a_b v_b). Euler angles ZYX (yaw, pitch, roll).
#pragma once
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <Eigen/Geometry>

namespace nav {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;

/// [v x]: skew-symmetric matrix with skew(a) * b == a.cross(b).
inline Mat3 skew(const Vec3& v) {
  Mat3 m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

/// Rotation vector -> unit quaternion (exact, stable for small angles).
inline Quat quat_from_rotvec(const Vec3& phi) {
  const double a = phi.norm();
  if (a < 1e-8) {
    // second-order series keeps the unit norm to 1e-24
    const Vec3 v = 0.5 * phi;
    return Quat(1.0 - 0.125 * a * a, v.x(), v.y(), v.z()).normalized();
  }
  const Vec3 axis = phi / a;
  const double s = std::sin(0.5 * a);
  return Quat(std::cos(0.5 * a), axis.x() * s, axis.y() * s, axis.z() * s);
}

/// Unit quaternion -> rotation vector (shortest).
inline Vec3 rotvec_from_quat(Quat q) {
  if (q.w() < 0) q.coeffs() = -q.coeffs();
  const Vec3 v = q.vec();
  const double s = v.norm();
  if (s < 1e-12) return 2.0 * v;
  return 2.0 * std::atan2(s, q.w()) * v / s;
}

/// C_n_b from ZYX Euler angles: C_n_b = Rz(yaw) Ry(pitch) Rx(roll).
inline Mat3 dcm_from_euler(double roll_rad, double pitch_rad, double yaw_rad) {
  return (Eigen::AngleAxisd(yaw_rad, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch_rad, Vec3::UnitY()) *
          Eigen::AngleAxisd(roll_rad, Vec3::UnitX()))
      .toRotationMatrix();
}

/// ZYX Euler angles (roll, pitch, yaw) of C_n_b; yaw in (-pi, pi].
inline Vec3 euler_from_dcm(const Mat3& C) {
  const double pitch = std::asin(std::clamp(-C(2, 0), -1.0, 1.0));
  const double roll = std::atan2(C(2, 1), C(2, 2));
  const double yaw = std::atan2(C(1, 0), C(0, 0));
  return Vec3(roll, pitch, yaw);
}

/// Wraps an angle to (-pi, pi].
inline double wrap_pi(double a) {
  if (a > -M_PI && a <= M_PI) return a;  // the usual case, without the cost of remainder()
  a = std::remainder(a, 2.0 * M_PI);
  return a <= -M_PI ? a + 2.0 * M_PI : a;
}

}  // namespace nav
