// SPDX-License-Identifier: Apache-2.0
// Exact text-to-number conversions for NMEA fields (no locale, no allocation,
// no strtod). Every function returns false on malformed text; an empty field
// is reported separately by the caller (absent value, not an error).
//
// Latitude/longitude are parsed as decimal text: the degrees and the minutes'
// digits become integers, and the angle is formed by ONE division of two
// exactly representable integers, deg = (D*60*10^k + M) / (60*10^k), which
// IEEE-754 rounds correctly: the double nearest to the exact value the
// receiver sent (no accumulated float error from "minutes / 60 + degrees").
#pragma once

#include <cstdint>
#include <string_view>

namespace drivers::nmea {

/// Nanoseconds since 00:00:00 UTC of the sentence's day.
struct TimeOfDay {
  std::int64_t ns = 0;
  int hour() const noexcept { return static_cast<int>(ns / 3'600'000'000'000LL); }
  int minute() const noexcept { return static_cast<int>(ns / 60'000'000'000LL % 60); }
  double second() const noexcept { return static_cast<double>(ns % 60'000'000'000LL) * 1e-9; }
  friend bool operator==(const TimeOfDay&, const TimeOfDay&) = default;
};

struct Date {
  int year = 0;  ///< four digits
  int month = 0;
  int day = 0;
  friend bool operator==(const Date&, const Date&) = default;
};

/// Unsigned decimal integer, digits only (at most 9 digits).
bool parse_uint(std::string_view s, std::uint32_t& out) noexcept;
/// Optional sign + digits (at most 9).
bool parse_int(std::string_view s, std::int32_t& out) noexcept;
/// Plain decimal number: [+-]digits[.digits] or [+-].digits; no exponent,
/// no "inf"/"nan". Correctly rounded (std::from_chars).
bool parse_decimal(std::string_view s, double& out) noexcept;
/// "hhmmss[.s...]" (up to 9 fraction digits); hh<24, mm<60, ss<=60 (leap).
bool parse_time_of_day(std::string_view s, TimeOfDay& out) noexcept;
/// "ddmmyy" (RMC). Two-digit years: 80..99 -> 19yy, 00..79 -> 20yy.
bool parse_date_ddmmyy(std::string_view s, Date& out) noexcept;
/// Calendar check (Gregorian, leap years).
bool valid_date(const Date& d) noexcept;

enum class AngleParse : std::uint8_t { ok, malformed, out_of_range };

/// "ddmm.mmmm" + "N"/"S" -> degrees north (south negative).
AngleParse parse_latitude(std::string_view value, std::string_view hemi, double& deg) noexcept;
/// "dddmm.mmmm" + "E"/"W" -> degrees east (west negative).
AngleParse parse_longitude(std::string_view value, std::string_view hemi, double& deg) noexcept;

/// Single character field ("A", "T", ...); false unless exactly one char.
bool parse_char(std::string_view s, char& out) noexcept;

}  // namespace drivers::nmea
