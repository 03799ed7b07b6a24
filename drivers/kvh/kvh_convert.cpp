// SPDX-License-Identifier: Apache-2.0
#include "drivers/kvh/kvh_convert.hpp"

#include <cmath>

#include "drivers/common/angle_units.hpp"

namespace drivers::kvh {
namespace {

double angle_scale(const KvhConfig& cfg) { return cfg.angle_unit == KvhAngleUnit::deg ? kDegToRad : 1.0; }
double nominal_dt(const KvhConfig& cfg) { return cfg.data_rate_hz > 0.0 ? 1.0 / cfg.data_rate_hz : 0.0; }

// Wire value -> increment over one nominal sample.
double gyro_increment(float v, const KvhConfig& cfg) {
  const double a = static_cast<double>(v) * angle_scale(cfg);
  return cfg.gyro_mode == KvhGyroMode::rate ? a * nominal_dt(cfg) : a;
}
double accel_increment(float v, const KvhConfig& cfg) {
  return cfg.accel_mode == KvhAccelMode::g ? static_cast<double>(v) * kStandardGravity_mps2 * nominal_dt(cfg)
                                           : static_cast<double>(v);
}

bool plausible(double increment, double dt_s, double max_rate) {
  if (!std::isfinite(increment)) return false;
  return dt_s <= 0.0 || std::fabs(increment) <= max_rate * dt_s;
}

}  // namespace

const char* kvh_config_error(const KvhConfig& cfg) noexcept {
  if (!(cfg.data_rate_hz > 0.0 && cfg.data_rate_hz <= 10000.0)) return "data_rate_hz must be in (0, 10000]";
  if (!(cfg.max_rate_radps > 0.0)) return "max_rate_radps must be > 0";
  if (!(cfg.max_accel_mps2 > 0.0)) return "max_accel_mps2 must be > 0";
  return nullptr;
}

RejectReason kvh_to_si(const KvhRawFrame& raw, const KvhConfig& cfg, KvhSample& out) noexcept {
  if (raw.seq > 127) return RejectReason::malformed;
  const double dt = nominal_dt(cfg);
  out.raw = raw;
  out.dt_nominal_s = dt;
  for (int i = 0; i < 3; ++i) {
    out.gyro_valid[i] = (raw.status >> i) & 1u;
    out.accel_valid[i] = (raw.status >> (4 + i)) & 1u;
    out.dtheta_rad[i] = out.gyro_valid[i] ? gyro_increment(raw.gyro[i], cfg) : 0.0;
    out.dv_mps[i] = out.accel_valid[i] ? accel_increment(raw.accel[i], cfg) : 0.0;
    if (out.gyro_valid[i] && !plausible(out.dtheta_rad[i], dt, cfg.max_rate_radps)) return RejectReason::implausible_value;
    if (out.accel_valid[i] && !plausible(out.dv_mps[i], dt, cfg.max_accel_mps2)) return RejectReason::implausible_value;
  }
  out.has_temperature = false;
  out.mag_axis = -1;
  if (raw.format != KvhFormat::C) {
    out.has_temperature = true;
    out.temperature = raw.temperature;
  } else if (std::isfinite(raw.aux)) {  // a NaN aux field only loses the aux value
    const int slot = raw.seq % 4;
    if (slot == 0) {
      out.has_temperature = true;
      out.temperature = raw.aux;
    } else {
      out.mag_axis = slot - 1;
      out.mag_gauss = raw.aux;
    }
  }
  return RejectReason::none;
}

KvhRawFrame kvh_from_si(const std::array<double, 3>& dtheta_rad, const std::array<double, 3>& dv_mps,
                        const KvhConfig& cfg) noexcept {
  KvhRawFrame r;
  r.format = cfg.format;
  const double dt = nominal_dt(cfg);
  for (int i = 0; i < 3; ++i) {
    double g = dtheta_rad[i] / angle_scale(cfg);
    if (cfg.gyro_mode == KvhGyroMode::rate && dt > 0.0) g /= dt;
    double a = dv_mps[i];
    if (cfg.accel_mode == KvhAccelMode::g && dt > 0.0) a /= kStandardGravity_mps2 * dt;
    r.gyro[i] = static_cast<float>(g);
    r.accel[i] = static_cast<float>(a);
  }
  return r;
}

}  // namespace drivers::kvh
