// SPDX-License-Identifier: Apache-2.0
// Garbage into every sensor stream of the emulated vehicle while navd navigates (the emulator's
// control FIFO, sim/emulate/control_fifo.hpp): binary noise into the IMU, GNSS and depth serial
// streams and broken JSON lines into the DVL socket. Asserted: each sensor counts rejects
// (navctl status --json sensors[].rejects), navd keeps running and navigating, its position
// within 3 sigma + 2 m of the truth afterwards.
#include <gtest/gtest.h>

#include <fstream>

#include "e2e_system.hpp"

namespace {

using namespace navd_e2e;

constexpr double kSpeed = 10.0;  // see e2e_alignment_test.cpp

long long rejects_of(const json& st, const std::string& sensor) {
  for (const auto& s : st["sensors"]) {
    if (s.value("name", "") != sensor) continue;
    long long sum = 0;
    for (const auto& [reason, n] : s["rejects"].items()) {
      // Good data the configuration does not use, and IMU gaps of a loaded machine, are not
      // what the garbage causes.
      if (reason != "unused_by_config" && reason != "course_undefined")
        sum += n.get<long long>();
    }
    return sum;
  }
  return -1;
}

TEST(E2eGarbage, CountedAsRejectsNavigationUnaffected) {
  System sys({kSpeed, 0.0, {}, kQuickAlignmentHeadingSigmaDeg});  // not about alignment
  ASSERT_TRUE(sys.start()) << sys.logs();
  const auto before = sys.wait_mode({"navigating"}, 90s);
  ASSERT_TRUE(before && before->value("mode", "") == "navigating") << sys.logs();
  {
    std::ofstream control(sys.dir() + "/control");
    control << "garbage imu 400\ngarbage gnss 400\ngarbage depth 400\ngarbage dvl 5\n" << std::flush;
  }
  std::optional<json> after;
  const std::vector<std::string> sensors = {"imu", "gnss", "depth", "dvl"};
  poll_until(
      [&] {
        after = sys.status();
        if (!after) return false;
        for (const auto& s : sensors)
          if (rejects_of(*after, s) <= rejects_of(*before, s)) return false;
        return true;
      },
      20s);
  ASSERT_TRUE(after) << sys.logs();
  for (const auto& s : sensors)
    EXPECT_GT(rejects_of(*after, s), rejects_of(*before, s)) << s << ": " << after->dump() << sys.logs();
  EXPECT_TRUE(sys.navd().running());
  // The garbage hides IMU frames: those samples are lost, navd coasts over them (nav/eskf.hpp,
  // IMU outages) and says so in its mode until the next aiding; navigating again within 30 s.
  const auto nav = sys.wait_mode({"navigating"}, 30s);
  ASSERT_TRUE(nav && nav->value("mode", "") == "navigating") << sys.logs();
  const auto err = horizontal_error_m(sys, *nav);
  ASSERT_TRUE(err);
  EXPECT_LE(std::abs((*err)[0]), kSigmaBound * (*nav)["sigma_position_ned_m"][0].get<double>() + 2.0) << nav->dump();
  EXPECT_LE(std::abs((*err)[1]), kSigmaBound * (*nav)["sigma_position_ned_m"][1].get<double>() + 2.0) << nav->dump();
  EXPECT_EQ(position_outside_absolute(sys, *nav), "") << nav->dump();
}

}  // namespace
