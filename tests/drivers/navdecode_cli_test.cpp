// SPDX-License-Identifier: Apache-2.0
// navdecode CLI contract: keys, one JSON object per line, final stats line,
// exit status 0 on any input (garbage included), 1 for an unreadable file,
// non-zero for a bad command line or an unknown protocol.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <array>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <sys/wait.h>
#include <vector>

#ifndef NAVDECODE_BIN
#error "NAVDECODE_BIN must be defined"
#endif

namespace {

struct Result {
  int status = -1;
  std::vector<nlohmann::json> lines;
  std::string raw;
};

Result run(const std::string& args) {
  Result r;
  const std::string cmd = std::string("'") + NAVDECODE_BIN + "' " + args + " 2>/dev/null";
  FILE* p = ::popen(cmd.c_str(), "r");
  if (!p) return r;
  std::array<char, 4096> buf{};
  std::size_t n;
  while ((n = std::fread(buf.data(), 1, buf.size(), p)) > 0) r.raw.append(buf.data(), n);
  const int st = ::pclose(p);
  r.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
  std::size_t b = 0;
  while (b < r.raw.size()) {
    std::size_t e = r.raw.find('\n', b);
    if (e == std::string::npos) e = r.raw.size();
    r.lines.push_back(nlohmann::json::parse(r.raw.substr(b, e - b), nullptr, false));
    b = e + 1;
  }
  return r;
}

std::string temp_file(const std::string& content) {
  char path[] = "/tmp/navdecode_testXXXXXX";
  const int fd = ::mkstemp(path);
  FILE* f = ::fdopen(fd, "wb");
  std::fwrite(content.data(), 1, content.size(), f);
  std::fclose(f);
  return path;
}

TEST(Navdecode, NmeaFixtureKeys) {
  const Result r = run("--protocol nmea --chunk 7 '" NAVD_GPSD_NMEA_DIR "/nmea-fuzzy-cases.log'");
  ASSERT_EQ(r.status, 0);
  ASSERT_GE(r.lines.size(), 29u);
  int gga = 0, rmc = 0;
  for (std::size_t i = 0; i + 1 < r.lines.size(); ++i) {
    const auto& j = r.lines[i];
    ASSERT_TRUE(j.is_object());
    ASSERT_TRUE(j.contains("type"));
    ASSERT_TRUE(j.contains("talker"));
    ASSERT_TRUE(j.contains("sentence"));
    EXPECT_EQ(j["sentence"].get<std::string>().find('\r'), std::string::npos);
    if (j["type"] == "GGA") {
      ++gga;
      for (const char* k : {"lat_deg", "lon_deg", "fix_quality", "alt_msl_m"}) EXPECT_TRUE(j.contains(k)) << k;
    }
    if (j["type"] == "RMC") {
      ++rmc;
      for (const char* k : {"lat_deg", "lon_deg", "valid", "speed_mps", "course_deg"})
        EXPECT_TRUE(j.contains(k)) << k;
    }
  }
  EXPECT_EQ(gga, 14);
  EXPECT_EQ(rmc, 14);
  const auto& s = r.lines.back();
  ASSERT_TRUE(s.contains("stats"));
  EXPECT_EQ(s["stats"]["good"], 28);
  EXPECT_TRUE(s["stats"].contains("bad_checksum"));
  EXPECT_EQ(s["stats"]["garbage"], 1);  // the '#' comment block
}

TEST(Navdecode, LatLonKeepsEveryDigit) {
  const Result r = run("-p nmea '" NAVD_GPSD_NMEA_DIR "/nmea-fuzzy-cases.log'");
  ASSERT_EQ(r.status, 0);
  // 4134.49821229' N = 41.574970204833... (exact rational, shortest round trip).
  EXPECT_DOUBLE_EQ(r.lines[0]["lat_deg"].get<double>(), 249449821229.0 / 6e9);
}

TEST(Navdecode, GarbageExitsZeroForEveryProtocol) {
  std::mt19937 rng(7);
  std::string junk(20000, '\0');
  for (auto& c : junk) c = static_cast<char>(rng());
  junk += "$GPGGA,1*00\r\n{\"type\":\"velocity\"}\n:BI,1\r\n";
  const std::string f = temp_file(junk);
  for (const char* p : {"nmea", "wl-dvl", "wl-dvl-serial", "pd6", "depth-prvat", "depth-keller", "kvh1750"}) {
    const Result r = run(std::string("-p ") + p + " --chunk 3 " + f);
    EXPECT_EQ(r.status, 0) << p;
    ASSERT_FALSE(r.lines.empty()) << p;
    EXPECT_TRUE(r.lines.back().contains("stats")) << p;
  }
  std::remove(f.c_str());
}

TEST(Navdecode, DvlKeys) {
  const std::string f = temp_file(
      R"({"time":1.0,"vx":0.1,"vy":-0.2,"vz":0.03,"fom":0.002,"altitude":2.5,"velocity_valid":true,"status":0,"type":"velocity"})"
      "\n{\"type\":\"position_local\",\"x\":1}\n");
  const Result r = run("-p wl-dvl " + f);
  std::remove(f.c_str());
  ASSERT_EQ(r.status, 0);
  ASSERT_EQ(r.lines.size(), 3u);
  EXPECT_EQ(r.lines[0]["type"], "dvl");
  ASSERT_EQ(r.lines[0]["velocity_mps"].size(), 3u);
  EXPECT_DOUBLE_EQ(r.lines[0]["velocity_mps"][1].get<double>(), -0.2);
  EXPECT_EQ(r.lines[0]["valid"], true);
  EXPECT_EQ(r.lines[1]["type"], "position_local");
  EXPECT_EQ(r.lines[2]["stats"]["good"], 2);
  const std::string g = temp_file(":BS,  -420,  +123, +2000,A\r\n:BI,-32768,  -420, +2000,    +0,V\r\n");
  const Result p = run("-p pd6 " + g);
  std::remove(g.c_str());
  ASSERT_EQ(p.status, 0);
  ASSERT_EQ(p.lines.size(), 3u);
  EXPECT_EQ(p.lines[0]["type"], "dvl");
  EXPECT_EQ(p.lines[1]["valid"], false);
  EXPECT_TRUE(p.lines[1]["velocity_mps"][0].is_null());
}

TEST(Navdecode, EmptyInputAndStdin) {
  const Result r = run("-p nmea - < /dev/null");
  EXPECT_EQ(r.status, 0);
  ASSERT_EQ(r.lines.size(), 1u);
  EXPECT_EQ(r.lines[0]["stats"]["bytes"], 0);
}

TEST(Navdecode, ErrorsAreNonZero) {
  EXPECT_EQ(run("-p nmea /nonexistent/file").status, 1);
  EXPECT_NE(run("-p no-such-protocol /dev/null").status, 0);
  EXPECT_NE(run("/dev/null").status, 0);  // --protocol is required
  EXPECT_EQ(run("-p kvh1750 /dev/null").status, 0);
}

// A real receiver's odd optional fields: the sentence is printed, the dropped
// fields as null, "valid": false where the fix is unusable, and the drops
// counted in stats.field_issues (checksums computed for these sentences).
TEST(Navdecode, NmeaQuirksPrintNullAndInvalid) {
  const std::string f = temp_file(
      "$GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,999.9,E,A*17\r\n"
      "$GPRMC,123519,V,8960.000,N,00000.000,E,,,230394,,,N*6D\r\n"
      "$GPGGA,123519,4807.038,N,36000.000,E,1,08,0.9,545.4,M,46.9,M,,*40\r\n");
  const Result r = run("-p nmea " + f);
  std::remove(f.c_str());
  ASSERT_EQ(r.status, 0);
  ASSERT_EQ(r.lines.size(), 4u);
  EXPECT_TRUE(r.lines[0]["mag_var_deg"].is_null());
  EXPECT_EQ(r.lines[0]["valid"], true);
  EXPECT_DOUBLE_EQ(r.lines[0]["course_deg"].get<double>(), 84.4);
  EXPECT_TRUE(r.lines[1]["lat_deg"].is_null());
  EXPECT_TRUE(r.lines[1]["lon_deg"].is_null());
  EXPECT_EQ(r.lines[1]["valid"], false);
  EXPECT_EQ(r.lines[1]["utc"], "12:35:19.000");
  EXPECT_EQ(r.lines[2]["type"], "GGA");
  EXPECT_EQ(r.lines[2]["valid"], false);
  EXPECT_TRUE(r.lines[2]["lon_deg"].is_null());
  EXPECT_DOUBLE_EQ(r.lines[2]["hdop"].get<double>(), 0.9);
  const auto& st = r.lines[3]["stats"];
  EXPECT_EQ(st["good"], 3);
  EXPECT_EQ(st["field_issues"]["magnetic_variation"]["out_of_range"], 1);
  EXPECT_EQ(st["field_issues"]["position"]["out_of_range"], 2);
}

}  // namespace
