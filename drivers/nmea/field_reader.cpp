// SPDX-License-Identifier: Apache-2.0
#include "drivers/nmea/field_reader.hpp"

namespace drivers::nmea {

std::optional<double> FieldReader::decimal(std::size_t i, Field f, double lo, double hi) noexcept {
  const std::string_view t = s_.field(i);
  if (t.empty()) return std::nullopt;
  double v = 0;
  if (!parse_decimal(t, v)) { count(f, FieldIssue::malformed); return std::nullopt; }
  if (!(v >= lo && v <= hi)) { count(f, FieldIssue::out_of_range); return std::nullopt; }
  return v;
}

std::optional<std::uint32_t> FieldReader::uint(std::size_t i, Field f, std::uint32_t max) noexcept {
  const std::string_view t = s_.field(i);
  if (t.empty()) return std::nullopt;
  std::uint32_t v = 0;
  if (!parse_uint(t, v)) { count(f, FieldIssue::malformed); return std::nullopt; }
  if (v > max) { count(f, FieldIssue::out_of_range); return std::nullopt; }
  return v;
}

std::optional<std::int32_t> FieldReader::integer(std::size_t i, Field f, std::int32_t lo,
                                                 std::int32_t hi) noexcept {
  const std::string_view t = s_.field(i);
  if (t.empty()) return std::nullopt;
  std::int32_t v = 0;
  if (!parse_int(t, v)) { count(f, FieldIssue::malformed); return std::nullopt; }
  if (v < lo || v > hi) { count(f, FieldIssue::out_of_range); return std::nullopt; }
  return v;
}

char FieldReader::letter(std::size_t i, Field f, std::string_view allowed) noexcept {
  const std::string_view t = s_.field(i);
  if (t.empty()) return '\0';
  char c = '\0';
  if (!parse_char(t, c) || (!allowed.empty() && allowed.find(c) == std::string_view::npos)) {
    count(f, FieldIssue::malformed);
    return '\0';
  }
  return c;
}

std::optional<LatLon> FieldReader::position(std::size_t i) noexcept {
  if (s_.field(i).empty() && s_.field(i + 1).empty() && s_.field(i + 2).empty() && s_.field(i + 3).empty())
    return std::nullopt;
  LatLon p;
  const AngleParse a = parse_latitude(s_.field(i), s_.field(i + 1), p.lat_deg);
  const AngleParse b = parse_longitude(s_.field(i + 2), s_.field(i + 3), p.lon_deg);
  if (a == AngleParse::ok && b == AngleParse::ok) return p;
  count(Field::position,
        a == AngleParse::malformed || b == AngleParse::malformed ? FieldIssue::malformed : FieldIssue::out_of_range);
  return std::nullopt;
}

std::optional<double> FieldReader::east_west(std::size_t value, std::size_t letter, Field f,
                                             double max) noexcept {
  const std::optional<double> v = decimal(value, f, 0.0, max);
  if (!v) return std::nullopt;
  const std::string_view ew = s_.field(letter);
  if (ew == "E") return *v;
  if (ew == "W") return -*v;
  count(f, FieldIssue::malformed);
  return std::nullopt;
}

std::optional<Date> FieldReader::date_ddmmyy(std::size_t i) noexcept {
  const std::string_view t = s_.field(i);
  if (t.empty()) return std::nullopt;
  Date d;
  if (!parse_date_ddmmyy(t, d)) { count(Field::date, FieldIssue::malformed); return std::nullopt; }
  return d;
}

}  // namespace drivers::nmea
