// SPDX-License-Identifier: Apache-2.0
#include "daemon/record/log_naming.hpp"

#include <cctype>
#include <cstdio>
#include <ctime>

namespace navd::record {
namespace {

bool all_digits(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

}  // namespace

std::string log_file_name(std::int64_t utc_ns, std::int64_t mono_ns, unsigned sequence) {
  char buf[64];
  if (utc_ns > 0) {
    const std::time_t t = static_cast<std::time_t>(utc_ns / 1'000'000'000);
    std::tm tm{};
    gmtime_r(&t, &tm);
    std::snprintf(buf, sizeof buf, "navd-%04d%02d%02dT%02d%02d%02dZ-%03u.navlog", tm.tm_year + 1900,
                  tm.tm_mon + 1, tm.tm_mday, tm.tm_hour, tm.tm_min, tm.tm_sec, sequence);
  } else {
    const long long s = mono_ns > 0 ? mono_ns / 1'000'000'000 : 0;
    std::snprintf(buf, sizeof buf, "navd-mono-%010lld-%03u.navlog", s, sequence);
  }
  return buf;
}

bool is_log_file_name(std::string_view name) {
  if (!name.starts_with(kLogPrefix) || !name.ends_with(kLogSuffix)) return false;
  std::string_view mid = name.substr(kLogPrefix.size(), name.size() - kLogPrefix.size() - kLogSuffix.size());
  const auto dash = mid.rfind('-');
  if (dash == std::string_view::npos || dash + 4 > mid.size() || !all_digits(mid.substr(dash + 1))) return false;
  const std::string_view stamp = mid.substr(0, dash);
  if (stamp.starts_with("mono-")) return all_digits(stamp.substr(5));
  // YYYYMMDDTHHMMSSZ
  return stamp.size() == 16 && all_digits(stamp.substr(0, 8)) && stamp[8] == 'T' &&
         all_digits(stamp.substr(9, 6)) && stamp[15] == 'Z';
}

}  // namespace navd::record
