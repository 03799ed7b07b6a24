// SPDX-License-Identifier: Apache-2.0
// Latency of the output path (IMU bytes received -> NMEA handed to the sinks), kept for the
// last samples in a fixed ring (no allocation per sample) and summarised as p50 / p99 / max.
#pragma once
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

namespace navd {

struct LatencySummary {
  std::size_t count = 0;
  double p50_us = 0.0, p99_us = 0.0, max_us = 0.0;
};

class LatencyStats {
 public:
  void add(std::int64_t ns) {
    ring_[head_] = ns;
    head_ = (head_ + 1) % ring_.size();
    if (size_ < ring_.size()) ++size_;
  }
  /// Over the samples since the last reset (at most the ring's size).
  LatencySummary summary() {
    LatencySummary s;
    s.count = size_;
    if (size_ == 0) return s;
    std::copy_n(ring_.begin(), size_, scratch_.begin());
    auto pct = [&](double q) {
      const std::size_t k = std::min(size_ - 1, static_cast<std::size_t>(q * static_cast<double>(size_ - 1) + 0.5));
      std::nth_element(scratch_.begin(), scratch_.begin() + static_cast<std::ptrdiff_t>(k), scratch_.begin() + static_cast<std::ptrdiff_t>(size_));
      return static_cast<double>(scratch_[k]) * 1e-3;
    };
    s.p50_us = pct(0.50);
    s.p99_us = pct(0.99);
    s.max_us = static_cast<double>(*std::max_element(ring_.begin(), ring_.begin() + static_cast<std::ptrdiff_t>(size_))) * 1e-3;
    return s;
  }
  void reset() { head_ = size_ = 0; }

 private:
  std::array<std::int64_t, 8192> ring_{};
  std::array<std::int64_t, 8192> scratch_{};
  std::size_t head_ = 0, size_ = 0;
};

}  // namespace navd
