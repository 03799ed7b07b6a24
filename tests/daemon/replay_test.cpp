// SPDX-License-Identifier: Apache-2.0
// navd --replay end to end, without real time: the simulator's wire bytes (navsim export --wire)
// are written into a recording with the receive stamps a real vehicle would give them (each
// message after its time of validity), then navd replays it through its sensor channels, clock
// model and navigation engine. Asserted: the replay aligns and navigates within the sigma it
// claims, two replays give byte-identical NMEA and summaries, every NMEA sentence is checked and
// at most 82 bytes, and a damaged log replays up to the damage and says where.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>

#include "daemon/app/start_marker.hpp"
#include "daemon/record/recorder.hpp"
#include "nav/config.hpp"
#include "process_util.hpp"
#include "wire_timeline.hpp"

namespace {

using navd_test::read_file;
using navd_test::run_command;
using navd_test::TempDir;

class Replay : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new TempDir();
    const std::string streams = *dir_ / "streams";
    const std::string cmd = std::string(NAVSIM_EXE) + " export --trajectory traj03 --seed 3 --duration-s 420 --gnss-velocity on --wire --out " +
                            streams + " > /dev/null";
    ASSERT_EQ(run_command(cmd), 0) << cmd;
    const std::vector<navd_test::WireChunk> chunks = navd_test::wire_timeline(streams);

    navd::RecordingOptions ro;
    ro.max_file_bytes = 1ull << 20;  // several files: the replay crosses file boundaries
    navd::record::Recorder rec(ro);
    navd::record::LogHeader h;
    h.navd_version = "test";
    h.config_text = navd_test::kWireNavdConfig;
    h.sources = {{0, "imu", "imu", "kvh1750"}, {1, "gnss", "gnss", "nmea"}, {2, "dvl", "dvl", "wl-dvl"},
                 {3, "depth", "depth", "prvat"}};
    ASSERT_TRUE(rec.open(*dir_ / "log", h));
    nav::DvlCalibration cal;  // the sim's default mounting is perfect: start from zero, 1 deg prior
    cal.sigma_misalignment_rad = Eigen::Vector3d::Constant(1.0 * nav::kDegToRad);
    cal.sigma_scale_factor = 0.005;
    rec.write_marker(0xFFFF, navd_test::kWireMonoOrigin, navd::start_marker(cal));
    for (const navd_test::WireChunk& c : chunks)
      rec.write_chunk(c.source, c.t_ns,
                      std::span<const std::uint8_t>(reinterpret_cast<const std::uint8_t*>(c.bytes.data()), c.bytes.size()));
    rec.close();
    std::istringstream truth(read_file(streams + "/truth.csv"));
    std::string line, last;
    while (std::getline(truth, line))
      if (!line.empty()) last = line;
    std::stringstream ss(last);
    for (std::string f; std::getline(ss, f, ',');) truth_end_.push_back(f);
  }
  static void TearDownTestSuite() {
    delete dir_;
    dir_ = nullptr;
  }

  static int replay(const std::string& log, const std::string& tag) {
    return run_command(std::string(NAVD_EXE) + " --replay " + log + " --nmea-out " + (*dir_ / (tag + ".nmea")) +
                       " --json-out " + (*dir_ / (tag + ".json")) + " 2> " + (*dir_ / (tag + ".err")));
  }

  static TempDir* dir_;
  static std::vector<std::string> truth_end_;
};

TempDir* Replay::dir_ = nullptr;
std::vector<std::string> Replay::truth_end_;

