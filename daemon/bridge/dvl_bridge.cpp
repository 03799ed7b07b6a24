// SPDX-License-Identifier: Apache-2.0
#include "daemon/bridge/dvl_bridge.hpp"

#include <cmath>
#include <cstdint>
#include <limits>

#include "daemon/bridge/mounting.hpp"

namespace navd {

namespace dvl = drivers::dvl;

namespace {

bool positive_diagonal(const nav::Mat3& c) { return c(0, 0) > 0.0 && c(1, 1) > 0.0 && c(2, 2) > 0.0; }

}  // namespace

DvlBridge::DvlBridge(const SensorOptions& sensor)
    : C_b_s_(mounting_dcm(sensor.mounting_rpy_rad)), opt_(sensor.dvl), latency_s_(sensor.latency_s) {}

ValidityTime DvlBridge::wl_hint(const dvl::WlVelocity& v) const {
  ValidityTime w = rx_minus_latency(v.t_rx_ns, latency_s_);
  if (v.time_of_validity_us && v.time_of_transmission_us) {
    // Unsigned stamps: compare before subtracting.
    const std::uint64_t tov = *v.time_of_validity_us, tot = *v.time_of_transmission_us;
    if (tot >= tov && static_cast<double>(tot - tov) * 1e-6 <= kMaxDvlSensorLatencyS) {
      w.source = ValidityTime::Source::rx_minus_sensor_latency;
      w.latency_ns = static_cast<std::int64_t>(tot - tov) * 1000 + std::llround(opt_.transport_latency_s * 1e9);
    }
  }
  // Unix us beyond int64 ns (year 2262) cannot be a real clock.
  constexpr std::uint64_t kMaxUnixUs = static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max() / 1000);
  if (v.time_of_validity_us && *v.time_of_validity_us <= kMaxUnixUs && opt_.tov_policy != DvlOptions::TovPolicy::never) {
    w.source = ValidityTime::Source::utc_unix;
    w.utc_ns = static_cast<std::int64_t>(*v.time_of_validity_us) * 1000;
    w.max_utc_disagreement_ns = opt_.tov_policy == DvlOptions::TovPolicy::always
                                    ? -1
                                    : std::llround(opt_.clock_agreement_s * 1e9);
  }
  return w;
}

BridgeResult<Bridged<nav::DvlVelocity>> DvlBridge::map(const dvl::WlVelocity& v) const {
  using R = BridgeResult<Bridged<nav::DvlVelocity>>;
  const nav::Vec3 v_s(v.velocity_mps[0], v.velocity_mps[1], v.velocity_mps[2]);
  nav::DvlVelocity m;
  m.valid = v.velocity_valid;
  if (m.valid) {
    if (!v_s.allFinite()) return R::refused(BridgeReject::non_finite);
    if (v_s.norm() > dvl::kMaxDvlSpeedMps) return R::refused(BridgeReject::implausible_value);
  }
  // An invalid report's numbers are placeholders: keep them only when they are finite.
  m.v_d_mps = v_s.allFinite() ? nav::Vec3(C_b_s_ * v_s) : nav::Vec3::Zero();
  if (v.altitude_m) {
    if (!std::isfinite(*v.altitude_m)) return R::refused(BridgeReject::non_finite);
    m.altitude_m = *v.altitude_m;
    if (*v.altitude_m < opt_.min_altitude_m) m.valid = false;
  }
  if (m.valid && v.has_covariance && opt_.use_covariance) {
    const nav::Mat3 cov_s = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(v.covariance_m2ps2.data());
    if (!cov_s.allFinite()) return R::refused(BridgeReject::non_finite);
    if (positive_diagonal(cov_s)) {
      // Symmetrised: the sensor prints each element independently rounded.
      const nav::Mat3 sym = 0.5 * (cov_s + cov_s.transpose());
      m.cov_d = C_b_s_ * sym * C_b_s_.transpose();
      m.has_covariance = true;
    }
  }
  return R::ok({m, wl_hint(v)});
}

BridgeResult<Bridged<nav::DvlVelocity>> DvlBridge::map(const dvl::Pd6Velocity& v) const {
  using R = BridgeResult<Bridged<nav::DvlVelocity>>;
  if (v.track == dvl::Pd6Track::water) return R::refused(BridgeReject::water_track);
  if (v.frame == dvl::Pd6Frame::earth) return R::refused(BridgeReject::earth_frame);
  const auto& c = v.velocity_mps;
  nav::DvlVelocity m;
  m.valid = v.valid && c[0] && c[1] && c[2];
  if (m.valid) {
    nav::Vec3 v_s;
    if (v.frame == dvl::Pd6Frame::instrument) {
      v_s = nav::Vec3(*c[1], *c[0], -*c[2]);  // (Y, X, -Z): beam 3 forward
    } else {
      const auto frd = dvl::ship_to_body_frd(v);
      if (!frd) return R::refused(BridgeReject::missing_field);
      v_s = nav::Vec3((*frd)[0], (*frd)[1], (*frd)[2]);
    }
    if (!v_s.allFinite()) return R::refused(BridgeReject::non_finite);
    if (v_s.norm() > dvl::kMaxDvlSpeedMps) return R::refused(BridgeReject::implausible_value);
    m.v_d_mps = C_b_s_ * v_s;
  }
  return R::ok({m, rx_minus_latency(v.t_rx_ns, latency_s_)});
}

}  // namespace navd
