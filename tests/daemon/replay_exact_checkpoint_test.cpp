// SPDX-License-Identifier: Apache-2.0
// A recording cut mid-run (a recording started, a file rotated) whose file carries the exact
// checkpoint (state marker version 2, daemon/app/state_marker.hpp): the replay of that file alone
// continues as the replay of the whole recording does over the same span. The checkpoint is taken
// as the navigation thread takes it (right after an IMU step with nothing held) a few records
// after the cut, so the file's first records are already in it and must be skipped.
//
// The whole recording's replay stands for the live run (replay reproduces live to the last digit,
// replay_test.cpp): the simulator's wire bytes with vehicle-like receive stamps, a calibration
// started after the alignment and running at the cut.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <sstream>
#include <map>
#include <nlohmann/json.hpp>

#include "daemon/app/command_mapping.hpp"
#include "daemon/app/replay.hpp"
#include "daemon/app/start_marker.hpp"
#include "daemon/app/state_marker.hpp"
#include "daemon/core/nav_engine.hpp"
#include "daemon/record/log_reader.hpp"
#include "daemon/record/recorder.hpp"
#include "nav/config.hpp"
#include "process_util.hpp"
#include "wire_timeline.hpp"

namespace {

using navd_test::read_file;
using navd_test::run_command;
using navd_test::TempDir;

navd::record::LogHeader header() {
  navd::record::LogHeader h;
  h.navd_version = "test";
  h.config_text = navd_test::kWireNavdConfig;
  h.sources = {{0, "imu", "imu", "kvh1750"}, {1, "gnss", "gnss", "nmea"}, {2, "dvl", "dvl", "wl-dvl"},
               {3, "depth", "depth", "prvat"}};
  return h;
}

nav::DvlCalibration start_calibration() {
  nav::DvlCalibration cal;
  cal.sigma_misalignment_rad = Eigen::Vector3d::Constant(1.0 * nav::kDegToRad);
  cal.sigma_scale_factor = 0.005;
  return cal;
}

/// What is compared at every IMU instant: the whole solution a survey keeps.
struct Fix {
  std::array<double, 3> position{};
  nav::Vec3 v, rpy, sigma_p, sigma_v, sigma_att;
  nav::DvlCalibration dvl;
  nav::AlignPhase phase = nav::AlignPhase::Uninitialised;
  nav::CalibrationMode mode = nav::CalibrationMode::Navigate;
  double progress = 0;
  std::array<std::uint64_t, nav::kMeasurementKinds> accepted{};  ///< updates of each kind so far
};

std::string accepted_text(const Fix& f) {
  std::string s;
  for (std::size_t k = 0; k < f.accepted.size(); ++k)
    s += std::string(nav::to_string(static_cast<nav::MeasurementKind>(k))) + " " + std::to_string(f.accepted[k]) + " ";
  return s;
}

Fix fix_of(const navd::NavEngine& e) {
  const nav::Solution& s = e.navigator().solution();
  Fix f{{s.position.lat_rad, s.position.lon_rad, s.position.h_m},
             s.velocity_n_mps,
             s.rpy_rad,
             s.sigma_position_ned_m,
             s.sigma_velocity_ned_mps,
             s.sigma_attitude_rad,
             s.dvl,
             s.phase,
             e.navigator().calibration().mode(),
             e.navigator().calibration().status().progress};
  for (std::size_t k = 0; k < f.accepted.size(); ++k)
    f.accepted[k] = s.counters.updates[k][static_cast<std::size_t>(nav::UpdateStatus::Accepted)];
  return f;
}

bool same(const Fix& a, const Fix& b) {
  const auto bits = [](const auto& x, const auto& y) { return std::memcmp(&x, &y, sizeof x) == 0; };
  return bits(a.position, b.position) && a.v == b.v && a.rpy == b.rpy && a.sigma_p == b.sigma_p &&
         a.sigma_v == b.sigma_v && a.sigma_att == b.sigma_att && a.dvl.misalignment_rad == b.dvl.misalignment_rad &&
         a.dvl.scale_factor == b.dvl.scale_factor && a.dvl.sigma_misalignment_rad == b.dvl.sigma_misalignment_rad &&
         a.dvl.sigma_scale_factor == b.dvl.sigma_scale_factor && a.phase == b.phase && a.mode == b.mode &&
         a.progress == b.progress;
}

/// One record of a recording being written: a chunk of the timeline or a marker.
struct Rec {
  std::int64_t t_ns;
  int chunk = -1;  ///< index into the timeline, or -1 for `marker`
  std::string marker;
};

void write(const std::string& path, const std::vector<Rec>& recs, const std::vector<navd_test::WireChunk>& chunks) {
  navd::record::Recorder rec(navd::RecordingOptions{});
  ASSERT_TRUE(rec.open(path, header()));
  for (const Rec& r : recs) {
    if (r.chunk < 0) {
      rec.write_marker(0xFFFF, r.t_ns, r.marker);
    } else {
      const auto& c = chunks[static_cast<std::size_t>(r.chunk)];
      rec.write_chunk(c.source, c.t_ns, std::span(reinterpret_cast<const std::uint8_t*>(c.bytes.data()), c.bytes.size()));
    }
  }
  rec.close();
}

using Track = std::map<std::int64_t, Fix>;

using SaveChannels = std::function<void(nav::NavigatorState&)>;

Track replay(const std::string& log, const std::function<void(const navd::ImuInput&, navd::NavEngine&)>& also = {},
             const std::function<void(const SaveChannels&)>& boundary = {}) {
  Track tr;
  navd::ReplayHooks hooks;
  if (boundary) hooks.at_record_boundary = boundary;
  hooks.after_imu = [&](const navd::ImuInput& in, navd::NavEngine& e) {
    tr[in.sample.t.ns] = fix_of(e);
    if (also) also(in, e);
  };
  const navd::ReplayFeedResult r = navd::replay_feed({log}, "", hooks);
  EXPECT_EQ(r.exit_code, 0);
  EXPECT_TRUE(r.damage.empty());
  return tr;
}

TEST(ReplayExactCheckpoint, TheSecondFileAloneContinuesAsTheWholeRecording) {
  TempDir dir;
  const std::string streams = dir / "streams";
  const std::string cmd = std::string(NAVSIM_EXE) +
                          " export --trajectory traj03 --seed 3 --duration-s 420 --gnss-velocity on --wire --out " +
                          streams + " > /dev/null";
  ASSERT_EQ(run_command(cmd), 0) << cmd;
  const std::vector<navd_test::WireChunk> chunks = navd_test::wire_timeline(streams);
  std::vector<Rec> whole{{navd_test::kWireMonoOrigin, -1, navd::start_marker(start_calibration())}};
  for (std::size_t i = 0; i < chunks.size(); ++i) whole.push_back({chunks[i].t_ns, static_cast<int>(i), {}});
  write(dir / "plain", whole, chunks);

  // When the filter navigates; a calibration started 5 s later (navctl calibration start).
  std::int64_t navigating_rx = -1;
  replay(dir / "plain", [&](const navd::ImuInput& in, navd::NavEngine& e) {
    if (navigating_rx < 0 && e.navigator().solution().phase == nav::AlignPhase::Navigating) navigating_rx = in.t_rx.ns;
  });
  ASSERT_GE(navigating_rx, 0) << "the run never navigated";
  navd::protocol::Request start;
  start.cmd = navd::protocol::Command::calibration_start;
  const std::int64_t start_rx = navigating_rx + 5'000'000'000;
  for (std::size_t i = 1; i < whole.size(); ++i)
    if (whole[i].t_ns > start_rx) {
      whole.insert(whole.begin() + static_cast<std::ptrdiff_t>(i), Rec{start_rx, -1, navd::command_marker(start)});
      break;
    }
  write(dir / "whole", whole, chunks);

  // The whole recording; the checkpoint 40 s into the navigation, at the first IMU step with
  // nothing held, and the record that step came from; the channels' state (the IMU clock model)
  // at the boundary kBefore records earlier, where the file begins (the I/O thread's part).
  constexpr std::size_t kBefore = 3;
  std::size_t record = 0, cut_record = 0;
  std::map<std::size_t, nav::NavigatorState> channels_at;  // the last few boundaries
  std::optional<navd::EngineState> state;
  nav::Solution state_solution;
  std::int64_t cut_t_ns = 0;
  const Track live = replay(
      dir / "whole",
      [&](const navd::ImuInput& in, navd::NavEngine& e) {
        if (state || in.t_rx.ns < navigating_rx + 40'000'000'000) return;
        navd::EngineState st;
        if (!e.save_state(st)) return;
        state = std::move(st);
        state_solution = e.navigator().solution();
        cut_record = record - 1;
        cut_t_ns = in.sample.t.ns;
      },
      [&](const SaveChannels& save) {
        if (!state && whole[record].t_ns > navigating_rx + 39'000'000'000) {
          save(channels_at[record]);
          if (channels_at.size() > kBefore + 1) channels_at.erase(channels_at.begin());
        }
        ++record;
      });
  ASSERT_TRUE(state) << "no checkpoint point 40 s into the navigation";
  ASSERT_TRUE(channels_at.count(cut_record - kBefore));
  const nav::NavigatorState& channels = channels_at.at(cut_record - kBefore);
  EXPECT_FALSE(channels.integers.empty()) << "the IMU channel has no clock state";
  ASSERT_EQ(live.at(cut_t_ns).mode, nav::CalibrationMode::Calibrate) << "the calibration is not running at the cut";
  constexpr std::uint64_t kCutId = 7;
  const std::string marker = *navd::state_marker(state_solution, *state, kCutId);
  std::printf("exact checkpoint: %zu bytes of marker\n", marker.size());
  ASSERT_LT(marker.size(), std::size_t{1} << 20) << "beyond a record's payload";

  // The file navd writes on a rotation: its first records (the recorder rotated before the I/O
  // thread saw it), the cut marker (the channels' state there), the records after the cut, the
  // state marker a few records later (the navigation thread's answer), then the rest.
  std::vector<Rec> second{{whole[cut_record - kBefore - 2].t_ns, -1, navd::start_marker(start_calibration())}};
  std::size_t state_at = 0;
  for (std::size_t i = cut_record - kBefore - 2; i < whole.size(); ++i) {
    if (i == cut_record - kBefore) second.push_back({whole[i].t_ns, -1, navd::cut_marker(kCutId, channels)});
    second.push_back(whole[i]);
    if (i == cut_record) {
      state_at = second.size();
      second.push_back({whole[i].t_ns, -1, marker});
    }
  }
  write(dir / "second", second, chunks);
  const Track part = replay(dir / "second");
  ASSERT_FALSE(part.empty());
  EXPECT_GT(part.begin()->first, cut_t_ns) << "an IMU sample already in the checkpoint was stepped again";
  // Exact: the same operations on the same numbers, so no tolerance (a missing piece of the state
  // shows here as a difference in the last bits that grows).
  std::size_t compared = 0;
  for (const auto& [t, f] : part) {
    const auto it = live.find(t);
    ASSERT_NE(it, live.end()) << "an IMU instant the whole replay does not have, " << (t - cut_t_ns) * 1e-9 << " s after the cut";
    ASSERT_TRUE(same(f, it->second)) << (t - cut_t_ns) * 1e-9 << " s after the cut: position "
                                     << (f.position[0] - it->second.position[0]) * 6.371e6 << " m north apart; accepted: "
                                     << accepted_text(f) << "against " << accepted_text(it->second);
    ++compared;
  }
  EXPECT_EQ(compared, static_cast<std::size_t>(std::distance(live.upper_bound(cut_t_ns), live.end())))
      << "the second file's replay skipped instants";
  std::printf("second file alone vs whole recording: %zu IMU instants, all equal bit for bit\n", compared);

  // A checkpoint whose exact part this navd cannot use: the nominal state and sigmas instead
  // (navigating at once, no longer exact), with the reason.
  nlohmann::json j = nlohmann::json::parse(marker.substr(6));
  j["exact"]["navigator"]["reals"].erase("eskf.P");
  second[state_at].marker = "state " + j.dump();
  write(dir / "damaged", second, chunks);
  const Track fallback = replay(dir / "damaged");
  ASSERT_FALSE(fallback.empty());
  EXPECT_EQ(fallback.begin()->second.phase, nav::AlignPhase::Navigating);
  EXPECT_EQ(fallback.begin()->second.mode, nav::CalibrationMode::Navigate);

  // A state marker whose cut is not in its file (a checkpoint answered after the recorder moved
  // on) is not taken as exact: the records before it would be missing.
  std::vector<Rec> uncut;
  for (const Rec& r : second)
    if (r.marker.rfind("state-cut ", 0) != 0) uncut.push_back(r);
  ASSERT_EQ(uncut.size() + 1, second.size());
  write(dir / "uncut", uncut, chunks);
  const Track uncut_track = replay(dir / "uncut");
  ASSERT_FALSE(uncut_track.empty());
  EXPECT_EQ(uncut_track.begin()->second.mode, nav::CalibrationMode::Navigate) << "taken as exact without its cut";

  // navd --replay of the second file: a fix in the first GGA with a fix after the cut.
  const std::string nmea = dir / "second.nmea";
  ASSERT_EQ(run_command(std::string(NAVD_EXE) + " --replay " + (dir / "second") + " --speed max --nmea-out " + nmea +
                        " --json-out " + (dir / "second.json") + " 2> " + (dir / "second.err")),
            0)
      << read_file(dir / "second.err");
  EXPECT_NE(read_file(dir / "second.err").find("continuing from the recording's checkpoint"), std::string::npos)
      << read_file(dir / "second.err");
  const nlohmann::json out = nlohmann::json::parse(read_file(dir / "second.json"));
  EXPECT_EQ(out.at("final").at("phase"), "navigating");

  // navpost smooth of the second file alone: its trajectory begins at the checkpoint (an
  // alignment would take the ~300 s of this configuration, longer than the file).
  ASSERT_EQ(run_command(std::string(NAVPOST_EXE) + " smooth " + (dir / "second") + " --out " + (dir / "post") + " > " +
                        (dir / "post.out") + " 2>&1"),
            0)
      << read_file(dir / "post.out");
  std::istringstream csv(read_file(dir / "post/trajectory.csv"));
  std::string head, first;
  std::getline(csv, head);
  ASSERT_TRUE(std::getline(csv, first)) << "navpost smoothed nothing of the second file";
  std::size_t rows = 1;
  for (std::string l; std::getline(csv, l);) ++rows;
  const std::size_t t_col = [&] {
    std::size_t col = 0;
    std::istringstream h(head);
    for (std::string name; std::getline(h, name, ','); ++col)
      if (name == "t_s") return col;
    return std::string::npos;
  }();
  ASSERT_NE(t_col, std::string::npos) << head;
  std::istringstream r(first);
  std::string cell;
  for (std::size_t c = 0; c <= t_col; ++c) std::getline(r, cell, ',');
  EXPECT_LT(std::fabs(std::stod(cell) - static_cast<double>(cut_t_ns) * 1e-9), 0.5) << "the trajectory does not begin at the checkpoint";
  EXPECT_GT(rows, 70u) << "fewer rows than the file's 79 s";
  std::printf("navpost smooth of the second file: %zu rows from %.2f s after the checkpoint\n", rows,
              std::stod(cell) - static_cast<double>(cut_t_ns) * 1e-9);
}

}  // namespace
