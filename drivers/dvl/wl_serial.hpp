// SPDX-License-Identifier: Apache-2.0
// Water Linked DVL-A50/A125 serial protocol (serial protocol 2.6.x/2.7.x).
// Source: Water Linked "DVL A50/A125 serial protocol" documentation.
// 115200 8N1. Packets start with 'w', then direction ('r' from the DVL, 'c'
// to it), a command letter, ",options", "*xx" and end with LF, CR LF or a lone
// CR. Checksum: CRC-8 (poly 0x07, init 0, no reflection, no xorout; check
// 0xF4) over every byte before '*', two lower-case hex digits (we accept
// either case on input, always write lower case).
// Decoded: wrz (velocity), wrs (water-track velocity, no altitude field), wru
// (one transducer), wrp (dead reckoning: recognised, ignored), wra / wrn /
// wr? / wr! (ack / nak / malformed / bad checksum replies). Covariance is 9
// values separated by ';'. A missing checksum is rejected (the DVL always
// sends one).
// Older firmware (protocol 2.0.x, waterlinked/waterlinked.github.io
// docs/dvl/dvl-protocol.md, "Velocity report (wrx) [Deprecated]" and
// "Transducer report (wrt) [Deprecated]") sends instead:
//   wrx,time_ms,vx,vy,vz,fom,altitude,valid(y/n),status -> WlVelocity (no
//       covariance, no time of validity/transmission; altitude -1 = none);
//   wrt,dist_1,dist_2,dist_3,dist_4 -> WlTransducerDistances (-1 = none).
#pragma once

#include <span>
#include <string>

#include "drivers/common/line_parser.hpp"
#include "drivers/common/reject_counters.hpp"
#include "drivers/dvl/wl_messages.hpp"
#include "drivers/dvl/wl_json.hpp"

namespace drivers::dvl {

inline constexpr std::size_t kWlSerialMaxLine = 512;

/// Decodes one line (without line end).
RejectReason decode_wl_serial(std::string_view line, MonoTimeNs t_rx_ns, WlMessage& out) noexcept;

/// Packets start with 'w'; a lone CR also ends one. See
/// drivers/common/line_parser.hpp for step() / feed() / finish().
class WlSerialParser : public LineParser<kWlSerialMaxLine, WlMessage, decode_wl_serial> {
 public:
  WlSerialParser() noexcept : LineParser(LineOptions{"w", false, true}) {}
};

/// Appends "*xx\r\n" (CRC-8, lower case) to `body` (e.g. "wcx").
std::string wl_serial_frame(std::string_view body);
std::string encode_wl_serial_trigger_ping();                  ///< wcx
std::string encode_wl_serial_get_config();                    ///< wcc
std::string encode_wl_serial_set_config(const WlConfig& c);   ///< wcs,...
/// A wrz report as the DVL sends it (simulator, tests).
std::string encode_wl_serial_velocity(const WlVelocity& v);
/// The same report as older firmware's wrx (no covariance, no time stamps).
std::string encode_wl_serial_velocity_wrx(const WlVelocity& v);

}  // namespace drivers::dvl

// WlSerialParser's step()/finish() are compiled once, in wl_serial.cpp (see line_parser.hpp).
extern template class drivers::LineParser<drivers::dvl::kWlSerialMaxLine, drivers::dvl::WlMessage, drivers::dvl::decode_wl_serial>;
