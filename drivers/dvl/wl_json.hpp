// SPDX-License-Identifier: Apache-2.0
// Water Linked DVL-A50/A125 TCP JSON protocol (json_v3.1 / json_v3.2).
// Source: Water Linked "DVL A50/A125 TCP JSON API" documentation (TCP server
// on port 16171; one JSON object per line, newline-delimited).
// Quirks:
//   - reports are "velocity" (also "velocity_water" in water tracking),
//     "position_local" (the DVL's own dead reckoning: recognised, ignored),
//     and "response" (command replies);
//   - velocity_valid=false reports still carry numbers (altitude -1 etc.):
//     they are passed on with valid=false; altitude < 0 becomes "absent";
//   - implausible values (|v| > kMaxDvlSpeedMps on a valid report, negative
//     covariance diagonal, fom < 0) are rejected with implausible_value.
// Velocity reports are decoded by a fixed-key scanner over the bytes (wl_json_scan.hpp) that
// does not allocate; other reports, and any line the scanner does not take (escapes, non-ASCII,
// numbers out of 64-bit range, malformed), go through nlohmann-json's SAX interface (no DOM),
// whose lexer may allocate its token buffer. Both feed the same collector.
#pragma once

#include <span>
#include <string>

#include "drivers/common/line_parser.hpp"
#include "drivers/common/reject_counters.hpp"
#include "drivers/dvl/wl_messages.hpp"

namespace drivers::dvl {

inline constexpr std::size_t kWlMaxLine = 4096;

/// Decodes one JSON line. Returns none, malformed, implausible_value or
/// unknown_sentence (a well-formed object of another "type").
RejectReason decode_wl_json(std::string_view line, MonoTimeNs t_rx_ns, WlMessage& out) noexcept;
/// The same with nlohmann-json alone: the reference the scanner's answers are tested against.
RejectReason decode_wl_json_general(std::string_view line, MonoTimeNs t_rx_ns, WlMessage& out) noexcept;

/// One JSON object per line, starting with '{'. step() / feed(chunk,
/// on_message(const WlMessage&, line)) / finish() / message() / counters():
/// see drivers/common/line_parser.hpp.
class WlJsonParser : public LineParser<kWlMaxLine, WlMessage, decode_wl_json> {
 public:
  WlJsonParser() noexcept : LineParser(LineOptions{"{", false, false}) {}
};

// ---- command encoders (each returns one line, '\n'-terminated) -----------

struct WlConfig {  ///< set_config parameters; only the set ones are sent
  std::optional<double> speed_of_sound_mps;
  std::optional<double> mounting_rotation_offset_deg;
  std::optional<bool> acoustic_enabled;
  std::optional<bool> dark_mode_enabled;
  std::optional<std::string> range_mode;  ///< "auto", "wt", or a range spec
  std::optional<bool> periodic_cycling_enabled;
};

std::string encode_wl_get_config();
std::string encode_wl_set_config(const WlConfig& c);
std::string encode_wl_trigger_ping();
std::string encode_wl_reset_dead_reckoning();
std::string encode_wl_calibrate_gyro();

/// A "velocity" report as the DVL sends it (simulator, tests).
std::string encode_wl_velocity(const WlVelocity& v);

}  // namespace drivers::dvl

// WlJsonParser's step()/finish() are compiled once, in wl_json.cpp (see line_parser.hpp).
extern template class drivers::LineParser<drivers::dvl::kWlMaxLine, drivers::dvl::WlMessage, drivers::dvl::decode_wl_json>;
