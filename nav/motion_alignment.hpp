// SPDX-License-Identifier: Apache-2.0
// In-motion coarse alignment from GNSS velocity when the vehicle is already under way.
//
// Heading: the GNSS course over ground, averaged over the window as vector pairs {speed * body x
// axis in the window-start body frame bs, horizontal velocity in n}: the course of the mean
// velocity (averaging unit vectors instead would bias the course at second order by the
// correlation of the along- and cross-track wave orbital velocities), and yaw oscillation and
// gentle turns measured by the gyros do not bias it.
// Roll/pitch: levelling over the window in the inertially frozen start body frame bs (Groves 2013
// sec. 5.6 and ch. 14 on alignment; the velocity-matching idea of Titterton & Weston ch. 10;
// Silson 2011):
//   int_ts^te C_n_b f_b dt = v_n(te) - v_n(ts) - int g_n dt + int (2 w_ie_n + w_en_n) x v_n dt
// with C_n_b(t) = C_n(t)_n(ts) C_n_bs C_bs_b(t) and C_bs_b from the gyros, so the wave-induced
// roll/pitch and the accelerations cancel exactly (the GNSS velocity difference supplies the
// motion, including the wave orbital velocity at the two ends) instead of being averaged away.
// C_n_bs follows by TRIAD (Shuster & Oh 1981): primary pair {int C_bs_b f_b, the right-hand side},
// exact; secondary pair {body x, course}, which only fixes the rotation about the primary.
//
// Limits (stated, not hidden): the course is the direction of motion over ground; sideslip,
// leeway and current make it differ from the heading by degrees, so the heading sigma includes
// `course_to_heading_sigma_rad` (default 5 deg) and the Kalman filter must refine the heading
// (GNSS velocity + DVL, or turns). Level accuracy is limited by the accelerometer bias (b/g), by
// the GNSS velocity error at the two window ends (sqrt(2) sigma_v / (g T)), and at second order by
// the heading error (through the Earth-rate correction and a horizontal velocity change).
// The tangent-plane/first-order Earth-rate correction is good for windows up to a few minutes.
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

struct MotionAlignerOptions {
  double window_s = 30.0;                              ///< levelling window before a result
  double course_to_heading_sigma_rad = 5.0 * kDegToRad; ///< sideslip / leeway / current allowance
  double max_course_spread_rad = 30.0 * kDegToRad;     ///< a larger turn in the window restarts it
  double default_velocity_sigma_mps = 0.05;            ///< per horizontal axis, when not given
  /// Dominant period of the course fluctuation (wave orbital velocity, yaw-ing) assumed when the
  /// residual of the course average is turned into a sigma: scatter_rms * period / (pi T).
  double wave_period_s = 10.0;
  Vec3 gnss_lever_b_m = Vec3::Zero();                  ///< antenna phase centre in body FRD
};

class MotionAligner {
 public:
  struct Result {
    Time t;                   ///< time of the latest IMU sample (the attitude's time of validity)
    Mat3 C_n_b;               ///< attitude at t
    Vec3 sigma_attitude_rad;  ///< 1-sigma (north tilt, east tilt, heading)
    Vec3 v_n_mps;             ///< latest GNSS velocity of the antenna
    double window_s;          ///< length of the levelling window used
  };

  MotionAligner(const Geodetic& approximate_position, const AlignmentConfig& config,
                const ImuNoise& imu, const MotionAlignerOptions& options = MotionAlignerOptions{});

  void reset();
  /// Latitude/height for gravity, Earth rate and transport rate (e.g. from GNSS positions).
  void set_position(const Geodetic& p) { position_ = p; }

  /// One IMU sample; false (state untouched) for a sample that fails nav::check_imu_sample or a
  /// non-advancing time. A gap in the stream restarts the alignment.
  bool add(const ImuSample& s);
  /// GNSS velocity of the antenna at t_valid (which must lie within the last ~5 s of IMU data).
  /// sigma_h_mps <= 0 uses the options' default. has_vertical = false: v_n.z() is ignored.
  bool add_gnss_velocity(Time t_valid, const Vec3& v_n_mps, double sigma_h_mps = -1.0,
                         bool has_vertical = true);
  bool add_gnss_velocity(const GnssVelocity& v);

  /// The attitude once a window of at least options.window_s at speed is complete; nullopt before.
  std::optional<Result> result() const;

  /// Seconds covered by the current window (0 when none is open).
  double window_elapsed_s() const;
  std::uint64_t rejected() const { return rejected_; }
  std::uint64_t restarts() const { return restarts_; }

 private:
  struct Snapshot {
    Time t{};
    Quat q_a_b = Quat::Identity();  // a: the body frame at the start of integration (inertial)
    Vec3 v_a = Vec3::Zero();        // int_0^t C_a_b f_b
    Vec3 w_a = Vec3::Zero();        // int_0^t tau C_a_b f_b dtau (tau from the integration start)
    Vec3 rate_b = Vec3::Zero();     // latest angular rate (for the lever arm)
  };
  static constexpr std::size_t kRing = 512;

  const Snapshot* find(Time t) const;
  void open_window(const Snapshot& s, const Vec3& v_ant, double sigma);
  std::optional<Mat3> solve(const Vec3& f_bs, const Vec3& u_n, const Vec3& x_bs, const Vec3& s_n) const;
  /// 1-sigma of the result over a window of T (north tilt, east tilt, heading); w_nb_s, w_nb_e:
  /// the body rate with respect to n at the window's start and end.
  Vec3 sigma_attitude_rad(double T, const Vec3& g_n, const Vec3& w_in, const Vec3& w_nb_s, const Vec3& w_nb_e) const;

  Geodetic position_;
  AlignmentConfig config_;
  ImuNoise imu_;
  MotionAlignerOptions opt_;

  // IMU integration in the inertially frozen frame a
  bool started_ = false;
  Time t_a0_{};
  Snapshot cur_;
  IncrementCorrector corrector_;
  std::array<Snapshot, kRing> ring_{};
  std::size_t ring_head_ = 0, ring_size_ = 0;

  // the open window
  bool open_ = false;
  Snapshot start_, end_;
  Vec3 v_start_ = Vec3::Zero(), v_end_ = Vec3::Zero(), v_prev_ = Vec3::Zero();
  Time t_prev_gnss_{};
  bool vertical_ = true;
  Vec3 sum_x_a_ = Vec3::Zero();   // sum of speed * body x axis at the GNSS epochs, frame a
  Vec3 sum_v_n_ = Vec3::Zero();   // sum of horizontal velocities (the course of their mean)
  Vec3 sum_tv_n_ = Vec3::Zero();  // sum of (t_j - ts) * horizontal velocities
  Vec3 sum_u_n_ = Vec3::Zero();   // sum of course unit vectors (spread and scatter)
  Vec3 int_v_n_ = Vec3::Zero();   // int v_n dt (trapezoid over GNSS epochs)
  double sum_speed_ = 0.0;
  double max_sigma_ = 0.0;
  int epochs_ = 0;

  std::uint64_t rejected_ = 0, restarts_ = 0;
};

}  // namespace nav
