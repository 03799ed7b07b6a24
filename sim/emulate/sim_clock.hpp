// SPDX-License-Identifier: Apache-2.0
// The emulator's two clocks: CLOCK_MONOTONIC (wall time, ns) and simulated time, which starts
// at 0 at the emulation's start and runs `speed` times faster (emulator.hpp, step 4).
#pragma once
#include <cstdint>

namespace sim::emulate {

inline constexpr std::int64_t kNsPerS = 1'000'000'000LL;

std::int64_t mono_now_ns();
/// Absolute sleep on CLOCK_MONOTONIC; a signal ends it early (the caller re-checks).
void sleep_until_ns(std::int64_t t_ns);

struct SimClock {
  std::int64_t start_ns = 0;  ///< CLOCK_MONOTONIC at simulated time 0
  double speed = 1.0;         ///< simulated seconds per wall-clock second

  /// CLOCK_MONOTONIC when simulated time t_sim_ns is due.
  std::int64_t due_ns(std::int64_t t_sim_ns) const {
    return start_ns + static_cast<std::int64_t>(static_cast<double>(t_sim_ns) / speed);
  }
  std::int64_t sim_ns_at(std::int64_t mono_ns) const {
    return static_cast<std::int64_t>(static_cast<double>(mono_ns - start_ns) * speed);
  }
  std::int64_t sim_now_ns() const { return sim_ns_at(mono_now_ns()); }
};

}  // namespace sim::emulate
