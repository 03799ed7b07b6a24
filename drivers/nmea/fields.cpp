// SPDX-License-Identifier: Apache-2.0
#include "drivers/nmea/fields.hpp"

#include <charconv>
#include <cmath>

namespace drivers::nmea {
namespace {

bool all_digits(std::string_view s) noexcept {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

std::uint64_t digits_value(std::string_view s) noexcept {
  std::uint64_t v = 0;
  for (char c : s) v = v * 10 + static_cast<std::uint64_t>(c - '0');
  return v;
}

constexpr std::uint64_t kPow10[] = {1ULL, 10ULL, 100ULL, 1000ULL, 10000ULL, 100000ULL,
                                    1000000ULL, 10000000ULL, 100000000ULL, 1000000000ULL,
                                    10000000000ULL, 100000000000ULL, 1000000000000ULL};

AngleParse parse_angle(std::string_view v, std::string_view hemi, char pos, char neg,
                       std::uint64_t max_deg, double& out) noexcept {
  if (hemi.size() != 1 || (hemi[0] != pos && hemi[0] != neg)) return AngleParse::malformed;
  const std::size_t dot = v.find('.');
  const std::string_view ip = v.substr(0, dot);
  const std::string_view fp = dot == std::string_view::npos ? std::string_view{} : v.substr(dot + 1);
  if (ip.size() < 3 || ip.size() > 5 || !all_digits(ip)) return AngleParse::malformed;
  if (dot != std::string_view::npos && !fp.empty() && !all_digits(fp)) return AngleParse::malformed;
  if (fp.size() > 12) return AngleParse::malformed;
  const std::uint64_t whole = digits_value(ip);
  const std::uint64_t deg = whole / 100;
  const std::uint64_t min_int = whole % 100;
  const std::uint64_t frac = fp.empty() ? 0 : digits_value(fp);
  const std::uint64_t scale = kPow10[fp.size()];
  if (min_int >= 60) return AngleParse::out_of_range;
  if (deg > max_deg || (deg == max_deg && (min_int != 0 || frac != 0))) return AngleParse::out_of_range;
  // Exact rational value num/den; one correctly rounded division when both
  // fit in 53 bits (always for <= 10 fraction digits), else long double.
  const std::uint64_t den = 60 * scale;
  const std::uint64_t num = deg * den + min_int * scale + frac;
  double d;
  if (num < (1ULL << 53) && den < (1ULL << 53))
    d = static_cast<double>(num) / static_cast<double>(den);
  else
    d = static_cast<double>(static_cast<long double>(num) / static_cast<long double>(den));
  out = hemi[0] == neg ? -d : d;
  return AngleParse::ok;
}

}  // namespace

bool parse_uint(std::string_view s, std::uint32_t& out) noexcept {
  if (s.size() > 9 || !all_digits(s)) return false;
  out = static_cast<std::uint32_t>(digits_value(s));
  return true;
}

bool parse_int(std::string_view s, std::int32_t& out) noexcept {
  bool neg = false;
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) { neg = s[0] == '-'; s.remove_prefix(1); }
  std::uint32_t u = 0;
  if (!parse_uint(s, u)) return false;
  out = neg ? -static_cast<std::int32_t>(u) : static_cast<std::int32_t>(u);
  return true;
}

bool parse_decimal(std::string_view s, double& out) noexcept {
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  const std::string_view body = (!s.empty() && s[0] == '-') ? s.substr(1) : s;
  bool digit = false, dot = false;
  for (char c : body) {
    if (c >= '0' && c <= '9') digit = true;
    else if (c == '.' && !dot) dot = true;
    else return false;
  }
  if (!digit) return false;
  const auto r = std::from_chars(s.data(), s.data() + s.size(), out, std::chars_format::fixed);
  return r.ec == std::errc{} && r.ptr == s.data() + s.size() && std::isfinite(out);
}

bool parse_time_of_day(std::string_view s, TimeOfDay& out) noexcept {
  if (s.size() < 6) return false;
  const std::string_view hms = s.substr(0, 6);
  if (!all_digits(hms)) return false;
  std::string_view frac;
  if (s.size() > 6) {
    if (s[6] != '.') return false;
    frac = s.substr(7);
    if (frac.size() > 9 || (!frac.empty() && !all_digits(frac))) return false;
  }
  const auto h = static_cast<std::int64_t>(digits_value(hms.substr(0, 2)));
  const auto m = static_cast<std::int64_t>(digits_value(hms.substr(2, 2)));
  const auto sec = static_cast<std::int64_t>(digits_value(hms.substr(4, 2)));
  if (h > 23 || m > 59 || sec > 60) return false;
  std::int64_t ns = frac.empty() ? 0
                                 : static_cast<std::int64_t>(digits_value(frac) *
                                                             kPow10[9 - frac.size()]);
  out.ns = ((h * 60 + m) * 60 + sec) * 1'000'000'000LL + ns;
  return true;
}

bool valid_date(const Date& d) noexcept {
  if (d.month < 1 || d.month > 12 || d.day < 1) return false;
  static constexpr int kDays[] = {31, 28, 31, 30, 31, 30, 31, 31, 30, 31, 30, 31};
  const bool leap = (d.year % 4 == 0 && d.year % 100 != 0) || d.year % 400 == 0;
  const int dim = kDays[d.month - 1] + ((d.month == 2 && leap) ? 1 : 0);
  return d.day <= dim;
}

bool parse_date_ddmmyy(std::string_view s, Date& out) noexcept {
  if (s.size() != 6 || !all_digits(s)) return false;
  const int yy = static_cast<int>(digits_value(s.substr(4, 2)));
  Date d{yy >= 80 ? 1900 + yy : 2000 + yy, static_cast<int>(digits_value(s.substr(2, 2))),
         static_cast<int>(digits_value(s.substr(0, 2)))};
  if (!valid_date(d)) return false;
  out = d;
  return true;
}

AngleParse parse_latitude(std::string_view value, std::string_view hemi, double& deg) noexcept {
  return parse_angle(value, hemi, 'N', 'S', 90, deg);
}

AngleParse parse_longitude(std::string_view value, std::string_view hemi, double& deg) noexcept {
  return parse_angle(value, hemi, 'E', 'W', 180, deg);
}

bool parse_char(std::string_view s, char& out) noexcept {
  if (s.size() != 1) return false;
  out = s[0];
  return true;
}

}  // namespace drivers::nmea
