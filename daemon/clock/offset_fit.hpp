// SPDX-License-Identifier: Apache-2.0
// A short fit of offset = UTC - monotonic against monotonic time over the last few
// time-of-validity pairs: offset(m) = ref_offset + a + slope * (m - ref_mono). With enough
// spread the slope (the monotonic clock's rate error against UTC) is fitted by least squares;
// otherwise a given slope is kept and only the level is averaged. Fixed capacity: no
// allocation. Pure.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

namespace navd {
class UtcClock;
}  // namespace navd

namespace navd::clock_detail {

class OffsetFit {
 public:
  friend class navd::UtcClock;  // its checkpoint (utc_clock_state.cpp)
  static constexpr std::size_t kCapacity = 16;

  void clear() { count_ = 0; head_ = 0; fitted_ = false; }
  bool empty() const { return count_ == 0; }
  std::size_t size() const { return count_; }
  /// Monotonic time of the newest pair (only when !empty()).
  std::int64_t latest_mono_ns() const { return latest_mono_; }

  /// Adds a pair and refits. `fixed_slope` is used while the pairs span less than
  /// `min_span_for_slope_ns` (or fewer than three pairs), or always when `fit_slope` is false.
  void add(std::int64_t mono_ns, std::int64_t offset_ns, bool fit_slope, double fixed_slope,
           std::int64_t min_span_for_slope_ns);

  /// The fitted offset at `mono_ns`; nullopt when empty or on overflow.
  std::optional<std::int64_t> offset_at(std::int64_t mono_ns) const;
  /// The monotonic time at which mono + offset(mono) == utc_ns.
  std::optional<std::int64_t> mono_for_utc(std::int64_t utc_ns) const;

  double slope() const { return slope_; }
  bool slope_fitted() const { return slope_fitted_; }
  /// rms of the pairs about the fit, ns (0 with a single pair).
  double residual_rms_ns() const { return rms_ns_; }

 private:
  struct Pair {
    std::int64_t mono_ns = 0, offset_ns = 0;
  };
  void refit(bool fit_slope, double fixed_slope, std::int64_t min_span_ns);

  std::array<Pair, kCapacity> pairs_{};
  std::size_t head_ = 0, count_ = 0;
  std::int64_t latest_mono_ = 0;
  bool fitted_ = false;
  std::int64_t ref_mono_ = 0, ref_offset_ = 0;
  double a_ = 0.0, slope_ = 0.0, rms_ns_ = 0.0;
  bool slope_fitted_ = false;
};

}  // namespace navd::clock_detail
