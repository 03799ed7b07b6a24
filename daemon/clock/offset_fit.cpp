// SPDX-License-Identifier: Apache-2.0
#include "daemon/clock/offset_fit.hpp"

#include <cmath>

#include "daemon/clock/checked_time.hpp"

namespace navd::clock_detail {

void OffsetFit::add(std::int64_t mono_ns, std::int64_t offset_ns, bool fit_slope, double fixed_slope,
                    std::int64_t min_span_for_slope_ns) {
  pairs_[head_] = {mono_ns, offset_ns};
  head_ = (head_ + 1) % kCapacity;
  if (count_ < kCapacity) ++count_;
  latest_mono_ = mono_ns;
  refit(fit_slope, fixed_slope, min_span_for_slope_ns);
}

void OffsetFit::refit(bool fit_slope, double fixed_slope, std::int64_t min_span_ns) {
  // Coordinates relative to the newest pair keep every double small and exact enough.
  const Pair ref = pairs_[(head_ + kCapacity - 1) % kCapacity];
  const std::size_t first = (head_ + kCapacity - count_) % kCapacity;
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  std::int64_t oldest = ref.mono_ns;
  for (std::size_t i = 0; i < count_; ++i) {
    const Pair& p = pairs_[(first + i) % kCapacity];
    const double x = static_cast<double>(p.mono_ns - ref.mono_ns);
    const double y = static_cast<double>(p.offset_ns - ref.offset_ns);
    sx += x; sy += y; sxx += x * x; sxy += x * y;
    if (p.mono_ns < oldest) oldest = p.mono_ns;
  }
  const double n = static_cast<double>(count_);
  const double det = n * sxx - sx * sx;
  const bool free = fit_slope && count_ >= 3 && ref.mono_ns - oldest >= min_span_ns && det > 0.0;
  slope_fitted_ = free;
  slope_ = free ? (n * sxy - sx * sy) / det : fixed_slope;
  const double mean_x = sx / n, mean_y = sy / n;
  a_ = mean_y - slope_ * mean_x;  // value at x = 0 (the newest pair)
  ref_mono_ = ref.mono_ns;
  ref_offset_ = ref.offset_ns;
  double ss = 0.0;
  for (std::size_t i = 0; i < count_; ++i) {
    const Pair& p = pairs_[(first + i) % kCapacity];
    const double x = static_cast<double>(p.mono_ns - ref.mono_ns);
    const double r = static_cast<double>(p.offset_ns - ref.offset_ns) - (a_ + slope_ * x);
    ss += r * r;
  }
  const double dof = n - (free ? 2.0 : 1.0);
  rms_ns_ = dof > 0.0 ? std::sqrt(ss / dof) : 0.0;
  fitted_ = true;
}

std::optional<std::int64_t> OffsetFit::offset_at(std::int64_t mono_ns) const {
  if (!fitted_ || count_ == 0) return std::nullopt;
  const auto dx = sub_ns(mono_ns, ref_mono_);
  if (!dx) return std::nullopt;
  const auto d = round_ns(a_ + slope_ * static_cast<double>(*dx));
  if (!d) return std::nullopt;
  return add_ns(ref_offset_, *d);
}

std::optional<std::int64_t> OffsetFit::mono_for_utc(std::int64_t utc_ns) const {
  if (!fitted_ || count_ == 0) return std::nullopt;
  // utc = m + ref_offset + a + slope (m - ref_mono)  =>  m - ref_mono = (utc - ref_offset - ref_mono - a) / (1 + slope)
  const auto u = sub_ns(utc_ns, ref_offset_);
  if (!u) return std::nullopt;
  const auto v = sub_ns(*u, ref_mono_);
  if (!v) return std::nullopt;
  const auto dm = round_ns((static_cast<double>(*v) - a_) / (1.0 + slope_));
  if (!dm) return std::nullopt;
  return add_ns(ref_mono_, *dm);
}

}  // namespace navd::clock_detail
