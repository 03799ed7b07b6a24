// SPDX-License-Identifier: Apache-2.0
// Our NMEA output checked by a real client: gpsd's `gpsdecode` (package
// gpsd-clients; scripts/setup-deps.sh installs it). Several epochs of
// GGA+RMC+VTG+HDT+ZDA+GST with a real date are encoded, fed to gpsdecode,
// and its JSON (TPV, GST, ATT) is compared with what we encoded.
// Skips only when the gpsdecode binary is absent. $PASHR is not checked here:
// gpsd 3.22 (Debian 12) never reports PASHR attitude (protocols.md).
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>

#include "drivers/nmea/encoder.hpp"

namespace fs = std::filesystem;
using namespace drivers::nmea;

namespace {

std::string find_in_path(const char* name) {
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    const fs::path p = fs::path(dir) / name;
    if (::access(p.c_str(), X_OK) == 0) return p.string();
  }
  return {};
}

struct Epoch {
  std::string time;  // "HH:MM:SS.000"
  Gga gga;
  Rmc rmc;
  Vtg vtg;
  Hdt hdt;
  Gst gst;
};

TEST(Gpsdecode, AcceptsOurSentencesAndAgrees) {
  const std::string gpsdecode = find_in_path("gpsdecode");
  if (gpsdecode.empty()) GTEST_SKIP() << "gpsdecode not installed (scripts/setup-deps.sh installs gpsd-clients)";

  std::mt19937_64 rng(4);
  auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  std::vector<Epoch> epochs;
  std::string text;
  const Date date{2025, 6, 17};
  for (int k = 0; k < 30; ++k) {
    Epoch e;
    const std::int64_t s = 10 * 3600 + 15 * 60 + k;
    char buf[32];
    std::snprintf(buf, sizeof buf, "%02lld:%02lld:%02lld.000", static_cast<long long>(s / 3600),
                  static_cast<long long>(s / 60 % 60), static_cast<long long>(s % 60));
    e.time = buf;
    const TimeOfDay t{s * 1'000'000'000LL};
    LatLon p{U(-80, 80), U(-180, 180)};
    if (k == 3) p = {59.99999999, -0.00000001};  // 6000.00000,N / 00000.00000,W
    if (k == 4) p = {-59.9999999, 179.9999999};
    e.gga.utc = t;
    e.gga.position = p;
    e.gga.fix_quality = 6;  // dead reckoning: what navd sends without GNSS
    e.gga.satellites = 0;
    e.gga.hdop = 1.0;
    e.gga.alt_msl_m = U(-500, 0);
    e.gga.geoid_sep_m = U(-50, 50);
    e.rmc.utc = t;
    e.rmc.valid = true;
    e.rmc.position = p;
    e.rmc.speed_mps = U(0, 5);
    e.rmc.course_deg = U(0, 359);
    e.rmc.date = date;
    e.rmc.mode = 'E';
    e.vtg.course_true_deg = e.rmc.course_deg;
    e.vtg.speed_mps = e.rmc.speed_mps;
    e.vtg.mode = 'E';
    e.hdt.heading_deg = U(0, 359);
    e.gst.utc = t;
    e.gst.rms_m = U(0, 3);
    e.gst.sigma_major_m = U(1, 3);
    e.gst.sigma_minor_m = U(0, 1);
    e.gst.orientation_deg = U(0, 180);
    e.gst.sigma_lat_m = U(0, 3);
    e.gst.sigma_lon_m = U(0, 3);
    e.gst.sigma_alt_m = U(0, 5);
    Zda z;
    z.utc = t;
    z.date = date;
    z.zone_hours = 0;
    z.zone_minutes = 0;
    for (const Encoded& enc : {encode(e.gga), encode(e.rmc), encode(e.vtg), encode(e.hdt),
                               encode(z), encode(e.gst)}) {
      ASSERT_TRUE(enc.ok());
      text += enc.text();
    }
    epochs.push_back(e);
  }

  char in_path[] = "/tmp/navd_gpsdecode_inXXXXXX";
  const int fd = ::mkstemp(in_path);
  ASSERT_GE(fd, 0);
  ASSERT_EQ(::write(fd, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  ::close(fd);
  const std::string out_path = std::string(in_path) + ".json";
  const std::string cmd = "'" + gpsdecode + "' < '" + in_path + "' > '" + out_path + "' 2>/dev/null";
  const int rc = std::system(cmd.c_str());
  ASSERT_EQ(rc, 0) << cmd;

  std::map<std::string, const Epoch*> by_time;
  for (const auto& e : epochs) by_time["2025-06-17T" + e.time + "Z"] = &e;
  std::ifstream out(out_path);
  std::string line;
  int tpv = 0, gst = 0, att = 0;
  while (std::getline(out, line)) {
    const auto j = nlohmann::json::parse(line, nullptr, false);
    ASSERT_TRUE(j.is_object()) << line;
    const std::string cls = j.value("class", "");
    if (cls == "ATT") {
      ASSERT_LT(static_cast<std::size_t>(att), epochs.size());
      EXPECT_NEAR(j["heading"].get<double>(), *epochs[att].hdt.heading_deg, 0.0051);
      ++att;
      continue;
    }
    if (!j.contains("time")) continue;
    const auto it = by_time.find(j["time"].get<std::string>());
    ASSERT_NE(it, by_time.end()) << "gpsd reported a time we never sent: " << line;
    const Epoch& e = *it->second;
    if (cls == "TPV") {
      ++tpv;
      EXPECT_EQ(j.value("mode", 0), 3) << line;
      // Our text has 1e-5 minute resolution: 1.7e-7 deg.
      EXPECT_NEAR(j["lat"].get<double>(), e.gga.position->lat_deg, 0.5e-5 / 60 + 1e-9) << line;
      EXPECT_NEAR(j["lon"].get<double>(), e.gga.position->lon_deg, 0.5e-5 / 60 + 1e-9) << line;
      EXPECT_NEAR(j["altMSL"].get<double>(), *e.gga.alt_msl_m, 0.0051) << line;
      EXPECT_NEAR(j["speed"].get<double>(), *e.rmc.speed_mps, 0.005 * kKnotToMps + 0.0006) << line;
      EXPECT_NEAR(j["track"].get<double>(), *e.rmc.course_deg, 0.0051) << line;
    } else if (cls == "GST") {
      ++gst;
      EXPECT_NEAR(j["rms"].get<double>(), *e.gst.rms_m, 0.0051);
      EXPECT_NEAR(j["major"].get<double>(), *e.gst.sigma_major_m, 0.0051);
      EXPECT_NEAR(j["minor"].get<double>(), *e.gst.sigma_minor_m, 0.0051);
      EXPECT_NEAR(j["orient"].get<double>(), *e.gst.orientation_deg, 0.0051);
      EXPECT_NEAR(j["lat"].get<double>(), *e.gst.sigma_lat_m, 0.0051);
      EXPECT_NEAR(j["lon"].get<double>(), *e.gst.sigma_lon_m, 0.0051);
      EXPECT_NEAR(j["alt"].get<double>(), *e.gst.sigma_alt_m, 0.0051);
    }
  }
  std::remove(in_path);
  std::remove(out_path.c_str());
  std::printf("[ gpsdecode ] TPV=%d GST=%d ATT=%d checked\n", tpv, gst, att);
  EXPECT_GE(tpv, 25);
  EXPECT_EQ(gst, 30);
  EXPECT_EQ(att, 30);
}

}  // namespace
