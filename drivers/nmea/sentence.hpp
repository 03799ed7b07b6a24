// SPDX-License-Identifier: Apache-2.0
// NMEA 0183 sentence splitter and checksum check, shared by the GNSS input
// parser, the depth sensors ($PRVAT, DBT/DPT), and the output encoder.
//
// Protocol (NMEA 0183 v4.11 sec. 5.3; facts in shared/docs/protocols.md):
//   '$' (or '!' for encapsulated sentences) · address (2-char talker + 3-char
//   sentence formatter; proprietary sentences are 'P' + maker + type, e.g.
//   "PASHR") · ',' fields · '*' · two hex digits = XOR of every character
//   between the start character and '*' (both excluded) · CR LF.
// Quirks handled:
//   - Receivers exceed the 82-character limit (Trimble with 8 decimals of
//     minutes, SkyTraq $PSTI at 100): lines up to kMaxSentenceLength accepted.
//   - Hex digits of the checksum are accepted in either case on input; the
//     encoder always writes uppercase.
//   - Missing checksum: NMEA 0183 made the checksum mandatory for every
//     sentence (v2.0+), and a navigation input must not accept unprotected
//     data silently, so the default policy REJECTS it (reason
//     missing_checksum). ChecksumPolicy::allow_missing exists for old sensors
//     that send none; then `had_checksum` is false on the sentence.
//   - Only printable ASCII (0x20..0x7E) is allowed in a sentence.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "drivers/common/frame_result.hpp"

namespace drivers::nmea {

inline constexpr std::size_t kMaxSentenceLength = 160;  ///< input limit, w/o CR LF
inline constexpr std::size_t kMaxOutputLength = 82;     ///< incl. '$' and CR LF
inline constexpr std::size_t kMaxFields = 40;

enum class ChecksumPolicy : std::uint8_t { require, allow_missing };

/// XOR of every character in `body` (the text between '$' and '*').
constexpr std::uint8_t checksum(std::string_view body) noexcept {
  std::uint8_t x = 0;
  for (char c : body) x ^= static_cast<std::uint8_t>(c);
  return x;
}

/// One split sentence. Every view points into the caller's line buffer.
struct Sentence {
  std::string_view raw;        ///< the whole sentence, '$' up to checksum, no CR LF
  std::string_view talker;     ///< "GP", "IN", ... ; "P" for proprietary
  std::string_view formatter;  ///< "GGA", ... ; for proprietary the whole address ("PASHR")
  std::array<std::string_view, kMaxFields> fields{};  ///< fields after the address
  std::size_t field_count = 0;
  bool had_checksum = false;
  bool too_many_fields = false;  ///< more than kMaxFields (the rest are dropped)

  /// Field i (0 = first after the address); empty view if absent.
  std::string_view field(std::size_t i) const noexcept {
    return i < field_count ? fields[i] : std::string_view{};
  }
};

/// Splits and checks one line (without CR LF). Returns RejectReason::none on
/// success, else why the line is not a valid sentence (bad_checksum,
/// missing_checksum, malformed, bad_length).
RejectReason split_sentence(std::string_view line, ChecksumPolicy policy, Sentence& out) noexcept;

}  // namespace drivers::nmea
