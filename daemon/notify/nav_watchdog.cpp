// SPDX-License-Identifier: Apache-2.0
#include "daemon/notify/nav_watchdog.hpp"

#include "daemon/notify/notifier.hpp"

namespace navd::notify {

NavWatchdog::NavWatchdog(boost::asio::io_context& io, HeartbeatFn heartbeat, StallFn on_stall)
    : timer_(io), heartbeat_(std::move(heartbeat)), on_stall_(std::move(on_stall)) {}

bool NavWatchdog::start() {
  const auto period = watchdog_ping_period();
  if (!period) return false;
  period_ = *period;
  stopped_ = false;
  pinger_ = WatchdogPinger(heartbeat_());  // the first ping needs a turn of the thread after this
  arm();
  return true;
}

void NavWatchdog::stop() {
  stopped_ = true;
  timer_.cancel();
}

void NavWatchdog::arm() {
  timer_.expires_after(period_);
  timer_.async_wait([this](const boost::system::error_code& ec) {
    if (ec || stopped_) return;
    if (pinger_.should_ping(heartbeat_())) {
      if (watchdog()) pings_.fetch_add(1, std::memory_order_relaxed);
    } else if (pinger_.stalled_ticks() == 1 && on_stall_) {
      on_stall_();
    }
    stalled_ticks_.store(pinger_.stalled_ticks(), std::memory_order_relaxed);
    arm();
  });
}

}  // namespace navd::notify
