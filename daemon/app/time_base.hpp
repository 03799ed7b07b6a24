// SPDX-License-Identifier: Apache-2.0
// The navigation time base: CLOCK_MONOTONIC in ns, or, in simulation only, monotonic time run
// `time_scale` times faster from the moment navd started (the emulator plays its vehicle N times
// faster; rates, latencies and the clock model then stay physically consistent). Every stamp
// navd takes (transport chunks, PPS edges, timers' "now") goes through this one object.
#pragma once
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>

#include "drivers/transport/transport.hpp"

namespace navd {

class TimeBase {
 public:
  explicit TimeBase(double time_scale = 1.0) : scale_(time_scale), origin_ns_(drivers::mono_now_ns()) {}
  /// A CLOCK_MONOTONIC instant on the nav time base.
  std::int64_t from_mono(std::int64_t mono_ns) const {
    if (scale_ == 1.0) return mono_ns;
    return origin_ns_ + static_cast<std::int64_t>(std::llround(static_cast<double>(mono_ns - origin_ns_) * scale_));
  }
  std::int64_t now() const { return from_mono(drivers::mono_now_ns()); }
  double scale() const { return scale_; }
  /// A duration on the nav time base as wall-clock (monotonic) ns.
  std::int64_t to_wall_duration(std::int64_t nav_ns) const { return static_cast<std::int64_t>(static_cast<double>(nav_ns) / scale_); }
  /// A duration in the vehicle's seconds as a wall-clock timer's milliseconds, at least 1 ms (an
  /// Asio timer of 0 would spin).
  std::chrono::milliseconds wall_ms(double nav_s) const {
    const double wall_ms = nav_s * 1000.0 / scale_;
    if (!(wall_ms >= 1.0)) return std::chrono::milliseconds(1);
    return std::chrono::milliseconds(static_cast<std::int64_t>(std::min(wall_ms, 1e12)));
  }

 private:
  double scale_;
  std::int64_t origin_ns_;
};

}  // namespace navd
