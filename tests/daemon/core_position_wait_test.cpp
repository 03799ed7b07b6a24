// SPDX-License-Identifier: Apache-2.0
// `[start] wait_for_position_s`: the rule (PositionWait) and navd itself, started with an IMU
// only and neither a GNSS receiver nor a [start] position, saying it cannot align.
#include <gtest/gtest.h>

#include <chrono>
#include <fstream>
#include <string>

#include "daemon/core/position_wait.hpp"
#include "tests/daemon/process_util.hpp"

namespace {

using navd::PositionWait;
using Event = navd::PositionWait::Event;
using namespace std::chrono_literals;

TEST(PositionWait, WarnsOnceAfterTheLimitAndClearsWhenAPositionArrives) {
  PositionWait w(600.0);
  EXPECT_EQ(w.update(false, 0.0), Event::none);
  EXPECT_EQ(w.update(false, 599.9), Event::none);
  EXPECT_EQ(w.update(false, 600.0), Event::warn);
  EXPECT_TRUE(w.warning());
  EXPECT_EQ(w.update(false, 700.0), Event::none);  // once
  EXPECT_EQ(w.update(true, 701.0), Event::resolved);
  EXPECT_FALSE(w.warning());
  EXPECT_EQ(w.update(true, 800.0), Event::none);
  EXPECT_EQ(w.update(false, 900.0), Event::none);  // a position once known is kept by the engine
}

TEST(PositionWait, APositionInTimeNeverWarns) {
  PositionWait w(10.0);
  EXPECT_EQ(w.update(true, 1.0), Event::none);
  EXPECT_EQ(w.update(true, 20.0), Event::none);
  EXPECT_FALSE(w.warning());
}

TEST(PositionWaitNavd, WarnsWhenNothingGivesAPosition) {
  navd_test::TempDir dir("position_wait_test");
  ASSERT_FALSE(dir.path().empty());
  const std::string d = dir.path();
  const std::string config = d + "/navd.toml";
  std::ofstream(config) << "state_directory = \"" << d << "/state\"\n"
                        << "[[sensor]]\nname = \"imu\"\nkind = \"imu\"\nprotocol = \"kvh1750\"\n"
                        << "[sensor.transport]\nkind = \"serial\"\ndevice = \"" << d << "/no-such-imu\"\nbaud = 921600\n"
                        << "[control]\nsocket_path = \"" << d << "/navd.sock\"\n"
                        << "[start]\nwait_for_position_s = 1.0\n";
  navd_test::Child navd({NAVD_EXE, "--config", config}, d + "/navd.out", d + "/navd.err");
  const auto log = [&] { return navd_test::read_file(d + "/navd.err"); };
  EXPECT_TRUE(navd_test::wait_until([&] { return log().find("no position to align at") != std::string::npos; }, 60s))
      << log();
  EXPECT_NE(log().find("wait_for_position_s"), std::string::npos) << log();
  EXPECT_TRUE(navd.running()) << "a warning, not a stop: " << log();
}

}  // namespace
