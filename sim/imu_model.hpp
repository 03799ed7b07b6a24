// SPDX-License-Identifier: Apache-2.0
// IMU error model applied to ideal increments, per axis and independent between axes:
//   bias = b_turn_on + b_gm + b_rw
//     b_turn_on ~ N(0, initial sigma), constant for the run
//     b_gm      first-order Gauss-Markov (bias instability sigma, correlation time tau):
//               b_k+1 = e^(-dt/tau) b_k + sigma sqrt(1 - e^(-2 dt/tau)) n   (exact discretisation of db/dt = -b/tau + w, Groves 2013 sec. 14.2.6)
//     b_rw      random walk (RRW): b_k+1 = b_k + q_rrw sqrt(dt) n
//   increment = ideal + bias dt + N * sqrt(dt) n      (N = ARW for gyros, VRW for accelerometers)
// Optional deterministic errors, drawn once per run from their sigma (off by default):
//   increment = (I + diag(scale) + M) ideal, M with zero diagonal = small axis misalignments
//   (non-orthogonality), independently for gyros and accelerometers.
// An Allan deviation of the output therefore has slope -1/2 with sigma(1 s) = N (ARW/VRW),
// as IEEE Std 952 defines them. Units: nav::ImuNoise (rad, s, m).
#pragma once
#include "nav/config.hpp"
#include "nav/measurements.hpp"
#include "sim/random.hpp"
#include "sim/types.hpp"

namespace sim {

struct ImuOptions {
  double rate_hz = 100.0;
  bool noise = true;               ///< false = perfect increments
  nav::ImuNoise spec = nav::ImuNoise::fog100();
  double gyro_scale_factor_ppm = 0.0;    ///< 1 sigma per axis
  double accel_scale_factor_ppm = 0.0;
  double axis_misalignment_urad = 0.0;   ///< 1 sigma per off-diagonal element
};

class ImuErrorModel {
 public:
  ImuErrorModel(const ImuOptions& opt, std::uint64_t seed);
  /// Adds the errors of one interval of length ideal.dt_s to `ideal`.
  nav::ImuSample corrupt(const nav::ImuSample& ideal);
  Vec3 gyro_bias_radps() const { return g_on_ + g_gm_ + g_rw_; }
  Vec3 accel_bias_mps2() const { return a_on_ + a_gm_ + a_rw_; }
  /// I + scale + misalignment for the gyros and accelerometers (identity when off).
  const Mat3& gyro_error_matrix() const { return g_m_; }
  const Mat3& accel_error_matrix() const { return a_m_; }

 private:
  static void gauss_markov(Vec3& b, double sigma, double tau, double dt, Rng& rng);
  ImuOptions opt_;
  Rng rng_;
  Vec3 g_on_, g_gm_, g_rw_, a_on_, a_gm_, a_rw_;
  Mat3 g_m_ = Mat3::Identity(), a_m_ = Mat3::Identity();
  bool matrices_ = false;
};

}  // namespace sim
