// SPDX-License-Identifier: Apache-2.0
// NavThread's command path: every command it takes gets exactly one reply, even when the I/O
// thread falls behind taking them; a command whose reply would have nowhere to go is refused
// at once (counted as a reply overflow) instead of being executed and never answered. Its
// wake-up: any number of wakes before the thread runs count as one.
#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <thread>

#include "daemon/core/nav_thread.hpp"
#include "tests/daemon/nav_thread_stall.hpp"

#include "tests/daemon/process_util.hpp"

namespace {

using namespace std::chrono_literals;

using navd_test::wait_until;

/// A stored-calibration command whose scale factor tells the commands apart.
navd::EngineCommand set_stored(std::uint64_t id) {
  navd::EngineCommand c;
  c.id = id;
  navd::CmdSetStored s;
  s.calibration.scale_factor = 1e-4 * static_cast<double>(id);
  c.body = s;
  return c;
}

/// The stored scale factor the engine runs with, from the latest snapshot.
double stored_scale_factor(navd::NavThread& t) {
  static_cast<void>(t.poll_snapshot());
  return t.snapshot().calibration.stored.scale_factor;
}

TEST(NavThreadCommands, EveryTakenCommandIsAnsweredWhenRepliesAreNotTaken) {
  navd::DaemonConfig cfg;
  navd::NavThread t(cfg, nav::DvlCalibration{}, nullptr);
  t.start();
  // The I/O thread takes no reply meanwhile. Each command is pushed once the previous one was
  // executed (the snapshot shows its value), so the command queue never fills: what limits the
  // commands is the room for their replies.
  std::uint64_t taken = 0;
  for (std::uint64_t id = 1; id <= 200; ++id) {
    if (!t.push_command(set_stored(id))) break;
    t.wake();
    ++taken;
    const double want = 1e-4 * static_cast<double>(id);
    ASSERT_TRUE(wait_until([&] { return stored_scale_factor(t) == want; })) << "command " << id << " not executed";
  }
  EXPECT_GT(taken, 0u);
  EXPECT_LT(taken, 200u) << "a command is refused when its reply could not be delivered";
  EXPECT_EQ(t.reply_overflows(), 1u);
  // Every command executed has its reply, in order, none lost.
  std::uint64_t replies = 0;
  navd::EngineReply r;
  ASSERT_TRUE(wait_until([&] {
    while (t.pop_reply(r)) {
      ++replies;
      EXPECT_EQ(r.id, replies);
      EXPECT_TRUE(r.ok) << r.reason.data();
    }
    return replies >= taken;
  }));
  EXPECT_EQ(replies, taken);
  // With the replies taken there is room again.
  ASSERT_TRUE(t.push_command(set_stored(taken + 1)));
  t.wake();
  ASSERT_TRUE(wait_until([&] { return t.pop_reply(r); }));
  EXPECT_EQ(r.id, taken + 1);
  EXPECT_FALSE(t.pop_reply(r));
  t.stop();
}

TEST(NavThreadWake, ManyWakesWhileTheThreadIsBusyCountAsOne) {
  // The I/O thread wakes the navigation thread once per received chunk, many times while it
  // steps. Those wakes must coalesce: a binary semaphore released above its maximum is undefined
  // behaviour, and one that counted them would turn the loop once per wake for nothing.
  navd::DaemonConfig cfg;
  nav_thread_stall::Staller::prepare(cfg);
  nav_thread_stall::Staller staller;
  navd::NavThread t(cfg, nav::DvlCalibration{}, staller.warn());
  t.start();
  ASSERT_TRUE(wait_until([&] { return staller.known() && t.heartbeat() > 0; }));
  ASSERT_TRUE(staller.stall());  // busy (held) while the wakes arrive
  const std::uint64_t before = t.heartbeat();
  constexpr int kWakes = 100'000;
  for (int i = 0; i < kWakes; ++i) t.wake();
  ASSERT_TRUE(staller.release());
  // Counted wakes would turn the loop kWakes times within milliseconds; coalesced ones turn it
  // once, then once per 50 ms idle timeout. A second is far from kWakes / 2 turns (a loaded
  // machine only turns it less).
  EXPECT_FALSE(wait_until([&] { return t.heartbeat() - before >= kWakes / 2; }, 1s)) << t.heartbeat() - before;
  // Still woken by the next push.
  ASSERT_TRUE(t.push_command(set_stored(7)));
  t.wake();
  navd::EngineReply r;
  ASSERT_TRUE(wait_until([&] { return t.pop_reply(r); }));
  EXPECT_EQ(r.id, 7u);
  t.stop();
}

}  // namespace
