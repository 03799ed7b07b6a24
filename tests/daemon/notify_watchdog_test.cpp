// SPDX-License-Identifier: Apache-2.0
// The watchdog rule: WATCHDOG=1 only while the navigation thread's heartbeat advances (on the
// real thread: notify_nav_watchdog_test.cpp).
#include <gtest/gtest.h>

#include <cstdint>

#include "daemon/notify/watchdog_pinger.hpp"

namespace {

using navd::notify::WatchdogPinger;

TEST(WatchdogPinger, PingsOnlyWhenHeartbeatAdvanced) {
  std::uint64_t hb = 0;  // NavThread::heartbeat(): bumped once per loop turn
  WatchdogPinger pinger(hb);
  EXPECT_FALSE(pinger.should_ping(hb));  // no beat since the timer started
  ++hb;
  EXPECT_TRUE(pinger.should_ping(hb));
  EXPECT_FALSE(pinger.should_ping(hb));  // same value again: stalled
  hb += 50;
  EXPECT_TRUE(pinger.should_ping(hb));
  EXPECT_EQ(pinger.pings(), 2u);
}

TEST(WatchdogPinger, StalledThreadStopsPingsAndCountsTicks) {
  std::uint64_t hb = 0;
  WatchdogPinger pinger(hb);
  ++hb;
  ASSERT_TRUE(pinger.should_ping(hb));
  for (int tick = 1; tick <= 10; ++tick) {
    EXPECT_FALSE(pinger.should_ping(hb));
    EXPECT_EQ(pinger.stalled_ticks(), static_cast<std::uint64_t>(tick));
  }
  ++hb;  // the thread recovers
  EXPECT_TRUE(pinger.should_ping(hb));
  EXPECT_EQ(pinger.stalled_ticks(), 0u);
}

TEST(WatchdogPinger, AnyChangeCountsAsProgress) {
  // A counter value lower than the last ping (wrap) is progress too.
  WatchdogPinger pinger(~std::uint64_t{0});
  EXPECT_TRUE(pinger.should_ping(0));
  EXPECT_FALSE(pinger.should_ping(0));
}

}  // namespace
