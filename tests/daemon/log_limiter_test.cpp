// SPDX-License-Identifier: Apache-2.0
// Rate limiting of repeats, on an injected clock.
#include <gtest/gtest.h>

#include <string>

#include "daemon/log/repeat_limiter.hpp"

namespace {

using navd::log::RepeatLimiter;
using namespace std::chrono_literals;
using T = RepeatLimiter::Clock::time_point;

TEST(RepeatLimiter, SameKeyOncePerIntervalThenCountsSuppressed) {
  RepeatLimiter lim;
  const T t0{};
  EXPECT_EQ(lim.admit("gnss", t0, 5s), 0u);
  EXPECT_FALSE(lim.admit("gnss", t0 + 1s, 5s));
  EXPECT_FALSE(lim.admit("gnss", t0 + 2s, 5s));
  EXPECT_FALSE(lim.admit("gnss", t0 + 4999ms, 5s));
  EXPECT_EQ(lim.admit("gnss", t0 + 5s, 5s), 3u);  // interval over: emit, 3 held back
  EXPECT_FALSE(lim.admit("gnss", t0 + 6s, 5s));   // a new interval starts at the emission
  EXPECT_EQ(lim.admit("gnss", t0 + 60s, 5s), 1u);
  EXPECT_EQ(lim.admit("gnss", t0 + 120s, 5s), 0u);
  EXPECT_EQ(lim.suppressed_total(), 4u);
}

TEST(RepeatLimiter, KeysAreIndependent) {
  RepeatLimiter lim;
  const T t0{};
  EXPECT_EQ(lim.admit("a", t0, 10s), 0u);
  EXPECT_EQ(lim.admit("b", t0, 10s), 0u);
  EXPECT_FALSE(lim.admit("a", t0 + 1s, 10s));
  EXPECT_EQ(lim.admit("c", t0 + 1s, 10s), 0u);
  EXPECT_EQ(lim.admit("b", t0 + 10s, 10s), 0u);
  EXPECT_EQ(lim.admit("a", t0 + 10s, 10s), 1u);
}

TEST(RepeatLimiter, ZeroIntervalNeverSuppresses) {
  RepeatLimiter lim;
  const T t0{};
  for (int i = 0; i < 5; ++i) EXPECT_EQ(lim.admit("k", t0, 0s), 0u);
}

TEST(RepeatLimiter, BoundedKeysForgetQuietOnesAndNeverDropMessages) {
  RepeatLimiter lim(4);
  const T t0{};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(lim.admit("k" + std::to_string(i), t0, 1s), 0u);
  EXPECT_FALSE(lim.admit("k0", t0, 1s));  // k0 now holds a count and must be kept
  // Full and nothing expired: a new key is emitted, untracked.
  EXPECT_EQ(lim.admit("new", t0, 1s), 0u);
  EXPECT_EQ(lim.admit("new", t0, 1s), 0u);
  EXPECT_EQ(lim.tracked_keys(), 4u);
  // Later, the quiet expired keys (k1..k3) are forgotten to make room; k0 keeps its count.
  EXPECT_EQ(lim.admit("new", t0 + 2s, 1s), 0u);
  EXPECT_EQ(lim.tracked_keys(), 2u);
  EXPECT_EQ(lim.admit("k0", t0 + 2s, 1s), 1u);
}

}  // namespace
