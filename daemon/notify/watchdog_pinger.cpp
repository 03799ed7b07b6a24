// SPDX-License-Identifier: Apache-2.0
#include "daemon/notify/watchdog_pinger.hpp"

namespace navd::notify {

bool WatchdogPinger::should_ping(std::uint64_t heartbeat) noexcept {
  // "Changed", not "greater": a 64-bit counter at 1 kHz never wraps, but the rule must not
  // depend on that.
  if (heartbeat == last_pinged_) {
    ++stalled_ticks_;
    return false;
  }
  last_pinged_ = heartbeat;
  stalled_ticks_ = 0;
  ++pings_;
  return true;
}

}  // namespace navd::notify
