// SPDX-License-Identifier: Apache-2.0
// Record a live emulated calibration, replay the recording at full speed, and get what the live
// run produced from the same bytes: the accepted calibration to the last digit and the NMEA
// stream byte for byte (a live capture, which starts when the client connected, is one
// contiguous piece of the replay's stream). This holds because the engine applies every input
// at a point fixed by the data and the NMEA is composed after every step from that step's
// snapshot (daemon/core/nav_engine.hpp, daemon/output/step_outputs.hpp), in navd and in the
// replay alike.
#include <gtest/gtest.h>

#include <algorithm>

#include "e2e_system.hpp"

namespace {

using namespace navd_e2e;

// 20x: this test asserts that the replay reproduces the live run, not the calibration's accuracy
// (which slips at 20x on a loaded machine, e2e_calibration_test.cpp); the manager still
// converges, and the ~600 simulated s take ~30 s of wall time.
constexpr double kSpeed = 20.0;
constexpr double kMooredS = 120.0;  // gyrocompassing, then the figure-eight

std::string navctl(const System& sys, const std::string& args) {
  std::string out;
  navd_test::run_command(std::string(NAVCTL_EXE) + " --timeout 10 --socket " + sys.socket_path() + " " + args +
                             " 2>&1",
                         &out);
  return out;
}

std::size_t count_lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

TEST(E2eReplay, ReplayReproducesTheLiveCalibrationAndNmeaToTheLastByte) {
  System sys({kSpeed, kMooredS, {"--misalignment-deg", "0.69,-2.19,1.36", "--scale-factor", "0.054"}});
  ASSERT_TRUE(sys.start_emulator()) << sys.logs();
  ASSERT_TRUE(enable_recording_on_boot(sys.config_path())) << navd_test::read_file(sys.config_path());
  ASSERT_TRUE(sys.start_navd()) << sys.logs();
  const int port = sys.nmea_port();
  ASSERT_GT(port, 0) << sys.logs();
  TcpCapture live(port);

  const auto nav = sys.wait_mode({"navigating"}, std::chrono::milliseconds(static_cast<int>((kMooredS + 200) / kSpeed * 1000) + 30'000));
  ASSERT_TRUE(nav && nav->value("mode", "") == "navigating") << sys.logs();
  navctl(sys, "calibration start");
  std::optional<json> st;
  const bool converged = poll_until(
      [&] {
        st = sys.status();
        return st && (*st)["calibration"].value("state", "") == "converged";
      },
      std::chrono::milliseconds(static_cast<int>(1600.0 / kSpeed * 1000) + 30'000));
  ASSERT_TRUE(converged) << (st ? st->dump() : "no status") << sys.logs();
  const std::string accept = navctl(sys, "calibration accept");
  // A few more simulated seconds with the new calibration in use, then a clean stop (the
  // recorder flushes and closes its file).
  const auto accepted_at = sys.status();
  ASSERT_TRUE(accepted_at) << sys.logs();
  const auto before_stop = status_after(sys, *accepted_at, 20.0);
  ASSERT_TRUE(before_stop) << sys.logs();
  sys.navd().signal(SIGTERM);
  ASSERT_TRUE(sys.navd().wait_exit(std::chrono::seconds(10))) << sys.logs();
  live.stop();

  const std::string nmea_out = sys.dir() + "/replay.nmea", json_out = sys.dir() + "/replay.json";
  std::string replay_log;
  const int rc = navd_test::run_command(std::string(NAVD_EXE) + " --replay " + sys.dir() + "/recordings --speed max --nmea-out " +
                                            nmea_out + " --json-out " + json_out + " 2>&1",
                                        &replay_log);
  ASSERT_EQ(rc, 0) << replay_log;
  const json summary = json::parse(navd_test::read_file(json_out));
  EXPECT_TRUE(summary["damage"].empty()) << summary["damage"].dump();
  EXPECT_EQ(summary["commands"].get<int>(), 2) << "calibration.start and calibration.accept";

  // The accepted calibration, as the engine holds it, to the last digit (the JSON carries
  // doubles round-trip exact).
  const json& live_cal = (*before_stop)["calibration"];
  const json& replay_cal = summary["final"]["calibration"];
  EXPECT_EQ(live_cal["stored"].dump(), replay_cal["stored"].dump()) << accept;
  EXPECT_EQ(live_cal["stored_sigma"].dump(), replay_cal["stored_sigma"].dump());
  EXPECT_NE(live_cal["stored"]["scale_factor"].get<double>(), 0.0) << "the accept must have changed the calibration";

  // The live NMEA is one contiguous piece of the replay's stream, and a long one: from the
  // client's connection (during alignment) through the navigation to the stop.
  const std::string replay = navd_test::read_file(nmea_out);
  const std::string& captured = live.text();
  ASSERT_GT(count_lines(captured), 1000u) << "live capture too short";
  // The capture's first and last sentences may be cut by the connection's start and the stop.
  const auto first = captured.find("\r\n") + 2;
  const auto last = captured.rfind("\r\n", captured.size() - 3) + 2;
  const std::string whole = captured.substr(first, last - first);
  const auto at = replay.find(whole);
  EXPECT_NE(at, std::string::npos) << "live NMEA is not a piece of the replay's; live " << count_lines(whole)
                                   << " lines, replay " << count_lines(replay) << " lines";
  EXPECT_NE(whole.find("GGA,"), std::string::npos);
}

}  // namespace
