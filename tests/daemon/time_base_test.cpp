// SPDX-License-Identifier: Apache-2.0
// The simulation time base: vehicle seconds to wall-clock durations, as the transports' reconnect
// back-off uses them.
#include "daemon/app/time_base.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <limits>

namespace {

using std::chrono::milliseconds;

TEST(TimeBase, VehicleSecondsBecomeWallMillisecondsScaledByTheTimeScale) {
  const navd::TimeBase real(1.0), fast(10.0);
  EXPECT_EQ(real.wall_ms(0.1), milliseconds(100));
  EXPECT_EQ(real.wall_ms(5.0), milliseconds(5000));
  // At 10x a 5 s back-off waits 0.5 s of wall time: 5 s of the emulated vehicle's time.
  EXPECT_EQ(fast.wall_ms(5.0), milliseconds(500));
  EXPECT_EQ(fast.wall_ms(0.1), milliseconds(10));
  EXPECT_EQ(fast.to_wall_duration(2'000'000'000), 200'000'000);
}

TEST(TimeBase, WallDurationsNeverZeroNegativeOrUndefined) {
  const navd::TimeBase fast(1000.0);
  EXPECT_EQ(fast.wall_ms(0.0), milliseconds(1));   // a 0 ms timer would spin the loop
  EXPECT_EQ(fast.wall_ms(1e-4), milliseconds(1));
  EXPECT_EQ(fast.wall_ms(-3.0), milliseconds(1));
  EXPECT_EQ(fast.wall_ms(std::numeric_limits<double>::quiet_NaN()), milliseconds(1));
  EXPECT_GT(fast.wall_ms(std::numeric_limits<double>::infinity()).count(), 0);
}

TEST(TimeBase, ScaledClockRunsFasterFromItsOrigin) {
  const navd::TimeBase real(1.0), fast(10.0);
  EXPECT_EQ(real.from_mono(123456789), 123456789);  // identity at scale 1
  // One wall second after a common instant is ten seconds on the 10x base: the difference of two
  // mapped instants is ten times theirs, whatever the origin.
  const std::int64_t m = drivers::mono_now_ns();
  EXPECT_NEAR(static_cast<double>(fast.from_mono(m + 1'000'000'000) - fast.from_mono(m)), 10e9, 1.0);
  EXPECT_EQ(fast.to_wall_duration(fast.from_mono(m + 1'000'000'000) - fast.from_mono(m)), 1'000'000'000);
}

}  // namespace
