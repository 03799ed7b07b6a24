// SPDX-License-Identifier: Apache-2.0
#include "daemon/bridge/kvh_bridge.hpp"

#include <cmath>

#include "daemon/bridge/mounting.hpp"

namespace navd {

KvhBridge::KvhBridge(const SensorOptions& sensor)
    : C_b_imu_(mounting_dcm(sensor.mounting_rpy_rad)),
      nominal_dt_s_(sensor.kvh.data_rate_hz > 0.0 ? 1.0 / sensor.kvh.data_rate_hz : 0.0),
      max_rate_radps_(sensor.kvh.max_rate_radps),
      max_accel_mps2_(sensor.kvh.max_accel_mps2) {}

BridgeResult<nav::ImuSample> KvhBridge::map(const drivers::KvhSample& s, nav::Time t, double dt_s) const {
  using R = BridgeResult<nav::ImuSample>;
  for (int i = 0; i < 3; ++i)
    if (!s.gyro_valid[static_cast<std::size_t>(i)] || !s.accel_valid[static_cast<std::size_t>(i)])
      return R::refused(BridgeReject::invalid_axis);
  if (!std::isfinite(dt_s) || dt_s <= 0.0) return R::refused(BridgeReject::bad_interval);

  const nav::Vec3 dtheta_imu(s.dtheta_rad[0], s.dtheta_rad[1], s.dtheta_rad[2]);
  const nav::Vec3 dv_imu(s.dv_mps[0], s.dv_mps[1], s.dv_mps[2]);
  if (!dtheta_imu.allFinite() || !dv_imu.allFinite()) return R::refused(BridgeReject::non_finite);

  // The increments span the sample's own period (the driver's, else the configured rate's).
  const double period_s = s.dt_nominal_s > 0.0 ? s.dt_nominal_s : nominal_dt_s_;
  if (!(period_s > 0.0)) return R::refused(BridgeReject::bad_interval);
  if (dtheta_imu.norm() > max_rate_radps_ * period_s || dv_imu.norm() > max_accel_mps2_ * period_s)
    return R::refused(BridgeReject::implausible_value);

  nav::ImuSample out;
  out.t = t;
  out.dt_s = dt_s;
  out.dtheta_b_rad = C_b_imu_ * dtheta_imu;
  out.dvel_b_mps = C_b_imu_ * dv_imu;
  return R::ok(out);
}

}  // namespace navd