TEST_F(Replay, NavigatesWithinItsSigmaAndIsDeterministic) {
  ASSERT_EQ(replay(*dir_ / "log", "a"), 0) << read_file(*dir_ / "a.err");
  ASSERT_EQ(replay(*dir_ / "log", "b"), 0) << read_file(*dir_ / "b.err");
  const std::string a = read_file(*dir_ / "a.nmea"), b = read_file(*dir_ / "b.nmea");
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "two replays of the same log must give byte-identical NMEA";
  EXPECT_EQ(read_file(*dir_ / "a.json"), read_file(*dir_ / "b.json"));

  const nlohmann::json j = nlohmann::json::parse(read_file(*dir_ / "a.json"));
  const auto& f = j.at("final");
  EXPECT_EQ(f.at("phase"), "navigating");
  EXPECT_EQ(f.at("mode"), "navigating");
  EXPECT_TRUE(j.at("damage").empty());
  // Horizontal error against the truth at the end, within 3 sigma of what navd claims (+0.5 m for
  // the truth row's time being up to one IMU step from the solution's).
  const double lat = f.at("position").at("lat_deg").get<double>(), lon = f.at("position").at("lon_deg").get<double>();
  const double dn = (lat - std::stod(truth_end_[1])) * nav::kDegToRad * 6.371e6;
  const double de = (lon - std::stod(truth_end_[2])) * nav::kDegToRad * 6.371e6 * std::cos(lat * nav::kDegToRad);
  const auto& sig = f.at("sigma_position_ned_m");
  EXPECT_LT(std::fabs(dn), 3 * sig.at(0).get<double>() + 0.5) << "north error " << dn;
  EXPECT_LT(std::fabs(de), 3 * sig.at(1).get<double>() + 0.5) << "east error " << de;

  // Strict in what we send: every sentence checksummed, at most 82 bytes with CR LF.
  std::istringstream in(a);
  std::string s;
  std::size_t n = 0;
  while (std::getline(in, s)) {
    ASSERT_FALSE(s.empty());
    ASSERT_EQ(s.back(), '\r');
    ASSERT_LE(s.size() + 1, 82u) << s;
    const auto star = s.find('*');
    ASSERT_NE(star, std::string::npos) << s;
    unsigned sum = 0;
    for (std::size_t i = 1; i < star; ++i) sum ^= static_cast<unsigned char>(s[i]);
    EXPECT_EQ(std::stoul(s.substr(star + 1, 2), nullptr, 16), sum) << s;
    ++n;
  }
  EXPECT_GT(n, 1000u);
}

TEST_F(Replay, DamagedLogReplaysUpToTheDamageAndSaysWhere) {
  // Flip one byte in the middle of the first file.
  std::vector<std::string> files;
  for (const auto& e : std::filesystem::directory_iterator(*dir_ / "log")) files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 2u) << "the recording should have rotated";
  const std::string damaged = *dir_ / "damaged";
  std::filesystem::create_directories(damaged);
  for (const auto& f : files) std::filesystem::copy(f, damaged);
  const std::string first = damaged + "/" + std::filesystem::path(files[0]).filename().string();
  std::string bytes = read_file(first);
  bytes[bytes.size() / 2] ^= 0x5A;
  std::ofstream(first, std::ios::binary | std::ios::trunc) << bytes;
  ASSERT_EQ(replay(damaged, "d"), 0) << read_file(*dir_ / "d.err");
  const nlohmann::json j = nlohmann::json::parse(read_file(*dir_ / "d.json"));
  ASSERT_EQ(j.at("damage").size(), 1u);
  EXPECT_NE(j.at("damage")[0].get<std::string>().find(std::filesystem::path(first).filename().string()), std::string::npos);
  EXPECT_NE(read_file(*dir_ / "d.err").find("CRC"), std::string::npos) << read_file(*dir_ / "d.err");
  EXPECT_GT(j.at("records").get<std::uint64_t>(), 1000u);  // everything before the damage and the later files
}

TEST_F(Replay, UnreadableInputIsAnErrorNotACrash) {
  const std::string junk = *dir_ / "junk.navlog";
  std::ofstream(junk) << "this is not a navd log";
  EXPECT_EQ(replay(junk, "j"), 1);
  EXPECT_EQ(replay(*dir_ / "missing.navlog", "m"), 1);
}

}  // namespace
