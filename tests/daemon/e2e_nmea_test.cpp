// SPDX-License-Identifier: Apache-2.0
// navd's NMEA TCP output read by real clients on the emulated vehicle (in-motion alignment to a
// 1 deg heading sigma, kQuickAlignmentHeadingSigmaDeg, so the solution is navigating soon): every
// sentence of a capture is framed, checksummed and at most 82 bytes (NMEA 0183 4.11 section
// 5.3); gpsd's `gpsdecode` decodes the capture into TPV reports; a real `gpsd -N -n` reading
// navd's TCP stream serves TPV reports (read with `gpspipe -w`) whose positions are within
// kSigmaBound sigma (navd's reported sigma) + 2 m of the truth at their time. Skips only when the
// gpsd binaries are absent.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <poll.h>

#include <filesystem>
#include <fstream>

#include "e2e_system.hpp"

namespace {

using namespace navd_e2e;

constexpr double kSpeed = 10.0;  // see e2e_alignment_test.cpp

bool have(const char* exe) {
  return navd_test::run_command(std::string("command -v ") + exe + " >/dev/null 2>&1") == 0;
}

std::vector<std::string> complete_lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = text.find('$');  // the capture may begin mid-sentence
  while (start != std::string::npos) {
    const std::size_t end = text.find('\n', start);
    if (end == std::string::npos) break;  // ... and end mid-sentence
    out.push_back(text.substr(start, end + 1 - start));
    start = end + 1;
  }
  return out;
}

bool checksum_ok(const std::string& s) {
  const auto star = s.find('*');
  if (s.size() < 6 || s[0] != '$' || star == std::string::npos || star + 5 != s.size()) return false;
  unsigned sum = 0;
  for (std::size_t i = 1; i < star; ++i) sum ^= static_cast<unsigned char>(s[i]);
  char hex[3];
  std::snprintf(hex, sizeof hex, "%02X", sum);
  return s.compare(star + 1, 2, hex) == 0 && s.compare(star + 3, 2, "\r\n") == 0;
}

TEST(E2eNmea, EverySentenceFramedAndGpsdecodeReadsTheCapture) {
  System sys({kSpeed, 0.0, {}, kQuickAlignmentHeadingSigmaDeg});
  ASSERT_TRUE(sys.start()) << sys.logs();
  const auto st = sys.wait_mode({"navigating"}, std::chrono::milliseconds(static_cast<int>(900.0 / kSpeed * 1000)));
  ASSERT_TRUE(st && st->value("mode", "") == "navigating") << sys.logs();
  const int port = sys.nmea_port();
  ASSERT_GT(port, 0);
  // Enough to see every sentence type several times (about 30 simulated seconds).
  const std::string text =
      read_tcp_until(port, [](const std::string& t) { return complete_lines(t).size() > 40 && count_sentences(t, "GGA") > 8; });
  const auto lines = complete_lines(text);
  ASSERT_GT(lines.size(), 20u) << text;
  std::string for_gpsdecode;
  int gga = 0;
  for (const auto& l : lines) {
    EXPECT_LE(l.size(), 82u) << l;
    EXPECT_TRUE(checksum_ok(l)) << l;
    const std::string type = l.size() > 6 ? l.substr(3, 3) : "";
    gga += type == "GGA";
    // gpsdecode 3.22 prints malformed JSON for an HDT after a fix epoch (see
    // output_gpsdecode_test.cpp); the proprietary sentences are not its business.
    if (type == "GGA" || type == "RMC" || type == "GST" || type == "ZDA" || type == "VTG") for_gpsdecode += l;
  }
  EXPECT_GT(gga, 5);
  if (!have("gpsdecode")) GTEST_SKIP() << "gpsdecode not installed (package gpsd-clients)";
  const std::string in = sys.log_path("capture.nmea");
  std::ofstream(in, std::ios::binary) << for_gpsdecode;
  std::string out;
  ASSERT_EQ(navd_test::run_command("gpsdecode < " + in, &out), 0);
  int tpv = 0;
  std::istringstream js(out);
  for (std::string l; std::getline(js, l);) {
    const json j = json::parse(l, nullptr, false);
    ASSERT_FALSE(j.is_discarded()) << l;
    if (j.value("class", "") == "TPV" && j.contains("lat") && j.contains("lon")) ++tpv;
  }
  EXPECT_GT(tpv, 5) << out;
}

