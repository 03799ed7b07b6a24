// SPDX-License-Identifier: Apache-2.0
// int64 nanosecond arithmetic that reports overflow instead of wrapping (absurd inputs from a
// broken receiver or a corrupt log must give "no answer", never undefined behaviour).
#pragma once
#include <cmath>
#include <cstdint>
#include <optional>

namespace navd::clock_detail {

inline std::optional<std::int64_t> add_ns(std::int64_t a, std::int64_t b) {
  std::int64_t r = 0;
  if (__builtin_add_overflow(a, b, &r)) return std::nullopt;
  return r;
}

inline std::optional<std::int64_t> sub_ns(std::int64_t a, std::int64_t b) {
  std::int64_t r = 0;
  if (__builtin_sub_overflow(a, b, &r)) return std::nullopt;
  return r;
}

/// Rounds a double of nanoseconds to int64; nullopt when not finite or out of range.
inline std::optional<std::int64_t> round_ns(double v) {
  if (!std::isfinite(v) || std::abs(v) > 9.0e18) return std::nullopt;
  return std::llround(v);
}

}  // namespace navd::clock_detail
