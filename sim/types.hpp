// SPDX-License-Identifier: Apache-2.0
// Vector and matrix aliases of the simulator (the same Eigen types as nav::Vec3 / nav::Mat3).
#pragma once
#include <Eigen/Core>

namespace sim {
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
}  // namespace sim
