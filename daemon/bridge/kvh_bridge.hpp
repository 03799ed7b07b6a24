// SPDX-License-Identifier: Apache-2.0
// KVH 1750/1775 sample (drivers/kvh) -> nav::ImuSample.
//
// Time: t and dt_s come from the lead's IMU sample clock (sequence counter and nominal rate
// fitted to the receive stamps), not from this bridge.
// Frame: the increments are rotated from the IMU case frame to body FRD with the configured
// mounting, dtheta_b = C_b_imu dtheta_imu, dv_b = C_b_imu dv_imu (daemon/bridge/mounting.hpp).
// An increment is a vector integral, so a constant rotation commutes with the integral.
// Gaps: a KVH sample's increments cover its own period, and so does dt_s. Lost samples show
// as a time t further on than dt_s; the core bridges that (nav/eskf.hpp), not this mapping.
#pragma once
#include "daemon/bridge/validity_time.hpp"
#include "daemon/config/options.hpp"
#include "drivers/kvh/kvh_types.hpp"
#include "nav/measurements.hpp"

namespace navd {

class KvhBridge {
 public:
  explicit KvhBridge(const SensorOptions& sensor);

  /// The sample at time t covering (t - dt_s, t]. Refuses invalid axes, non-finite or
  /// implausible increments (beyond the sensor config's rate and acceleration limits) and
  /// dt_s <= 0.
  BridgeResult<nav::ImuSample> map(const drivers::KvhSample& s, nav::Time t, double dt_s) const;

  const nav::Mat3& C_b_imu() const { return C_b_imu_; }

 private:
  nav::Mat3 C_b_imu_;
  double nominal_dt_s_;
  double max_rate_radps_;
  double max_accel_mps2_;
};

}  // namespace navd
