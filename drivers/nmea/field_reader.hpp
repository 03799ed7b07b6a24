// SPDX-License-Identifier: Apache-2.0
// FieldReader: reads the optional fields of one split sentence, one by one.
// A field that is empty is absent; a field that is malformed or out of range
// is absent too, and counted in FieldCounters under its Field and the reason.
// The decoders build their messages from it, so no optional field can cost a
// sentence (drivers/nmea/decode.hpp states which fields are essential).
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string_view>

#include "drivers/nmea/field_counters.hpp"
#include "drivers/nmea/fields.hpp"
#include "drivers/nmea/messages.hpp"
#include "drivers/nmea/sentence.hpp"

namespace drivers::nmea {

class FieldReader {
 public:
  FieldReader(const Sentence& s, FieldCounters& issues) noexcept : s_(s), issues_(issues) {}

  std::string_view text(std::size_t i) const noexcept { return s_.field(i); }

  /// Decimal number in [lo, hi].
  std::optional<double> decimal(std::size_t i, Field f, double lo, double hi) noexcept;
  /// Unsigned integer <= max.
  std::optional<std::uint32_t> uint(std::size_t i, Field f, std::uint32_t max) noexcept;
  /// Signed integer in [lo, hi].
  std::optional<std::int32_t> integer(std::size_t i, Field f, std::int32_t lo, std::int32_t hi) noexcept;
  /// One letter out of `allowed` (any letter when `allowed` is empty); '\0' when absent.
  char letter(std::size_t i, Field f, std::string_view allowed = {}) noexcept;
  /// Fields i..i+3: latitude, N/S, longitude, E/W; all four empty -> absent
  /// silently; anything unreadable or impossible (89 deg 60', 360 deg) ->
  /// absent and counted under Field::position.
  std::optional<LatLon> position(std::size_t i) noexcept;
  /// A value field followed by its E/W letter (RMC magnetic variation):
  /// east positive, magnitude in [0, max]; a value without a letter is malformed.
  std::optional<double> east_west(std::size_t value, std::size_t letter, Field f, double max) noexcept;
  /// "ddmmyy" (RMC date).
  std::optional<Date> date_ddmmyy(std::size_t i) noexcept;

  void count(Field f, FieldIssue why) noexcept { issues_.add(f, why); }

 private:
  const Sentence& s_;
  FieldCounters& issues_;
};

}  // namespace drivers::nmea
