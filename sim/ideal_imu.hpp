// SPDX-License-Identifier: Apache-2.0
// Error-free IMU increments from the truth: dtheta_b = integral of w_ib_b and dvel_b = integral of
// f_b over (t - dt, t], by 3-point Gauss-Legendre quadrature (exact for polynomials of degree 5;
// error ~ (w dt)^6 / 2e6 relative for a sinusoid of frequency w: < 1e-14 for the 0.01 s interval
// and the fastest wave component, 3.8 rad/s).
#pragma once
#include <cstdint>

#include "nav/measurements.hpp"
#include "sim/truth.hpp"

namespace sim {

class IdealImu {
 public:
  /// dt_ns: the IMU sample period (integer nanoseconds: an exact sample clock).
  IdealImu(const Truth& truth, std::int64_t dt_ns);
  /// Increments over (t_end - dt, t_end].
  nav::ImuSample sample(std::int64_t t_end_ns) const;

 private:
  const Truth& truth_;
  std::int64_t dt_ns_;
  double dt_s_;
  Waves::OffsetTable table_;  ///< wave phase rotations of the quadrature nodes
};

/// One-off convenience (builds the node table each call).
nav::ImuSample ideal_imu_sample(const Truth& truth, std::int64_t t_end_ns, std::int64_t dt_ns);

}  // namespace sim
