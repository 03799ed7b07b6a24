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
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "daemon/record/log_reader.hpp"
#include "e2e_system.hpp"

namespace {

using namespace navd_e2e;

// 20x: this test asserts that the replay reproduces the live run, not the calibration's accuracy
// (which slips at 20x on a loaded machine, e2e_calibration_test.cpp); the manager still
// converges, and the ~600 simulated s take ~30 s of wall time.
constexpr double kSpeed = 20.0;
constexpr double kMooredS = 120.0;  // gyrocompassing, then the figure-eight
// The reconnect test: the emulated faults (fault durations, navd's back-off) are in simulated
// seconds, as in e2e_faults_test.cpp.
constexpr double kReconnectSpeed = 10.0;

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

std::uint64_t u64(const json& j, const std::string& key) { return j.value(key, std::uint64_t{0}); }
std::uint64_t reopens(const json& st, const std::string& sensor) { return u64(entry(st, "sensors", "name", sensor), "reopens"); }

/// The live NMEA capture without its first and last sentences, which the connection's start and
/// the stop may cut.
std::string whole_sentences(const std::string& captured) {
  const auto first = captured.find("\r\n");
  const auto last = captured.rfind("\r\n", captured.size() < 3 ? 0 : captured.size() - 3);
  if (first == std::string::npos || last == std::string::npos || last <= first) return "";
  return captured.substr(first + 2, last - first);
}

/// Waits, after the emulator stopped, until navd has stepped every sample it received: the IMU
/// stream is no longer open and two statuses a poll apart have stepped the same samples.
std::optional<json> settled_status(System& sys) {
  std::optional<json> prev, cur;
  const bool ok = poll_until(
      [&] {
        prev = cur;
        cur = sys.status();
        return prev && cur && entry(*cur, "sensors", "name", "imu").value("state", "") != "open" &&
               (*prev)["counters"].value("imu_samples", -1) == (*cur)["counters"].value("imu_samples", -2);
      },
      30s);
  return ok ? cur : std::nullopt;
}

// The DVL's TCP server stops and listens again, and the IMU's pty is closed and comes back,
// each once between messages and once inside one (sim/emulate/control_command.hpp: close, cut),
// while navd navigates and records: each reopen is recorded as a stream break where it happened,
// and the cut message is dropped there, never glued to the new stream's bytes; so the replay
// takes the same decisions (every DVL report accepted or refused alike, the same
// IMU samples, the same solution) and composes the live NMEA byte for byte.
TEST(E2eReplay, ReplayReproducesTheLiveRunAcrossDvlReconnectAndImuPtyReopen) {
  System sys({kReconnectSpeed, 0.0, {}, kQuickAlignmentHeadingSigmaDeg});
  ASSERT_TRUE(sys.start_emulator()) << sys.logs();
  ASSERT_TRUE(enable_recording_on_boot(sys.config_path())) << navd_test::read_file(sys.config_path());
  ASSERT_TRUE(sys.start_navd()) << sys.logs();
  const int port = sys.nmea_port();
  ASSERT_GT(port, 0) << sys.logs();
  TcpCapture live(port);

  const auto nav = sys.wait_mode({"navigating"}, 120s);
  ASSERT_TRUE(nav && nav->value("mode", "") == "navigating") << sys.logs();
  const auto before = status_after(sys, *nav, 10.0);
  ASSERT_TRUE(before) << sys.logs();

  // Each fault, then navd's reopen of that stream and a few simulated seconds on the new one.
  // "close" ends the stream between messages, "cut" inside one (its head sent, then the close).
  std::optional<json> at = before;
  for (const auto& [fault, sensor] : std::vector<std::pair<std::string, std::string>>{
           {"close dvl 5", "dvl"}, {"close imu 2", "imu"}, {"cut dvl 5", "dvl"}, {"cut imu 2", "imu"}}) {
    const std::uint64_t opened = reopens(*at, sensor);
    send_fault(sys, fault);
    std::optional<json> back;
    poll_until(
        [&] {
          back = sys.status();
          return back && reopens(*back, sensor) > opened &&
                 entry(*back, "sensors", "name", sensor).value("state", "") == "open";
        },
        60s);
    ASSERT_TRUE(back && reopens(*back, sensor) > opened) << fault << ": no reopen\n" << sys.logs();
    // Whatever the filter makes of the gap (right after an IMU gap it may be free_inertial for
    // a while: E2eFaults is about that), the replay must make the same of it.
    at = status_after(sys, *back, 5.0);
    ASSERT_TRUE(at) << sys.logs();
  }

  // The cuts were made inside a message (the emulator says where).
  const std::string emulator_log = navd_test::read_file(sys.log_path("emulator.err"));
  EXPECT_NE(emulator_log.find("dvl cut after"), std::string::npos) << emulator_log;
  EXPECT_NE(emulator_log.find("imu cut after"), std::string::npos) << emulator_log;

  // The vehicle stops sending; navd steps what it has, and that state is the live run's last.
  sys.emulator().signal(SIGTERM);
  ASSERT_TRUE(sys.emulator().wait_exit(std::chrono::seconds(30))) << sys.logs();
  const auto last = settled_status(sys);
  ASSERT_TRUE(last) << sys.logs();
  sys.navd().signal(SIGTERM);
  ASSERT_TRUE(sys.navd().wait_exit(std::chrono::seconds(10))) << sys.logs();
  live.stop();

  const std::string nmea_out = sys.dir() + "/reconnect.nmea", json_out = sys.dir() + "/reconnect.json";
  std::string replay_log;
  ASSERT_EQ(navd_test::run_command(std::string(NAVD_EXE) + " --replay " + sys.dir() + "/recordings --speed max --nmea-out " +
                                       nmea_out + " --json-out " + json_out + " 2>&1",
                                   &replay_log),
            0)
      << replay_log;
  const json summary = json::parse(navd_test::read_file(json_out));
  EXPECT_TRUE(summary["damage"].empty()) << summary["damage"].dump();
  const json& fin = summary["final"];

  // Every reopen navd counted is in the recording as a break of that stream.
  std::uint64_t live_reopens = 0;
  for (const json& s : (*last)["sensors"]) live_reopens += u64(s, "reopens");
  std::printf("[reconnect] reopens dvl %llu imu %llu (all sensors %llu), breaks replayed %llu; IMU samples live %llu "
              "replay %llu; DVL accepted live %llu replay %llu, rejected live %llu replay %llu\n",
              static_cast<unsigned long long>(reopens(*last, "dvl")), static_cast<unsigned long long>(reopens(*last, "imu")),
              static_cast<unsigned long long>(live_reopens), static_cast<unsigned long long>(u64(summary, "stream_breaks")),
              static_cast<unsigned long long>(u64((*last)["counters"], "imu_samples")),
              static_cast<unsigned long long>(u64(fin["counters"], "imu_samples")),
              static_cast<unsigned long long>(u64(entry(*last, "aiding", "kind", "dvl"), "accepted")),
              static_cast<unsigned long long>(u64(entry(fin, "aiding", "kind", "dvl"), "accepted")),
              static_cast<unsigned long long>(u64(entry(*last, "aiding", "kind", "dvl"), "rejected")),
              static_cast<unsigned long long>(u64(entry(fin, "aiding", "kind", "dvl"), "rejected")));
  std::printf("[reconnect] live rejects: dvl %s, imu %s\n", entry(*last, "sensors", "name", "dvl")["rejects"].dump().c_str(),
              entry(*last, "sensors", "name", "imu")["rejects"].dump().c_str());
  EXPECT_GE(reopens(*last, "dvl"), 2u);
  EXPECT_GE(reopens(*last, "imu"), 2u);
  EXPECT_EQ(u64(summary, "stream_breaks"), live_reopens);

  // The same decisions: the IMU samples stepped and refused, every aiding kind's accepted and
  // rejected updates and its last verdict, the calibration, the final solution.
  EXPECT_EQ(u64((*last)["counters"], "imu_samples"), u64(fin["counters"], "imu_samples"));
  EXPECT_EQ(u64((*last)["counters"], "imu_rejected"), u64(fin["counters"], "imu_rejected"));
  EXPECT_EQ(u64((*last)["counters"], "imu_queue_overflows"), 0u) << "a live sample lost in navd's queue";
  EXPECT_EQ(u64((*last)["counters"], "aiding_queue_overflows"), 0u);
  EXPECT_EQ((*last)["aiding"].dump(), fin["aiding"].dump());
  // The calibration as the engine holds it; the store's message is navd's (the replay reads no store).
  json live_cal = (*last)["calibration"], replay_cal = fin["calibration"];
  live_cal.erase("store");
  replay_cal.erase("store");
  EXPECT_EQ(live_cal.dump(), replay_cal.dump());
  EXPECT_EQ((*last)["t_s"].dump(), fin["t_s"].dump());
  EXPECT_EQ((*last)["position"].dump(), fin["position"].dump());
  EXPECT_EQ((*last)["sigma_position_ned_m"].dump(), fin["sigma_position_ned_m"].dump());

  // The live NMEA, from before the first fault to the stop, is one piece of the replay's.
  const std::string whole = whole_sentences(live.text());
  const std::string replay = navd_test::read_file(nmea_out);
  ASSERT_GT(count_lines(whole), 1000u) << "live capture too short";
  EXPECT_NE(replay.find(whole), std::string::npos)
      << "live NMEA is not a piece of the replay's; live " << count_lines(whole) << " lines, replay "
      << count_lines(replay) << " lines";
}


/// Per recording file, how much later than its neighbours an IMU byte was stamped: each chunk's
/// receive stamp minus the time the emulator sent its last complete frame (frames counted from
/// the file's first IMU byte, one every imu_period_ns), max - min over the file. A thread that
/// stamps the bytes and waits meanwhile (for a disk) stamps the bytes that queued up late by
/// that wait; scheduling alone moves them by a few ms.
std::vector<double> imu_stamp_spread_s(const std::string& dir, std::int64_t imu_period_ns) {
  constexpr std::size_t kFrameBytes = 36;  // KVH 1750 format A (drivers/kvh/kvh_types.hpp)
  std::vector<double> out;
  for (const std::string& file : navd::record::list_log_files(dir)) {
    navd::record::LogReader reader({file});
    std::optional<std::uint16_t> imu;
    std::uint64_t bytes = 0;
    std::int64_t lo = INT64_MAX, hi = INT64_MIN;
    for (auto e = reader.next(); e; e = reader.next()) {
      if (!imu && reader.header())
        for (const auto& src : reader.header()->sources)
          if (src.name == "imu") imu = src.id;
      if (!imu || e->record.type != navd::record::RecordType::raw_chunk || e->record.source != *imu) continue;
      bytes += e->record.payload.size();
      const auto frames = static_cast<std::int64_t>(bytes / kFrameBytes);
      const std::int64_t late = e->record.t_mono_ns - frames * imu_period_ns;
      lo = std::min(lo, late);
      hi = std::max(hi, late);
    }
    if (hi >= lo) out.push_back(static_cast<double>(hi - lo) * 1e-9);
  }
  return out;
}

// A slow disk (every fsync takes 500 ms of wall time: slow_fsync_preload.cpp) under a running
// navd whose recording is stopped and started again three times (each stop ends a file with its
// fsync) and renewed by SIGHUP, and whose calibration store is saved: the thread that stamps the sensor bytes never waits for the
// disk, so no IMU byte is stamped late by it and no sample is declared lost.
TEST(E2eReplay, SlowDiskMovesNoImuStampAndLosesNoSample) {
  System sys({kReconnectSpeed, 0.0, {}, kQuickAlignmentHeadingSigmaDeg});
  ASSERT_TRUE(sys.start_emulator()) << sys.logs();
  ASSERT_TRUE(enable_recording_on_boot(sys.config_path())) << navd_test::read_file(sys.config_path());
  ::setenv("LD_PRELOAD", SLOW_FSYNC_SO, 1);  // navd only: the emulator runs already
  const bool started = sys.start_navd();
  ::unsetenv("LD_PRELOAD");
  ASSERT_TRUE(started) << sys.logs();
  std::optional<json> before;
  poll_until(
      [&] {
        before = sys.status();
        return before && u64(entry(*before, "sensors", "name", "imu"), "messages") > 500;
      },
      60s);
  ASSERT_TRUE(before && u64(entry(*before, "sensors", "name", "imu"), "messages") > 500) << sys.logs();
  for (int i = 0; i < 3; ++i) {
    const std::string stopped = navctl(sys, "record stop");
    const std::string again = navctl(sys, "record start");
    ASSERT_NE(again.find("\"recording\":true"), std::string::npos) << stopped << again << sys.logs();
  }
  sys.navd().signal(SIGHUP);  // a new recording file (the old one ended with its fsync)
  // The calibration store saved (its file's and its directory's fsync) while recording.
  const std::string set = navctl(sys, "calibration set --misalignment-deg 0.1 0.2 0.3 --scale-factor 0.001");
  EXPECT_NE(set.find("done"), std::string::npos) << set;
  const auto after = status_after(sys, *before, 10.0);
  ASSERT_TRUE(after) << sys.logs();
  sys.navd().signal(SIGTERM);
  ASSERT_TRUE(sys.navd().wait_exit(std::chrono::seconds(30))) << sys.logs();

  const std::string navd_log = navd_test::read_file(sys.log_path("navd.err"));
  std::size_t slow = 0;
  for (std::size_t at = navd_log.find("slow_fsync_preload:"); at != std::string::npos;
       at = navd_log.find("slow_fsync_preload:", at + 1))
    ++slow;
  EXPECT_GE(slow, 6u) << "the disk was not slow: every file ends with an fsync, the store has two\n" << navd_log;

  const json& ts0 = (*before)["time_sync"];
  const json& ts1 = (*after)["time_sync"];
  EXPECT_EQ(u64(ts1, "imu_lost_samples"), u64(ts0, "imu_lost_samples")) << ts1.dump();
  EXPECT_EQ(u64(ts1, "imu_gaps"), u64(ts0, "imu_gaps")) << ts1.dump();
  EXPECT_EQ(u64((*after)["counters"], "imu_queue_overflows"), 0u);

  // The emulator's IMU runs at 100 Hz of simulated time, the stamps' time base.
  const std::vector<double> spread = imu_stamp_spread_s(sys.dir() + "/recordings", 10'000'000);
  std::printf("[slow disk] %zu delayed fsyncs; files %zu; IMU stamp spread per file (simulated s at %gx):", slow,
              spread.size(), kReconnectSpeed);
  for (double s : spread) std::printf(" %.3f", s);
  std::printf("\n");
  ASSERT_GE(spread.size(), 5u) << "the boot file, three restarts and the SIGHUP's";
  // Half the injected 500 ms: a wait for the disk shows as all of it, a busy scheduler as ms.
  const double bound_s = 0.25 * kReconnectSpeed;
  for (std::size_t i = 0; i < spread.size(); ++i) EXPECT_LT(spread[i], bound_s) << "file " << i;
}

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

/// Seconds of the day of an ISO UTC ("...T12:34:56.789Z"), -1 when not one.
double day_s(const std::string& iso) {
  int h = 0, m = 0;
  double sec = 0;
  const auto t = iso.find('T');
  if (t == std::string::npos || std::sscanf(iso.c_str() + t + 1, "%d:%d:%lf", &h, &m, &sec) != 3) return -1;
  return h * 3600.0 + m * 60.0 + sec;
}

struct Gga {
  double day_s = -1, lat_deg = 0, lon_deg = 0;
  int quality = 0;
};

std::vector<Gga> ggas(const std::string& nmea) {
  std::vector<Gga> out;
  std::istringstream in(nmea);
  for (std::string s; std::getline(in, s);) {
    if (s.size() < 7 || s.compare(3, 4, "GGA,") != 0) continue;
    std::vector<std::string> f;
    std::stringstream ss(s);
    for (std::string x; std::getline(ss, x, ',');) f.push_back(x);
    if (f.size() < 7 || f[1].size() < 6) continue;
    Gga g;
    g.day_s = std::stod(f[1].substr(0, 2)) * 3600 + std::stod(f[1].substr(2, 2)) * 60 + std::stod(f[1].substr(4));
    g.quality = f[6].empty() ? 0 : std::stoi(f[6]);
    if (g.quality > 0 && f[2].size() > 2 && f[4].size() > 3) {
      g.lat_deg = (std::stod(f[2].substr(0, 2)) + std::stod(f[2].substr(2)) / 60) * (f[3] == "S" ? -1 : 1);
      g.lon_deg = (std::stod(f[4].substr(0, 3)) + std::stod(f[4].substr(3)) / 60) * (f[5] == "W" ? -1 : 1);
    }
    out.push_back(g);
  }
  return out;
}

// `navctl record start` while navd navigates: the new file begins with the filter's checkpoint,
// and its replay alone gives GGA with a fix from its first seconds (not after an alignment: the
// moored gyrocompassing takes minutes) and the live run's position.
TEST(E2eReplay, RecordingStartedMidRunReplaysWithoutAligningAgain) {
  System sys({kSpeed, kMooredS, {}});
  ASSERT_TRUE(sys.start_emulator()) << sys.logs();
  ASSERT_TRUE(sys.start_navd()) << sys.logs();
  const auto nav = sys.wait_mode({"navigating"}, std::chrono::milliseconds(static_cast<int>((kMooredS + 200) / kSpeed * 1000) + 30'000));
  ASSERT_TRUE(nav && nav->value("mode", "") == "navigating") << sys.logs();
  const auto settled = status_after(sys, *nav, 10.0);
  ASSERT_TRUE(settled) << sys.logs();
  navctl(sys, "record stop");
  const std::string started = navctl(sys, "record start");
  const auto at_start = sys.status();
  ASSERT_TRUE(at_start) << sys.logs();
  const std::string file = (*at_start)["recording"].value("file", "");
  ASSERT_FALSE(file.empty()) << started << at_start->dump();
  const auto live = status_after(sys, *at_start, 30.0);
  ASSERT_TRUE(live) << sys.logs();
  sys.navd().signal(SIGTERM);
  ASSERT_TRUE(sys.navd().wait_exit(std::chrono::seconds(10))) << sys.logs();

  const std::string nmea_out = sys.dir() + "/midrun.nmea", json_out = sys.dir() + "/midrun.json";
  std::string replay_log;
  ASSERT_EQ(navd_test::run_command(std::string(NAVD_EXE) + " --replay " + file + " --speed max --nmea-out " + nmea_out +
                                       " --json-out " + json_out + " 2>&1",
                                   &replay_log),
            0)
      << replay_log;
  // The exact checkpoint (state marker version 2), not the nominal-state fallback.
  EXPECT_NE(replay_log.find("continuing from the recording's checkpoint (its exact state)"), std::string::npos)
      << replay_log << sys.logs();
  const json summary = json::parse(navd_test::read_file(json_out));
  EXPECT_EQ(summary["final"].value("phase", ""), "navigating");
  const std::vector<Gga> g = ggas(navd_test::read_file(nmea_out));
  const auto fixed = std::find_if(g.begin(), g.end(), [](const Gga& x) { return x.quality > 0; });
  ASSERT_NE(fixed, g.end()) << "no GGA with a fix in the mid-run file's replay";
  const double start_s = day_s(at_start->value("utc", ""));
  EXPECT_LT(fixed->day_s - start_s, 3.0) << "first GGA with a fix " << fixed->day_s << " s of the day, recording from " << start_s;

  // Beside the live solution at its UTC: the GGA nearest in time (1 Hz here), within 3 of the live
  // horizontal sigmas plus the vehicle's motion in half a second (moored: < 1 m).
  const double live_s = day_s(live->value("utc", ""));
  const auto near = std::min_element(g.begin(), g.end(), [&](const Gga& a, const Gga& b) {
    return std::fabs(a.day_s - live_s) < std::fabs(b.day_s - live_s);
  });
  ASSERT_LT(std::fabs(near->day_s - live_s), 1.0);
  ASSERT_GT(near->quality, 0);
  const double lat = (*live)["position"]["lat_deg"].get<double>(), lon = (*live)["position"]["lon_deg"].get<double>();
  const double dn = (near->lat_deg - lat) * kDegToRad * 6.371e6;
  const double de = (near->lon_deg - lon) * kDegToRad * 6.371e6 * std::cos(lat * kDegToRad);
  const auto& sig = (*live)["sigma_position_ned_m"];
  EXPECT_LT(std::hypot(dn, de), 3 * std::hypot(sig[0].get<double>(), sig[1].get<double>()) + 1.0)
      << "replay " << near->lat_deg << "," << near->lon_deg << " live " << lat << "," << lon;
}

}  // namespace
