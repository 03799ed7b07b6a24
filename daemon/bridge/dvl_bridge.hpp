// SPDX-License-Identifier: Apache-2.0
// DVL velocity reports (drivers/dvl) -> nav::DvlVelocity, in the DVL frame d the navigator
// calibrates: x forward, y right (starboard), z down for a perfectly mounted DVL.
//
// Nominal mounting: the configured mounting_rpy_rad (C_b_s, daemon/bridge/mounting.hpp) is
// applied here, v_d = C_b_s v_s and cov_d = C_b_s cov_s C_b_s^T, so a DVL installed e.g. at 45 deg
// yaw reaches the navigator nominally aligned; the navigator's calibration (alpha, beta, gamma,
// k) then estimates only the small residual. Zero mounting = the sensor's own axes.
//
// Water Linked (JSON "velocity" and serial "wrz", the same WlVelocity): axes x forward, y right,
// z down (Water Linked "axes" documentation), the vehicle over the bottom: v_s = (vx, vy, vz).
//   valid = velocity_valid and altitude >= min_altitude_m when the altitude is known.
//   Covariance is used (has_covariance) when sent, use_covariance, the report is valid and the
//   diagonal is positive (a zero covariance would be an infinite weight).
//   Time hint, in this order:
//     time_of_validity present and tov_policy always: utc_unix (tov us -> ns), trusted;
//       tov_policy auto_detect: utc_unix with max_utc_disagreement = clock_agreement_s, so the
//       channel falls back to the rx-based estimate when the DVL clock is not synced to ours;
//     rx-based estimate (also the fallback above): with both time_of_validity and
//       time_of_transmission, rx_minus_sensor_latency, latency = (tot - tov) + transport_latency_s
//       (the DVL clock's offset cancels in the difference; plausible only within 0..1.5 s);
//       otherwise rx_minus_latency with the configured latency_s.
// Teledyne PD6 (:BI instrument, :BS ship; drivers/dvl/pd6.hpp frame notes), vehicle over the
// bottom (no negation):
//   :BI  instrument X (beam 1 -> beam 2), Y (beam 4 -> beam 3), Z (up, away from the bottom).
//        With the RDI standard orientation, beam 3 toward the bow, X points to starboard and
//        Y forward, so v_s = (Y, X, -Z) (a proper rotation: det = +1). Other orientations are
//        the mounting's job: beam 3 turned 45 deg clockwise (toward starboard) from the bow
//        is mounting yaw = +45 deg.
//   :BS  ship transverse (port -> starboard), longitudinal (aft -> forward), normal (up), already
//        rotated by the DVL's own heading alignment: v_s = (longitudinal, transverse, -normal)
//        (drivers::dvl::ship_to_body_frd).
//   Status V or any component invalid (-32768): valid = false. Water track (:WI/:WS) is not
//   velocity over ground: water_track. :BE (earth frame, the DVL's own compass): earth_frame.
//   Time hint rx_minus_latency (PD6 has no time of validity).
#pragma once
#include "daemon/bridge/validity_time.hpp"
#include "daemon/config/options.hpp"
#include "drivers/dvl/pd6.hpp"
#include "drivers/dvl/wl_messages.hpp"
#include "nav/measurements.hpp"

namespace navd {

/// Longest DVL-reported latency (tot - tov) believed; longer means the two stamps are not what
/// they claim to be.
inline constexpr double kMaxDvlSensorLatencyS = 1.5;

class DvlBridge {
 public:
  explicit DvlBridge(const SensorOptions& sensor);

  BridgeResult<Bridged<nav::DvlVelocity>> map(const drivers::dvl::WlVelocity& v) const;
  BridgeResult<Bridged<nav::DvlVelocity>> map(const drivers::dvl::Pd6Velocity& v) const;

 private:
  ValidityTime wl_hint(const drivers::dvl::WlVelocity& v) const;

  nav::Mat3 C_b_s_;
  DvlOptions opt_;
  double latency_s_;
};

}  // namespace navd
