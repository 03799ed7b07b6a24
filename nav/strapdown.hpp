// SPDX-License-Identifier: Apache-2.0
// Strapdown inertial mechanization in the local-level NED frame (Savage 1998; Groves 2013
// ch. 5.4): delta-angle/delta-velocity increments, rotation, coning and sculling
// corrections (nav/increment_corrections.hpp), quaternion attitude, Earth-rate, transport-rate and Coriolis terms,
// latitude/longitude/height integration. Works at any IMU rate (50-1000 Hz).
#pragma once
#include "nav/earth.hpp"
#include "nav/increment_corrections.hpp"
#include "nav/local_gravity.hpp"
#include "nav/measurements.hpp"

namespace nav {

/// Whole-value navigation state of the IMU reference point.
struct NavState {
  Time t;
  Geodetic position;
  Vec3 v_n_mps = Vec3::Zero();
  Quat q_n_b = Quat::Identity();  ///< rotates body vectors into NED (C_n_b)
};

/// Bias-corrected increments of one interval, as used by the mechanization.
struct Increments {
  double dt_s = 0.0;
  Vec3 dtheta_b_rad = Vec3::Zero();
  Vec3 dvel_b_mps = Vec3::Zero();
};

class Strapdown {
 public:
  friend struct StateAccess;  // a recording's checkpoint (nav/navigator_state.cpp)
  /// Starts from s; the next step has no previous increments (first-sample coning terms are zero).
  void reset(const NavState& s);
  /// Advances the state over one interval ending at t with increments inc.
  void step(Time t, const Increments& inc);
  const NavState& state() const { return state_; }
  NavState& mutable_state() { return state_; }
  /// Specific force in NED of the last interval (for the error model's f x phi term).
  const Vec3& specific_force_n_mps2() const { return f_n_; }
  /// Off integrates the raw increments as if rate and specific force were constant in the body
  /// frame over each interval: no rotation, coning or sculling term (the comparison test's
  /// baseline). On by default.
  void set_increment_corrections(bool on) { increment_corrections_ = on; }
  /// d g_n / d(dr) near the current position (for the error model's gravity term).
  const Mat3& gravity_jacobian_ned() const { return gravity_.jacobian_ned(); }
  /// Earth::latitude_terms of the current latitude. Kept: the error model asks for them after a
  /// step and the next step starts from the same latitude (unless a correction moved it).
  const LatitudeTerms& latitude_terms_now() { return latitude_terms_at(state_.position.lat_rad); }

 private:
  const LatitudeTerms& latitude_terms_at(double lat_rad);
  LatitudeTerms latitude_{};
  bool latitude_valid_ = false;
  NavState state_;
  IncrementCorrector corrector_;
  LocalGravity gravity_;
  bool increment_corrections_ = true;
  Vec3 f_n_ = Vec3::Zero();
};

}  // namespace nav
