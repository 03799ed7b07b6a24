// SPDX-License-Identifier: Apache-2.0
#include "drivers/tools/json_kvh.hpp"

#include <string>

namespace drivers::tools {
namespace {

struct Visitor {
  nlohmann::json operator()(const std::monostate&) const { return {{"type", "none"}}; }

  nlohmann::json operator()(const kvh::KvhSample& s) const {
    const auto& r = s.raw;
    nlohmann::json j{{"type", "imu"},
                     {"protocol", "kvh1750"},
                     {"format", std::string(1, "ABC"[static_cast<int>(r.format)])},
                     {"t_rx_ns", s.t_rx_ns},
                     {"seq", r.seq},
                     {"status", r.status},
                     {"gyro", s.dtheta_rad},
                     {"accel", s.dv_mps},
                     {"gyro_valid", s.gyro_valid},
                     {"accel_valid", s.accel_valid},
                     {"gyro_raw", r.gyro},
                     {"accel_raw", r.accel},
                     {"dt_nominal_s", s.dt_nominal_s},
                     {"lost_before", s.lost_before}};
    if (r.format == kvh::KvhFormat::B) j["timestamp_us"] = r.timestamp_us;
    if (s.has_temperature) j["temperature"] = s.temperature;
    if (s.mag_axis >= 0) {
      j["mag_axis"] = s.mag_axis;
      j["mag_gauss"] = s.mag_gauss;
    }
    return j;
  }

  nlohmann::json operator()(const kvh::KvhBitMessage& m) const {
    static constexpr char kHex[] = "0123456789abcdef";
    std::string hex;
    for (std::size_t i = 0; i < m.length; ++i) {
      hex += kHex[m.bytes[i] >> 4];
      hex += kHex[m.bytes[i] & 0xF];
    }
    return {{"type", "imu_bit"},
            {"protocol", "kvh1750"},
            {"t_rx_ns", m.t_rx_ns},
            {"kind", m.kind == kvh::KvhBitKind::aa ? "AA" : "AB"},
            {"length", m.length},
            {"bytes", hex}};
  }
};

}  // namespace

nlohmann::json kvh_to_json(const kvh::KvhMessage& m) { return std::visit(Visitor{}, m); }

}  // namespace drivers::tools
