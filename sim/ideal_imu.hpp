// Error-free IMU increments from the truth: dtheta_b = integral of w_ib_b and dvel_b = integral of
// f_b over (t - dt, t], by 4-point Gauss-Legendre quadrature (exact for polynomials of degree 7;
// for the 0.01 s interval and wave periods >= 2 s the relative error is ~ (w dt)^8 / 10^4 < 1e-20).
#pragma once
#include <cstdint>

#include "nav/measurements.hpp"
#include "sim/truth.hpp"

namespace sim {

/// Increments over (t_end - dt, t_end]; t_end and dt in integer nanoseconds (exact sample clock).
nav::ImuSample ideal_imu_sample(const Truth& truth, std::int64_t t_end_ns, std::int64_t dt_ns);

}  // namespace sim
