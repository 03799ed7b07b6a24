// SPDX-License-Identifier: Apache-2.0
// NMEA 0183 output encoder (navd -> other equipment, and the simulator).
// Sentences: GGA, RMC, VTG, HDT, ZDA, GST and $PASHR, from the same typed
// structs the parser produces. The talker comes from each message's `talker`
// (default "IN", integrated navigation; configurable per sentence). Rules:
//   - at most 82 characters including '$' and CR LF (NMEA 0183 sec. 5.3);
//     a sentence that would exceed it is refused (bad_length), never cut;
//   - latitude ddmm.mmmmm / longitude dddmm.mmmmm (kLatLonDecimals), rounded
//     once in integer units of the last minute digit, so 59.9999999 deg prints
//     5959.99999... or 6000.00000, never "5960.00000";
//   - hemisphere letters N/S, E/W from the sign; -0 -> N/E;
//   - an empty optional -> an empty field;
//   - courses/headings that round up to 360 print as 0;
//   - time hhmmss.ss rounded to 10 ms, carrying into the date (RMC, ZDA);
//   - checksum as two uppercase hex digits.
// Values out of range (NaN, inf, lat 91) are refused with implausible_value.
// No allocation: output goes to a fixed buffer (fmt::format_to_n).
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

#include "drivers/common/frame_result.hpp"
#include "drivers/nmea/messages.hpp"
#include "drivers/nmea/sentence.hpp"

namespace drivers::nmea {

inline constexpr int kLatLonDecimals = 5;  ///< minutes decimals (~1.9 cm)

struct Encoded {
  std::array<char, kMaxOutputLength> buf{};
  std::size_t size = 0;
  RejectReason error = RejectReason::none;
  bool ok() const noexcept { return error == RejectReason::none; }
  /// The sentence including CR LF (empty when !ok()).
  std::string_view text() const noexcept { return {buf.data(), size}; }
};

Encoded encode(const Gga& m) noexcept;
Encoded encode(const Rmc& m) noexcept;
Encoded encode(const Vtg& m) noexcept;
Encoded encode(const Hdt& m) noexcept;
Encoded encode(const Zda& m) noexcept;
Encoded encode(const Gst& m) noexcept;
Encoded encode(const Pashr& m) noexcept;

/// Formats |deg| as [d]ddmm.mmmmm with `deg_digits` degree digits (2 lat, 3
/// lon) into out; returns chars written (0 if out is too small). Exposed for
/// tests.
std::size_t format_angle_ddmm(double abs_deg, int deg_digits, char* out, std::size_t cap) noexcept;

}  // namespace drivers::nmea
