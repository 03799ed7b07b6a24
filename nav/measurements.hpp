// SPDX-License-Identifier: Apache-2.0
// Inputs to the navigation core: IMU increments and aiding measurements, each with its own
// time of validity on the one nav::Time base. Units in names; frames: n = NED, b = body FRD,
// d = DVL instrument frame (x forward, y right, z down when perfectly mounted).
#pragma once
#include <limits>
#include "nav/earth.hpp"
#include "nav/rotation.hpp"
#include "nav/time.hpp"

namespace nav {

/// One IMU sample: increments over (t - dt_s, t], body FRD, as FOG IMUs deliver them.
struct ImuSample {
  Time t;
  double dt_s = 0.01;
  Vec3 dtheta_b_rad = Vec3::Zero();  ///< integral of angular rate w_ib_b
  Vec3 dvel_b_mps = Vec3::Zero();    ///< integral of specific force f_b
};

/// Loosely coupled GNSS position of the antenna.
struct GnssPosition {
  Time t_valid;
  Geodetic antenna;                        ///< WGS84, ellipsoidal height
  Vec3 sigma_ned_m = Vec3(10.0, 10.0, 15.0);  ///< from GST or config
  int fix_quality = 1;                     ///< NMEA GGA quality (0 = invalid)
  int satellites = -1;                     ///< -1 = unknown
  double hdop = -1.0;                      ///< -1 = unknown
  /// Geoid above the ellipsoid at the fix (the receiver's GGA field 11, or the configured value
  /// when it gave none), m; NaN = unknown. Kept with the fix for the MSL altitude navd sends.
  double geoid_separation_m = std::numeric_limits<double>::quiet_NaN();
};

/// GNSS Doppler velocity of the antenna, NED. Horizontal-only when has_vertical is false
/// (RMC/VTG speed and course).
struct GnssVelocity {
  Time t_valid;
  Vec3 v_n_mps = Vec3::Zero();
  Vec3 sigma_ned_mps = Vec3(0.05, 0.05, 0.1);
  bool has_vertical = true;
};

/// Dual-antenna heading (HDT) of the baseline, which points along body +x after mounting offset.
struct GnssHeading {
  Time t_valid;
  double heading_rad = 0.0;
  double sigma_rad = 0.01;
};

/// DVL bottom-track velocity in the DVL frame (vehicle over ground).
struct DvlVelocity {
  Time t_valid;
  Vec3 v_d_mps = Vec3::Zero();
  bool valid = true;            ///< bottom lock
  bool has_covariance = false;  ///< use cov_d instead of the spec-based R
  Mat3 cov_d = Mat3::Zero();    ///< (m/s)^2
  double altitude_m = -1.0;     ///< -1 = unknown
};

/// Pressure depth of the depth sensor (positive down, below the sea surface).
struct Depth {
  Time t_valid;
  double depth_m = 0.0;
  double sigma_m = 0.05;
};

}  // namespace nav
