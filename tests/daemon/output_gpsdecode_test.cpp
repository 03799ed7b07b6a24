// SPDX-License-Identifier: Apache-2.0
// navd's composed NMEA stream read by a real client: gpsd's `gpsdecode` (gpsd-clients).
// A vehicle moving north-east at 1.5 m/s for 8 s (GNSS in use, then dead reckoning) goes
// through NmeaComposer at 100 Hz with real UTC dates; gpsdecode must decode GGA/RMC/GST/ZDA
// and report TPV positions equal to ours, and altitudes: MSL with the receiver's geoid
// separation, ellipsoidal height as navd has it. Skips only when the gpsdecode binary is absent.
// HDT is left out: gpsdecode 3.22 prints malformed JSON for the ATT it makes of an HDT that
// follows a GGA/RMC/GST/ZDA epoch ("device":"stdin",,"time":...); our HDT is checked by the
// drivers' decoder in output_composer_test.cpp.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <unistd.h>

#include "daemon/output/nmea_composer.hpp"
#include "nav/earth.hpp"

namespace fs = std::filesystem;
using namespace navd;

namespace {

constexpr double kDeg = M_PI / 180.0;

std::string executable(const char* name) {
  std::stringstream path(std::getenv("PATH") ? std::getenv("PATH") : "/usr/bin:/bin");
  for (std::string dir; std::getline(path, dir, ':');) {
    const fs::path p = fs::path(dir) / name;
    if (::access(p.c_str(), X_OK) == 0) return p.string();
  }
  return {};
}

/// "2025-06-17T10:15:03.000Z" for whole seconds of 2025-06-17 10:15:00 + k.
std::string iso(int k_s) {
  char b[40];
  std::snprintf(b, sizeof b, "2025-06-17T10:15:%02d.000Z", k_s);
  return b;
}

TEST(OutputGpsdecode, DecodesOurStreamAndAgrees) {
  const std::string gpsdecode = executable("gpsdecode");
  if (gpsdecode.empty()) GTEST_SKIP() << "gpsdecode not installed (package gpsd-clients)";

  NmeaOutputOptions o;
  o.sentences = {{"GGA", 1.0, "IN"}, {"RMC", 1.0, "IN"}, {"GST", 1.0, "IN"}, {"ZDA", 1.0, "IN"},
                 {"VTG", 1.0, "IN"}};
  NmeaComposer c(o);
  constexpr std::int64_t kUtc0 = 1750155300LL * 1'000'000'000LL;  // 2025-06-17 10:15:00 UTC
  const nav::Geodetic p0{-33.85 * kDeg, 151.21 * kDeg, -3.0};
  std::map<std::string, nav::Geodetic> truth;  // by ISO time of whole seconds
  std::string text;
  NavSnapshot s;
  s.solution.phase = nav::AlignPhase::Navigating;
  s.solution.velocity_n_mps = nav::Vec3(1.5 * M_SQRT1_2, 1.5 * M_SQRT1_2, 0);
  s.solution.rpy_rad = nav::Vec3(0, 0, 45 * kDeg);
  s.solution.sigma_position_ned_m = nav::Vec3(1.5, 1.0, 2.0);
  s.solution.sigma_attitude_rad = nav::Vec3(0.01, 0.01, 0.05) * kDeg;
  s.gnss_geoid_separation_m = 22.6;  // the receiver's, off Sydney
  for (int k = 0; k <= 800; ++k) {  // 8 s at 100 Hz
    const double t = k * 0.01;
    s.mode = t < 4.0 ? NavMode::navigating : NavMode::dead_reckoning;
    s.solution.t.ns = 1'000'000'000LL + k * 10'000'000LL;
    s.solution.position = nav::Earth::wgs84().displace(p0, s.solution.velocity_n_mps * t);
    if (k % 100 == 0) truth[iso(k / 100)] = s.solution.position;
    NmeaBatch b;
    c.compose(s, kUtc0 + k * 10'000'000LL, s.solution.t.ns, b);
    text += b.text;
  }

  char in_path[] = "/tmp/navd_output_gpsdecodeXXXXXX";
  const int fd = ::mkstemp(in_path);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::write(fd, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  ::close(fd);
  const std::string out_path = std::string(in_path) + ".json";
  const std::string cmd = "'" + gpsdecode + "' < '" + in_path + "' > '" + out_path + "' 2>/dev/null";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;

  std::ifstream out(out_path);
  int tpv = 0, tpv_dr = 0, gst = 0, tpv_alt = 0;
  for (std::string line; std::getline(out, line);) {
    const auto j = nlohmann::json::parse(line, nullptr, false);
    ASSERT_TRUE(j.is_object()) << line;
    const std::string cls = j.value("class", "");
    if (!j.contains("time")) continue;
    const auto it = truth.find(j["time"].get<std::string>());
    ASSERT_NE(it, truth.end()) << "gpsd reported a time we never sent: " << line;
    if (cls == "TPV") {
      if (!j.contains("lat")) continue;  // gpsd's partial TPV before an epoch is complete
      ++tpv;
      if (j.value("status", 0) == 6 || it->first >= iso(5)) ++tpv_dr;
      EXPECT_EQ(j.value("mode", 0), 3) << line;
      // Our text has 1e-5 minute resolution: 1.7e-7 deg.
      EXPECT_NEAR(j["lat"].get<double>(), it->second.lat_rad / kDeg, 0.5e-5 / 60 + 1e-9) << line;
      EXPECT_NEAR(j["lon"].get<double>(), it->second.lon_rad / kDeg, 0.5e-5 / 60 + 1e-9) << line;
      EXPECT_NEAR(j["speed"].get<double>(), 1.5, 0.005 * 1852.0 / 3600.0 + 0.0006) << line;
      EXPECT_NEAR(j["track"].get<double>(), 45.0, 0.0051) << line;
      // gpsd reads GGA's MSL altitude and separation and gives the ellipsoidal height back as
      // altHAE (2 decimals in our text).
      if (j.contains("altMSL") || j.contains("altHAE")) {
        ++tpv_alt;
        EXPECT_NEAR(j.value("altMSL", 1e9), it->second.h_m - 22.6, 0.006) << line;
        EXPECT_NEAR(j.value("altHAE", 1e9), it->second.h_m, 0.011) << line;
        EXPECT_NEAR(j.value("geoidSep", 1e9), 22.6, 0.006) << line;
      }
    } else if (cls == "GST") {
      ++gst;
      EXPECT_NEAR(j["rms"].get<double>(), std::hypot(1.5, 1.0), 0.0051) << line;
      EXPECT_NEAR(j["major"].get<double>(), 1.5, 0.0051) << line;
      EXPECT_NEAR(j["minor"].get<double>(), 1.0, 0.0051) << line;
      EXPECT_NEAR(j["lat"].get<double>(), 1.5, 0.0051) << line;
      EXPECT_NEAR(j["lon"].get<double>(), 1.0, 0.0051) << line;
      EXPECT_NEAR(j["alt"].get<double>(), 2.0, 0.0051) << line;
    }
  }
  std::remove(in_path);
  std::remove(out_path.c_str());
  std::printf("[ gpsdecode ] TPV=%d (dead reckoning %d) GST=%d\n", tpv, tpv_dr, gst);
  // Epochs at 1..8 s (the first call only sets the schedule); gpsd reports a TPV when the
  // epoch's time changes, so the last one may stay pending.
  EXPECT_GE(tpv, 6);
  EXPECT_GE(tpv_alt, 6) << "gpsd reported no altitude";
  EXPECT_GE(tpv_dr, 2);
  EXPECT_EQ(gst, 8);
}

}  // namespace
