// SPDX-License-Identifier: Apache-2.0
// The rule for WATCHDOG=1 (docs/protocols.md, "systemd"): ping only if the navigation thread
// is alive, i.e. its heartbeat advanced since the last ping. A stuck navigation thread stops
// the pings and systemd restarts navd after WatchdogSec (Restart=on-failure).
// Pure: NavWatchdog (nav_watchdog.hpp) samples NavThread::heartbeat() on a timer (every
// watchdog_ping_period()) and sends notify::watchdog() when should_ping() says so.
#pragma once
#include <cstdint>

namespace navd::notify {

class WatchdogPinger {
 public:
  /// initial_heartbeat: the heartbeat's value when the timer starts; the first ping
  /// needs one beat after it.
  explicit WatchdogPinger(std::uint64_t initial_heartbeat) noexcept : last_pinged_(initial_heartbeat) {}

  /// One timer tick with the current heartbeat value: true if the caller must ping now.
  bool should_ping(std::uint64_t heartbeat) noexcept;

  /// Ticks in a row without progress (0 right after a ping): for a "navigation thread
  /// stalled" log line when it reaches 1.
  std::uint64_t stalled_ticks() const noexcept { return stalled_ticks_; }
  /// Pings granted so far.
  std::uint64_t pings() const noexcept { return pings_; }

 private:
  std::uint64_t last_pinged_;
  std::uint64_t stalled_ticks_ = 0;
  std::uint64_t pings_ = 0;
};

}  // namespace navd::notify
