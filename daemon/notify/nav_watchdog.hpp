// SPDX-License-Identifier: Apache-2.0
// systemd's watchdog for navd, on the I/O thread: every watchdog_ping_period() (half of
// WatchdogSec=, from WATCHDOG_USEC) a timer samples the navigation thread's heartbeat and sends
// WATCHDOG=1 only when it advanced (WatchdogPinger's rule). A stuck navigation thread stops the
// pings, and systemd restarts navd; the pings resume by themselves if it recovers first.
#pragma once
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>

#include <boost/asio/io_context.hpp>
#include <boost/asio/steady_timer.hpp>

#include "daemon/notify/watchdog_pinger.hpp"

namespace navd::notify {

class NavWatchdog {
 public:
  using HeartbeatFn = std::function<std::uint64_t()>;
  /// Called on the first tick of a stall (once per stall), for a log line.
  using StallFn = std::function<void()>;

  NavWatchdog(boost::asio::io_context& io, HeartbeatFn heartbeat, StallFn on_stall);

  /// Arms the timer when the service manager asks for pings; false when its watchdog is off.
  bool start();
  void stop();

  /// Ticks in a row without progress, and pings sent (any thread may read them).
  std::uint64_t stalled_ticks() const { return stalled_ticks_.load(std::memory_order_relaxed); }
  std::uint64_t pings() const { return pings_.load(std::memory_order_relaxed); }

 private:
  void arm();

  boost::asio::steady_timer timer_;
  HeartbeatFn heartbeat_;
  StallFn on_stall_;
  WatchdogPinger pinger_{0};
  std::chrono::microseconds period_{0};
  bool stopped_ = false;
  std::atomic<std::uint64_t> stalled_ticks_{0}, pings_{0};
};

}  // namespace navd::notify
