// SPDX-License-Identifier: Apache-2.0
// The watchdog rule: WATCHDOG=1 only while the navigation thread's heartbeat advances.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>

#include "daemon/notify/heartbeat.hpp"
#include "daemon/notify/watchdog_pinger.hpp"

namespace {

using navd::notify::Heartbeat;
using navd::notify::WatchdogPinger;

TEST(WatchdogPinger, PingsOnlyWhenHeartbeatAdvanced) {
  Heartbeat hb;
  WatchdogPinger pinger(hb.value());
  EXPECT_FALSE(pinger.should_ping(hb.value()));  // no beat since the timer started
  hb.beat();
  EXPECT_TRUE(pinger.should_ping(hb.value()));
  EXPECT_FALSE(pinger.should_ping(hb.value()));  // same value again: stalled
  for (int i = 0; i < 50; ++i) hb.beat();
  EXPECT_TRUE(pinger.should_ping(hb.value()));
  EXPECT_EQ(pinger.pings(), 2u);
}

TEST(WatchdogPinger, StalledThreadStopsPingsAndCountsTicks) {
  Heartbeat hb;
  WatchdogPinger pinger(hb.value());
  hb.beat();
  ASSERT_TRUE(pinger.should_ping(hb.value()));
  for (int tick = 1; tick <= 10; ++tick) {
    EXPECT_FALSE(pinger.should_ping(hb.value()));
    EXPECT_EQ(pinger.stalled_ticks(), static_cast<std::uint64_t>(tick));
  }
  hb.beat();  // the thread recovers
  EXPECT_TRUE(pinger.should_ping(hb.value()));
  EXPECT_EQ(pinger.stalled_ticks(), 0u);
}

TEST(WatchdogPinger, AnyChangeCountsAsProgress) {
  // A counter value lower than the last ping (wrap) is progress too.
  WatchdogPinger pinger(~std::uint64_t{0});
  EXPECT_TRUE(pinger.should_ping(0));
  EXPECT_FALSE(pinger.should_ping(0));
}

TEST(Heartbeat, BeatsFromAnotherThreadAreSeen) {
  Heartbeat hb;
  WatchdogPinger pinger(hb.value());
  std::thread nav([&hb] {
    for (int i = 0; i < 1000; ++i) hb.beat();
  });
  nav.join();
  EXPECT_EQ(hb.value(), 1000u);
  EXPECT_TRUE(pinger.should_ping(hb.value()));
}

}  // namespace
