// SPDX-License-Identifier: Apache-2.0
// Alignment phase machine used by the Navigator:
//   Coarse  - moored: inertial-frame gyrocompassing (InertialFrameAligner) over
//             AlignmentConfig::coarse_duration_s; under way (GNSS speed above
//             moving_speed_mps): in-motion alignment from GNSS velocity (MotionAligner).
//   Fine    - the Kalman filter runs from the coarse attitude; while moored it is aided by
//             zero-velocity and position-hold pseudo-measurements sized for the wave motion
//             (GNSS, when present, aids it through the normal updates).
//   Navigating - once the filter's heading sigma is below fine_attitude_sigma_rad and its
//             tilt sigmas below level_sigma_rad.
#pragma once
#include <memory>
#include <optional>

#include "nav/config.hpp"
#include "nav/inertial_alignment.hpp"
#include "nav/measurements.hpp"
#include "nav/motion_alignment.hpp"
#include "nav/solution.hpp"
#include "nav/strapdown.hpp"

namespace nav {

class EskfCore;

class Aligner {
 public:
  struct Result {
    NavState state;
    Vec3 sigma_position_ned_m;
    Vec3 sigma_velocity_ned_mps;
    Vec3 sigma_attitude_rad;
    /// The position is a GNSS fix's: it carries that fix's time-correlated error.
    bool position_from_gnss = false;
  };

  explicit Aligner(const NavigatorConfig& cfg);
  void start(Time t, const Geodetic& approximate_position);
  void stop();

  StepStatus add_imu(const ImuSample& s);
  void add_gnss_position(const GnssPosition& m);
  void add_gnss_velocity(const GnssVelocity& m);

  bool coarse_ready() const;
  Result coarse_result() const;

  /// During Fine: true when a moored pseudo-measurement is due at time t (1 Hz, only while not
  /// under way); the Navigator then applies zero-velocity and position-hold updates.
  bool pseudo_measurement_due(Time t);
  const Geodetic& mooring() const { return position_; }
  bool fine_done(const EskfCore& eskf) const;

 private:
  NavigatorConfig cfg_;
  Geodetic position_;
  std::unique_ptr<InertialFrameAligner> moored_;
  std::unique_ptr<MotionAligner> motion_;
  bool active_ = false;
  bool moving_ = false;
  bool have_gnss_position_ = false;
  GnssPosition last_gnss_;
  GnssVelocity last_gnss_velocity_;
  Time last_imu_;
  Time last_pseudo_;
};

}  // namespace nav
