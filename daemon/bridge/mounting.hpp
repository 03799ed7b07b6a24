// SPDX-License-Identifier: Apache-2.0
// A sensor's configured mounting (SensorOptions::mounting_rpy_rad) as the rotation taking sensor-
// axis vectors to body FRD: C_b_s = Rz(yaw) Ry(pitch) Rx(roll), the project's ZYX convention
// (nav/rotation.hpp dcm_from_euler). Roll, pitch, yaw are the angles that turn the body axes
// onto the sensor axes: a sensor whose x axis points to starboard has yaw = +90 deg.
#pragma once
#include <array>

#include "nav/rotation.hpp"

namespace navd {

inline nav::Mat3 mounting_dcm(const std::array<double, 3>& rpy_rad) {
  return nav::dcm_from_euler(rpy_rad[0], rpy_rad[1], rpy_rad[2]);
}

}  // namespace navd
