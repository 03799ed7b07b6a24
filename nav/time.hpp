// SPDX-License-Identifier: Apache-2.0
// navd's one time type: int64 nanoseconds on one (monotonic) time base.
// UTC/GPS time is a different type and is never mixed in silently.
#pragma once
#include <cstdint>
#include <compare>

namespace nav {

struct Time {
  std::int64_t ns = 0;
  static constexpr Time from_s(double s) { return Time{static_cast<std::int64_t>(s * 1e9 + (s >= 0 ? 0.5 : -0.5))}; }
  constexpr double s() const { return static_cast<double>(ns) * 1e-9; }
  constexpr auto operator<=>(const Time&) const = default;
};

/// Seconds from a to b (b - a).
constexpr double seconds_between(Time a, Time b) { return static_cast<double>(b.ns - a.ns) * 1e-9; }
constexpr Time operator+(Time t, std::int64_t dns) { return Time{t.ns + dns}; }

}  // namespace nav
