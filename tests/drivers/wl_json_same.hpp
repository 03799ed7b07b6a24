// SPDX-License-Identifier: Apache-2.0
// Whether the Water Linked JSON decoders gave the same answer: the reason and the message,
// every field bit for bit (a double that differs in its last bit, or -0 against 0, is a
// difference).
#pragma once
#include <cstring>
#include <string_view>

#include "drivers/dvl/wl_json.hpp"

namespace wl_test {

inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

inline bool same(const drivers::dvl::WlVelocity& a, const drivers::dvl::WlVelocity& b) {
  for (std::size_t i = 0; i < 3; ++i)
    if (!same_bits(a.velocity_mps[i], b.velocity_mps[i])) return false;
  for (std::size_t i = 0; i < 9; ++i)
    if (!same_bits(a.covariance_m2ps2[i], b.covariance_m2ps2[i])) return false;
  if (a.altitude_m.has_value() != b.altitude_m.has_value() || (a.altitude_m && !same_bits(*a.altitude_m, *b.altitude_m)))
    return false;
  if (a.transducer_count != b.transducer_count) return false;
  for (std::size_t i = 0; i < a.transducer_count; ++i) {
    const auto& x = a.transducers[i];
    const auto& y = b.transducers[i];
    if (x.id != y.id || !same_bits(x.velocity_mps, y.velocity_mps) || !same_bits(x.distance_m, y.distance_m) ||
        !same_bits(x.rssi_dbm, y.rssi_dbm) || !same_bits(x.nsd_dbm, y.nsd_dbm) || x.beam_valid != y.beam_valid)
      return false;
  }
  return a.t_rx_ns == b.t_rx_ns && a.has_covariance == b.has_covariance && same_bits(a.fom_mps, b.fom_mps) &&
         a.velocity_valid == b.velocity_valid && a.status == b.status &&
         same_bits(a.time_since_last_ms, b.time_since_last_ms) && a.time_of_validity_us == b.time_of_validity_us &&
         a.time_of_transmission_us == b.time_of_transmission_us && a.tracking_mode == b.tracking_mode;
}

/// decode_wl_json (scanner first) and decode_wl_json_general (nlohmann alone) agree on `line`.
inline bool decoders_agree(std::string_view line) {
  drivers::dvl::WlMessage a, b;
  const auto ra = drivers::dvl::decode_wl_json(line, 7, a);
  const auto rb = drivers::dvl::decode_wl_json_general(line, 7, b);
  if (ra != rb || a.index() != b.index()) return false;
  if (const auto* va = std::get_if<drivers::dvl::WlVelocity>(&a)) return same(*va, std::get<drivers::dvl::WlVelocity>(b));
  if (const auto* xa = std::get_if<drivers::dvl::WlResponse>(&a)) {
    const auto& xb = std::get<drivers::dvl::WlResponse>(b);
    return xa->response_to_view() == xb.response_to_view() && xa->success == xb.success &&
           xa->error_message_view() == xb.error_message_view();
  }
  return true;
}

}  // namespace wl_test