TEST(E2eNmea, GpsdServesTpvNearTheTruth) {
  if (!have("gpsd") && !std::filesystem::exists("/usr/sbin/gpsd")) GTEST_SKIP() << "gpsd not installed";
  if (!have("gpspipe")) GTEST_SKIP() << "gpspipe not installed (package gpsd-clients)";
  System sys({kSpeed, 0.0, {}, kQuickAlignmentHeadingSigmaDeg});
  ASSERT_TRUE(sys.start()) << sys.logs();
  const auto st = sys.wait_mode({"navigating"}, std::chrono::milliseconds(static_cast<int>(900.0 / kSpeed * 1000)));
  ASSERT_TRUE(st && st->value("mode", "") == "navigating") << sys.logs();
  const int nmea = sys.nmea_port();
  ASSERT_GT(nmea, 0);
  const int gpsd_port = navd_test::free_tcp_port();
  const std::string gpsd_exe = have("gpsd") ? "gpsd" : "/usr/sbin/gpsd";
  navd_test::Child gpsd({gpsd_exe, "-N", "-n", "-S", std::to_string(gpsd_port), "tcp://127.0.0.1:" + std::to_string(nmea)},
                        sys.log_path("gpsd.out"), sys.log_path("gpsd.err"));
  const auto listening = [&] {
    const int s = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(gpsd_port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    const bool ok = connect(s, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    close(s);
    return ok;
  };
  ASSERT_TRUE(navd_test::wait_until(listening, 20s)) << navd_test::read_file(sys.log_path("gpsd.err"));
  std::string out;
  // 600 reports: navd's HDT at 10 Hz becomes an ATT each, a TPV comes once per fix cycle.
  // timeout(1) bounds a gpsd that never serves (the test then fails, not hangs).
  navd_test::run_command("timeout 60 gpspipe -w -n 600 127.0.0.1:" + std::to_string(gpsd_port), &out);
  const auto now = sys.status();
  ASSERT_TRUE(now);
  const auto& sp = (*now)["sigma_position_ned_m"];
  const double bound_n = kSigmaBound * std::max(sp[0].get<double>(), (*st)["sigma_position_ned_m"][0].get<double>()) + 2.0;
  const double bound_e = kSigmaBound * std::max(sp[1].get<double>(), (*st)["sigma_position_ned_m"][1].get<double>()) + 2.0;
  // The output's reference point is the IMU's, the truth's too; 3 m for the GNSS height noise.
  const double bound_d = kSigmaBound * std::max(sp[2].get<double>(), (*st)["sigma_position_ned_m"][2].get<double>()) + 3.0;
  constexpr double kGeoidSeparationM = 47.0;  // config/sim/default.toml [gnss] geoid_separation_m
  // gpsd reports a TPV at the end of each epoch it detects; navd composes its attitude
  // sentences first in every step so that the epoch never ends with $PASHR, on which gpsd 3.22
  // reports nothing (daemon/output/nmea_composer.cpp, proprietary_first).
  ASSERT_NE(out.find("\"class\":\"TPV\""), std::string::npos)
      << "gpsd served no TPV: " << out.substr(0, 4000) << navd_test::read_file(sys.log_path("gpsd.err"));
  int checked = 0;
  std::istringstream js(out);
  for (std::string l; std::getline(js, l);) {
    const json j = json::parse(l, nullptr, false);
    if (j.is_discarded() || j.value("class", "") != "TPV" || !j.contains("lat") || !j.contains("time")) continue;
    const auto t = utc_to_truth_s(j["time"].get<std::string>());
    ASSERT_TRUE(t) << l;
    const auto tr = sys.truth_at(*t);
    ASSERT_TRUE(tr);
    const double dn = (j["lat"].get<double>() - tr->lat_deg) * kDegToRad * kEarthRadiusM;
    const double de = (j["lon"].get<double>() - tr->lon_deg) * kDegToRad * kEarthRadiusM * std::cos(tr->lat_deg * kDegToRad);
    EXPECT_LE(std::abs(dn), bound_n) << l;
    EXPECT_LE(std::abs(de), bound_e) << l;
    // Altitude: gpsd reads navd's GGA as MSL plus the geoid separation the emulated receiver
    // reports for the place (about 47 m off Livorno), and gives the ellipsoidal height back.
    ASSERT_TRUE(j.contains("altMSL") && j.contains("altHAE") && j.contains("geoidSep")) << l;
    EXPECT_NEAR(j["geoidSep"].get<double>(), kGeoidSeparationM, 0.006) << l;
    EXPECT_NEAR(j["altHAE"].get<double>() - j["altMSL"].get<double>(), kGeoidSeparationM, 0.02) << l;
    EXPECT_NEAR(j["altHAE"].get<double>(), tr->h_m, bound_d) << l;
    ++checked;
  }
  std::printf("[gpsd] %d positioned TPV reports checked against the truth (bounds N %.2f m, E %.2f m)\n", checked,
              bound_n, bound_e);
  EXPECT_GE(checked, 3) << out.substr(0, 4000) << navd_test::read_file(sys.log_path("gpsd.err"));
}

}  // namespace
