// SPDX-License-Identifier: Apache-2.0
// Static / moored self-alignment from the IMU alone: levelling and gyrocompassing in the
// inertial frame, which keeps working while the vessel rolls, pitches and heaves at its mooring.
//
// Method (inertial-frame, vector-observation coarse alignment; Silson 2011 "Coarse alignment of a
// ship's strapdown inertial attitude reference system using velocity loci", IEEE TIM 60(6);
// Wu & Pan 2013 "Velocity/position integration formula, part I", IEEE TAES 49(2); Groves 2013
// sec. 5.6 and 14.2; Titterton & Weston 2004 ch. 10):
//
//   C_n_b(t) = C_n(t)_n0 * C_n0_b0 * C_b0_b(t)
//
//   * n0 / b0: the NED and body frames at the start, frozen in inertial space;
//   * C_b0_b(t): integrated from the gyro increments (coning correction);
//   * C_n(t)_n0 = exp(-t [w_ie_n x]): Earth rotation at the known latitude (vehicle moored);
//   * C_n0_b0: a constant, solved as Wahba's problem (SVD) from the pairs
//       p(t) = int_0^t int_0^s C_b0_b f_b   (IMU, doubly integrated specific force, with sculling;
//       both corrections from nav/increment_corrections.hpp)
//       q(t) = int_0^t int_0^s C_n0_n (-g_n) (the same integral of the known gravity, closed form)
//     with q(t) = C_n0_b0 p(t) + r0 + v0 t + (bounded wave displacement), r0/v0 the unknown
//     initial wave displacement/velocity. Both nuisance terms are removed exactly by projecting the
//     pairs on the complement of span{1, t} before Wahba (derived in inertial_alignment.cpp), so
//     the initial wave velocity (which would otherwise grow linearly) costs nothing and the
//     remaining wave displacement is bounded (metres) against a signal that grows as t^2 (tilt)
//     and t^3 (heading). The fit is weighted by w(t) = t (T - t), a taper that vanishes at both
//     window ends, which cuts the leak of the bounded wave displacement into the heading by a
//     further factor ~18 / (omega T) (16x for 8 s waves at T = 300 s) for 5 % more ARW noise.
//
// The per-sample path keeps only fixed-size running sums (no allocation, no history): the
// weighted Wahba attitude-profile matrix B is assembled from them when C_n_b() is asked for
// (the taper depends on T only polynomially, so sums of t^j q p^T, j <= 2, suffice).
#pragma once
#include <array>
#include <cstdint>
#include <optional>

#include "nav/config.hpp"
#include "nav/earth.hpp"
#include "nav/increment_corrections.hpp"
#include "nav/measurements.hpp"
#include "nav/rotation.hpp"
#include "nav/time.hpp"

namespace nav {

class InertialFrameAligner {
 public:
  /// Why the last add() was refused (the aligner state is untouched by a refused sample).
  /// NonFinite, BadInterval and Implausible are nav::check_imu_sample's faults.
  enum class Reject : std::uint8_t { None, NonFinite, BadInterval, Implausible, TimeNotIncreasing };

  /// approximate_position: latitude (and height, for normal gravity) of the mooring; the
  /// longitude is not used. min_duration_s: C_n_b() returns nullopt before this much data.
  explicit InertialFrameAligner(const Geodetic& approximate_position,
                                const AlignmentConfig& config = AlignmentConfig{},
                                double min_duration_s = 120.0);

  /// Restart from scratch (keeps position and config).
  void reset();

  /// Feeds one IMU sample. Returns false (and records last_reject()) for a sample that fails
  /// nav::check_imu_sample or a time that does not advance. A gap in
  /// the sample stream (missing increments cannot be integrated) restarts the alignment from
  /// this sample; restarts() counts those.
  bool add(const ImuSample& s);

  /// Seconds of IMU data integrated since the (re)start.
  double elapsed_s() const { return elapsed_s_; }
  /// Time of validity of the latest accepted sample.
  Time time() const { return last_t_; }
  /// True once the configured coarse window (AlignmentConfig::coarse_duration_s) is covered.
  bool complete() const { return elapsed_s_ >= config_.coarse_duration_s; }

  /// Attitude at the latest sample, or nullopt when not solvable yet (too little data, the
  /// observation geometry not yet rank 2, or anything non-finite). Never returns NaN.
  std::optional<Mat3> C_n_b() const;
  /// The constant solved by Wahba: start NED (inertially frozen) from start body.
  std::optional<Mat3> C_n0_b0() const;

  /// 1-sigma (north tilt, east tilt, heading) in rad that the sensor errors in `imu` allow
  /// after elapsed_s() of moored alignment (derivation in inertial_alignment.cpp). Excludes the
  /// wave/mooring-motion residual, which falls as 1/T^4 (formula and numbers in the .cpp).
  Vec3 sigma_attitude_rad(const ImuNoise& imu) const;

  Reject last_reject() const { return last_reject_; }
  std::uint64_t rejected() const { return rejected_; }
  std::uint64_t restarts() const { return restarts_; }
  std::uint64_t samples() const { return n_; }

 private:
  void start_from(const ImuSample& s);
  void integrate(const ImuSample& s);
  Vec3 reference_position(double t_s) const;  // q(t) in n0, closed form

  Geodetic position_;
  AlignmentConfig config_;
  double min_duration_s_;
  Vec3 omega_ie_n_;  // Earth rate in NED (= in n0)
  Vec3 gravity_n_;   // normal gravity in NED at the mooring

  // integration state
  bool started_ = false;
  Time t0_{};           // start of the first interval
  Time last_t_{};
  double elapsed_s_ = 0.0;
  Quat q_b0_b_ = Quat::Identity();
  Vec3 v_b0_ = Vec3::Zero();  // int C_b0_b f_b
  Vec3 p_b0_ = Vec3::Zero();  // int int C_b0_b f_b
  IncrementCorrector corrector_;

  // running sums for the weighted, projected Wahba problem (t in seconds since t0_):
  // s_t_[j] = sum t^j (j <= 4), s_p_[j] = sum t^j p, s_q_[j] = sum t^j q (j <= 3),
  // s_qp_[j] = sum t^j q p^T (j <= 2)
  std::uint64_t n_ = 0;
  std::array<double, 5> s_t_{};
  std::array<Vec3, 4> s_p_{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  std::array<Vec3, 4> s_q_{Vec3::Zero(), Vec3::Zero(), Vec3::Zero(), Vec3::Zero()};
  std::array<Mat3, 3> s_qp_{Mat3::Zero(), Mat3::Zero(), Mat3::Zero()};

  Reject last_reject_ = Reject::None;
  std::uint64_t rejected_ = 0;
  std::uint64_t restarts_ = 0;
};

}  // namespace nav
