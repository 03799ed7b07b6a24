// SPDX-License-Identifier: Apache-2.0
#include "sim/imu_model.hpp"

#include <cmath>

namespace sim {

namespace {
Vec3 normal3(Rng& r) {
  const double x = r.normal(), y = r.normal(), z = r.normal();
  return Vec3(x, y, z);
}
}  // namespace

ImuErrorModel::ImuErrorModel(const ImuOptions& opt, std::uint64_t seed)
    : opt_(opt), rng_(seed), g_rw_(Vec3::Zero()), a_rw_(Vec3::Zero()) {
  const nav::ImuNoise& n = opt_.spec;
  g_on_ = n.gyro_bias_initial_sigma_radps * normal3(rng_);
  a_on_ = n.accel_bias_initial_sigma_mps2 * normal3(rng_);
  g_gm_ = n.gyro_bias_instability_radps * normal3(rng_);  // stationary start of the GM process
  a_gm_ = n.accel_bias_instability_mps2 * normal3(rng_);
  // Fixed per run; drawn from their own stream so that switching them on leaves the noise unchanged.
  if (opt_.gyro_scale_factor_ppm > 0.0 || opt_.accel_scale_factor_ppm > 0.0 || opt_.axis_misalignment_urad > 0.0) {
    Rng det(mix64(seed + 7));
    auto draw = [&det, this](double scale_ppm) {
      Mat3 m = Mat3::Identity();
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          m(i, j) += (i == j ? scale_ppm * 1e-6 : opt_.axis_misalignment_urad * 1e-6) * det.normal();
      return m;
    };
    g_m_ = draw(opt_.gyro_scale_factor_ppm);
    a_m_ = draw(opt_.accel_scale_factor_ppm);
    matrices_ = true;
  }
}

void ImuErrorModel::gauss_markov(Vec3& b, double sigma, double tau, double dt, Rng& rng) {
  if (sigma <= 0.0 || tau <= 0.0) {  // process switched off: no draws
    b.setZero();
    return;
  }
  const double phi = std::exp(-dt / tau);
  b = phi * b + sigma * std::sqrt(1.0 - phi * phi) * normal3(rng);
}

nav::ImuSample ImuErrorModel::corrupt(const nav::ImuSample& ideal) {
  if (!opt_.noise) return ideal;
  const nav::ImuNoise& n = opt_.spec;
  const double dt = ideal.dt_s, sdt = std::sqrt(dt);
  nav::ImuSample s = ideal;
  if (matrices_) {
    s.dtheta_b_rad = g_m_ * ideal.dtheta_b_rad;
    s.dvel_b_mps = a_m_ * ideal.dvel_b_mps;
  }
  s.dtheta_b_rad += gyro_bias_radps() * dt + n.gyro_arw_rad_per_sqrt_s * sdt * normal3(rng_);
  s.dvel_b_mps += accel_bias_mps2() * dt + n.accel_vrw_mps_per_sqrt_s * sdt * normal3(rng_);
  gauss_markov(g_gm_, n.gyro_bias_instability_radps, n.gyro_bias_tau_s, dt, rng_);
  gauss_markov(a_gm_, n.accel_bias_instability_mps2, n.accel_bias_tau_s, dt, rng_);
  if (n.gyro_rrw_radps_per_sqrt_s > 0.0) g_rw_ += n.gyro_rrw_radps_per_sqrt_s * sdt * normal3(rng_);
  if (n.accel_rrw_mps2_per_sqrt_s > 0.0) a_rw_ += n.accel_rrw_mps2_per_sqrt_s * sdt * normal3(rng_);
  return s;
}

}  // namespace sim
