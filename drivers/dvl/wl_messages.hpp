// SPDX-License-Identifier: Apache-2.0
// Typed messages of the Water Linked DVL-A50/A125 (TCP JSON and serial).
// Frame: the DVL body frame, or the vehicle frame when a mounting rotation
// offset is configured: x forward, y right, z down (Water Linked "axes"
// documentation). Velocities are of the DVL over the reflecting surface.
// Time stamps: t_rx_ns is our CLOCK_MONOTONIC receive time; the DVL's own
// time_of_validity/time_of_transmission are Unix microseconds on the DVL's
// clock, an arbitrary epoch until it is NTP-synced: keep them, do not trust
// them blindly (protocols.md).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string_view>
#include <variant>

#include "drivers/common/frame_result.hpp"
#include "drivers/common/rx_chunk.hpp"

namespace drivers::dvl {

/// Anything faster is a corrupted report (the A50 is rated to a few m/s).
inline constexpr double kMaxDvlSpeedMps = 10.0;
inline constexpr double kMaxAltitudeM = 1000.0;

enum class TrackingMode : std::uint8_t { unknown, bottom, water };

struct WlTransducer {
  std::int32_t id = -1;  ///< zero-based (mechanical number - 1)
  double velocity_mps = 0;
  double distance_m = -1;  ///< along the beam; -1 when no echo
  double rssi_dbm = 0;
  double nsd_dbm = 0;
  bool beam_valid = false;
};

struct WlVelocity {
  MonoTimeNs t_rx_ns = 0;
  std::array<double, 3> velocity_mps{};        ///< vx, vy, vz
  std::array<double, 9> covariance_m2ps2{};   ///< row-major 3x3; all 0 if not sent
  bool has_covariance = false;
  double fom_mps = 0;                          ///< figure of merit
  std::optional<double> altitude_m;            ///< absent when not sent or < 0
  bool velocity_valid = false;
  std::uint8_t status = 0;                     ///< bit 0: high temperature
  double time_since_last_ms = 0;
  std::optional<std::uint64_t> time_of_validity_us;
  std::optional<std::uint64_t> time_of_transmission_us;
  TrackingMode tracking_mode = TrackingMode::unknown;
  std::array<WlTransducer, 4> transducers{};
  std::uint8_t transducer_count = 0;
};

/// The DVL's own dead reckoning ("position_local", serial "wrp"): recognised
/// and deliberately not used for fusion (protocols.md).
struct WlPositionLocal {
  MonoTimeNs t_rx_ns = 0;
};

/// Reply to a command ("type":"response", serial wra/wrn/wr?/wr!).
struct WlResponse {
  MonoTimeNs t_rx_ns = 0;
  std::array<char, 32> response_to{};    ///< NUL-terminated, truncated
  bool success = false;
  std::array<char, 128> error_message{}; ///< NUL-terminated, truncated
  std::string_view response_to_view() const noexcept { return response_to.data(); }
  std::string_view error_message_view() const noexcept { return error_message.data(); }
};

/// Serial "wru": one transducer report.
struct WlTransducerReport {
  MonoTimeNs t_rx_ns = 0;
  WlTransducer transducer;
};

/// Serial "wrt" (older firmware, deprecated by Water Linked): the distance to
/// the bottom along each of the four beams, transducer 1..4 at index 0..3;
/// absent where the DVL sends -1 (no echo).
struct WlTransducerDistances {
  MonoTimeNs t_rx_ns = 0;
  std::array<std::optional<double>, 4> distance_m{};
};

using WlMessage =
    std::variant<std::monostate, WlVelocity, WlPositionLocal, WlResponse, WlTransducerReport, WlTransducerDistances>;

/// Plausibility of a velocity report (shared by JSON and serial): finite
/// values, |v| <= kMaxDvlSpeedMps; on a valid report fom >= 0, covariance
/// diagonal >= 0, altitude <= kMaxAltitudeM.
RejectReason check_wl_velocity(const WlVelocity& v) noexcept;

}  // namespace drivers::dvl
