// SPDX-License-Identifier: Apache-2.0
// GNSS lost for 120 s on the emulated vehicle (the scenario flag --gnss-outage, in motion):
// navd dead-reckons on the DVL and says so in its NMEA (GGA quality 6, RMC mode E, NMEA 0183
// 4.11), its horizontal sigma grows during the outage while its dead-reckoned position stays
// within 4 sigma + 2 m of the truth and within the absolute GNSS bound plus 1 % of the distance
// dead-reckoned (the DVL's calibration is the prior's here, ~0.5 % + its heading; 1 % is twice
// that), and once GNSS returns it is back to quality 1 / mode A with a position within 4 sigma
// + 2 m of the truth and the absolute bounds (e2e_system.hpp).
#include <gtest/gtest.h>

#include "e2e_system.hpp"

namespace {

using namespace navd_e2e;

constexpr double kSpeed = 10.0;          // see e2e_alignment_test.cpp
// Simulated; the quick in-motion alignment (kQuickAlignmentHeadingSigmaDeg) is done by ~55 s,
// then ~55 s of navigation on GNSS before the outage.
constexpr double kOutageStartS = 110.0;
constexpr double kOutageS = 120.0;

/// Field `i` (0 = the address) of the last complete sentence of `type` in an NMEA capture.
std::string last_field(const std::string& text, const std::string& type, std::size_t i) {
  const auto at = text.rfind(type + ",");
  if (at == std::string::npos) return "";
  const auto end = text.find('*', at);
  if (end == std::string::npos) return "";
  std::vector<std::string> f;
  std::stringstream ss(text.substr(at, end - at));
  for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
  if (text.substr(at, end - at).back() == ',') f.push_back("");
  return i < f.size() ? f[i] : "";
}

double truth_s(const json& st) { return utc_to_truth_s(st.value("utc", "")).value_or(-1.0); }

std::optional<json> wait_truth_time(System& sys, double t_s) {
  std::optional<json> last;
  poll_until(
      [&] {
        last = sys.status();
        return last && truth_s(*last) >= t_s;
      },
      std::chrono::milliseconds(static_cast<int>(t_s / kSpeed * 1000) + 60'000));
  return last;
}

double horizontal_sigma(const json& st) {
  return std::hypot(st["sigma_position_ned_m"][0].get<double>(), st["sigma_position_ned_m"][1].get<double>());
}

TEST(E2eGnssOutage, DeadReckonsWithQuality6AndRecovers) {
  System sys({kSpeed, 0.0, {"--gnss-outage", std::to_string(kOutageStartS) + "," + std::to_string(kOutageS)},
              kQuickAlignmentHeadingSigmaDeg});
  ASSERT_TRUE(sys.start()) << sys.logs();
  const auto nav = sys.wait_mode({"navigating"}, std::chrono::milliseconds(static_cast<int>(kOutageStartS / kSpeed * 1000)));
  ASSERT_TRUE(nav && nav->value("mode", "") == "navigating") << sys.logs();
  const int port = sys.nmea_port();
  ASSERT_GT(port, 0);

  // 20 s into the outage (past navd's GNSS stale timeout) and 100 s into it.
  const auto early = wait_truth_time(sys, kOutageStartS + 20.0);
  ASSERT_TRUE(early) << sys.logs();
  const auto gga_and_rmc = [](const std::string& t) { return count_sentences(t, "GGA") >= 3 && count_sentences(t, "RMC") >= 3; };
  const std::string during = read_tcp_until(port, gga_and_rmc);
  EXPECT_EQ(last_field(during, "GGA", 6), "6") << during.substr(0, 2000);
  EXPECT_EQ(last_field(during, "RMC", 12), "E") << during.substr(0, 2000);
  const auto late = wait_truth_time(sys, kOutageStartS + 100.0);
  ASSERT_TRUE(late) << sys.logs();
  EXPECT_NE(late->value("mode", ""), "navigating");
  EXPECT_GT(horizontal_sigma(*late), horizontal_sigma(*early)) << early->dump() << "\n" << late->dump();
  // Dead reckoning against the truth, not only a growing sigma.
  EXPECT_EQ(position_outside_sigma(sys, *late, 2.0), "") << late->dump();
  const auto dr = horizontal_error_m(sys, *late);
  ASSERT_TRUE(dr);
  constexpr double kTrackSpeedMps = 1.5;  // TRAJ03's cruise speed
  const double dr_bound_m = kAbsPositionBoundWithGnssM + 0.01 * kTrackSpeedMps * 100.0;
  EXPECT_LE(std::abs((*dr)[0]), dr_bound_m) << late->dump();
  EXPECT_LE(std::abs((*dr)[1]), dr_bound_m) << late->dump();

  // 30 s after GNSS returns.
  const auto back = wait_truth_time(sys, kOutageStartS + kOutageS + 30.0);
  ASSERT_TRUE(back) << sys.logs();
  const auto again = sys.wait_mode({"navigating"}, 30s);
  ASSERT_TRUE(again && again->value("mode", "") == "navigating") << sys.logs();
  const std::string after = read_tcp_until(port, gga_and_rmc);
  EXPECT_EQ(last_field(after, "GGA", 6), "1") << after.substr(0, 2000);
  EXPECT_EQ(last_field(after, "RMC", 12), "A") << after.substr(0, 2000);
  const auto err = horizontal_error_m(sys, *again);
  ASSERT_TRUE(err);
  EXPECT_LE(std::abs((*err)[0]), kSigmaBound * (*again)["sigma_position_ned_m"][0].get<double>() + 2.0) << again->dump();
  EXPECT_LE(std::abs((*err)[1]), kSigmaBound * (*again)["sigma_position_ned_m"][1].get<double>() + 2.0) << again->dump();
  EXPECT_EQ(position_outside_absolute(sys, *again), "") << again->dump();
}

}  // namespace
