// SPDX-License-Identifier: Apache-2.0
// NavEngine: alignment from the first GNSS fix, navigation against the simulator's truth, and
// the determinism the replay relies on (the same inputs in any thread interleaving the I/O
// thread can produce give bit-identical solutions).
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "daemon/core/nav_engine.hpp"
#include "nav/earth.hpp"
#include "nav/eskf.hpp"
#include "sim/scenario.hpp"
#include "sim/sensor_streams.hpp"

namespace {

using navd::AidingInput;
using navd::ImuInput;

struct Feed {
  std::vector<ImuInput> imu;
  std::vector<AidingInput> aiding;  // in receive order
};

constexpr std::int64_t kImuDelayNs = 2'000'000;    // serial + USB batching
constexpr std::int64_t kAidingDelayNs = 50'000'000;  // sentence/report after its time of validity

/// The configuration that matches the simulated vehicle (its lever arms).
navd::DaemonConfig vehicle_config() {
  const sim::Scenario sc;
  navd::DaemonConfig cfg;
  cfg.nav.dvl.lever_b_m = sc.dvl.lever_b_m;
  cfg.nav.gnss.lever_b_m = sc.gnss.lever_b_m;
  cfg.nav.depth.lever_b_m = sc.depth.lever_b_m;
  return cfg;
}

Feed make_feed(double duration_s) {
  sim::Scenario sc;
  sc.duration_s = duration_s;
  sc.calibration = sim::CalibrationMode::Known;
  // GNSS speed and course, as a real receiver's RMC: how the core sees the vehicle is under way
  // and aligns in motion instead of gyrocompassing as if moored.
  sc.gnss.velocity = true;
  const sim::Truth truth = sim::make_truth(sc);
  const sim::SensorStreams st = sim::generate_streams(sc, truth);
  Feed f;
  for (const nav::ImuSample& s : st.imu) f.imu.push_back(ImuInput{0, nav::Time{s.t.ns + kImuDelayNs}, s, 0, std::nullopt});
  auto add = [&](const auto& v, navd::SensorIndex id) {
    for (const auto& m : v) f.aiding.push_back(AidingInput{id, nav::Time{m.t_valid.ns + kAidingDelayNs}, m});
  };
  add(st.gnss, 1);
  add(st.gnss_velocity, 1);
  add(st.dvl, 2);
  add(st.depth, 3);
  std::stable_sort(f.aiding.begin(), f.aiding.end(),
                   [](const AidingInput& a, const AidingInput& b) { return a.t_rx < b.t_rx; });
  return f;
}

/// Plays the feed in receive order. `lag` models a navigation thread that dequeues aiding late:
/// aiding is handed over only after up to `lag` further IMU samples were already handed over.
/// Whatever the I/O thread queued before a sample is dequeued before it, so the aiding received
/// before sample k always reaches the engine before sample k does.
nav::Solution play(const Feed& f, const navd::DaemonConfig& cfg, unsigned seed, bool jitter) {
  navd::NavEngine e(cfg, nav::DvlCalibration{});
  std::mt19937 rng(seed);
  std::size_t a = 0;
  std::vector<AidingInput> held;
  for (const ImuInput& s : f.imu) {
    while (a < f.aiding.size() && f.aiding[a].t_rx < s.t_rx) held.push_back(f.aiding[a++]);
    // A jittery consumer sometimes takes the aiding only just before this sample (never later).
    if (!jitter || rng() % 3 == 0 || !held.empty()) {
      for (const AidingInput& h : held) e.on_aiding(h);
      held.clear();
    }
    e.on_imu(s);
  }
  return e.navigator().solution();
}

/// Plays the feed as the live navigation thread can see it: it drains the aiding queue before it
/// pops the IMU samples waiting in theirs, so an aiding input may reach the engine before up to
/// `ahead` IMU samples that were received earlier (a replay feeds the records strictly in order).
nav::Solution play_eager(const Feed& f, const navd::DaemonConfig& cfg, unsigned seed, std::size_t ahead) {
  navd::NavEngine e(cfg, nav::DvlCalibration{});
  std::mt19937 rng(seed);
  std::size_t a = 0;
  for (std::size_t k = 0; k < f.imu.size(); ++k) {
    const std::size_t horizon = std::min(f.imu.size() - 1, k + rng() % (ahead + 1));
    while (a < f.aiding.size() && f.aiding[a].t_rx < f.imu[horizon].t_rx) e.on_aiding(f.aiding[a++]);
    e.on_imu(f.imu[k]);
  }
  return e.navigator().solution();
}

TEST(NavEngine, AlignsFromFirstFixAndNavigates) {
  const Feed f = make_feed(400.0);
  const navd::DaemonConfig cfg = vehicle_config();
  navd::NavEngine e(cfg, nav::DvlCalibration{});
  navd::NavSnapshot snap;
  e.fill(snap);
  EXPECT_EQ(snap.mode, navd::NavMode::waiting);
  std::size_t a = 0;
  for (const ImuInput& s : f.imu) {
    while (a < f.aiding.size() && f.aiding[a].t_rx < s.t_rx) e.on_aiding(f.aiding[a++]);
    e.on_imu(s);
  }
  e.fill(snap);
  EXPECT_EQ(snap.solution.phase, nav::AlignPhase::Navigating);
  EXPECT_EQ(snap.mode, navd::NavMode::navigating);
  // GNSS positions are accepted: the filter is consistent with them.
  const auto& gp = snap.last[static_cast<std::size_t>(nav::MeasurementKind::GnssPosition)];
  EXPECT_TRUE(gp.ever_accepted);
  // After the in-motion alignment the DVL (2 Hz) is consistent with the INS: most of its reports
  // pass the gate (800 in 400 s, some of them before the alignment ends).
  const auto dvl_ok = snap.solution.counters.count(nav::MeasurementKind::Dvl, nav::UpdateStatus::Accepted);
  const auto dvl_gated = snap.solution.counters.count(nav::MeasurementKind::Dvl, nav::UpdateStatus::RejectedGate);
  EXPECT_GT(dvl_ok, 300u);
  EXPECT_LT(dvl_gated, dvl_ok / 10);
}

TEST(NavEngine, InterleavingDoesNotChangeTheSolution) {
  const Feed f = make_feed(120.0);
  const navd::DaemonConfig cfg = vehicle_config();
  const nav::Solution a = play(f, cfg, 1, false);
  const nav::Solution b = play(f, cfg, 2, true);
  const nav::Solution c = play(f, cfg, 3, true);
  // Bit-identical: the replay promises the last digit.
  EXPECT_EQ(a.position.lat_rad, b.position.lat_rad);
  EXPECT_EQ(a.position.lon_rad, b.position.lon_rad);
  EXPECT_EQ(a.position.h_m, c.position.h_m);
  EXPECT_EQ(a.rpy_rad.z(), c.rpy_rad.z());
  EXPECT_EQ(a.counters.count(nav::MeasurementKind::Dvl, nav::UpdateStatus::Accepted),
            c.counters.count(nav::MeasurementKind::Dvl, nav::UpdateStatus::Accepted));
}

TEST(NavEngine, AidingSeenBeforeEarlierImuSamplesChangesNothing) {
  // The first GNSS fix (the position to align at) taken on arrival would start the alignment
  // samples earlier than a replay does; every effect of an input waits for its turn instead.
  const Feed f = make_feed(120.0);
  const navd::DaemonConfig cfg = vehicle_config();
  const nav::Solution in_order = play(f, cfg, 1, false);
  for (unsigned seed : {4u, 5u}) {
    const nav::Solution eager = play_eager(f, cfg, seed, 20);
    EXPECT_EQ(in_order.position.lat_rad, eager.position.lat_rad) << seed;
    EXPECT_EQ(in_order.position.lon_rad, eager.position.lon_rad) << seed;
    EXPECT_EQ(in_order.position.h_m, eager.position.h_m) << seed;
    EXPECT_EQ(in_order.rpy_rad.z(), eager.rpy_rad.z()) << seed;
    EXPECT_EQ(in_order.velocity_n_mps.x(), eager.velocity_n_mps.x()) << seed;
  }
}

TEST(NavEngine, CommandsAreAnswered) {
  navd::DaemonConfig cfg;
  navd::NavEngine e(cfg, nav::DvlCalibration{});
  navd::EngineCommand c;
  c.id = 7;
  c.body = navd::CmdCalibrationAccept{};
  e.on_command(c);  // no IMU yet: answered at once
  ASSERT_EQ(e.replies().size(), 1u);
  EXPECT_EQ(e.replies()[0].id, 7u);
  EXPECT_FALSE(e.replies()[0].ok);
  EXPECT_STREQ(e.replies()[0].reason.data(), "no calibration is running");
  e.replies().clear();
  nav::DvlCalibration bad;
  bad.misalignment_rad.x() = 1.0;  // 57 deg: outside the sanity bound
  c.id = 8;
  c.body = navd::CmdSetStored{bad};
  e.on_command(c);
  ASSERT_EQ(e.replies().size(), 1u);
  EXPECT_FALSE(e.replies()[0].ok);
}

TEST(NavEngine, ResumeCommandContinuesTheCheckpointedCalibrationOnce) {
  navd::DaemonConfig cfg;
  navd::NavEngine e(cfg, nav::DvlCalibration{});
  nav::CalibrationResume r;
  r.estimate.misalignment_rad = nav::Vec3(0.001, -0.002, 0.003);
  r.estimate.scale_factor = 0.02;
  r.estimate.sigma_misalignment_rad = nav::Vec3::Constant(0.004);
  r.estimate.sigma_scale_factor = 0.002;
  r.manoeuvre.elapsed_s = 600.0;
  r.manoeuvre.distance_m = 900.0;
  navd::EngineCommand c;
  c.id = 3;
  c.body = navd::CmdCalibrationResume{r};
  e.on_command(c);
  ASSERT_EQ(e.replies().size(), 1u);
  EXPECT_TRUE(e.replies()[0].ok) << e.replies()[0].reason.data();
  navd::NavSnapshot s;
  e.fill(s);
  EXPECT_EQ(s.calibration.mode, nav::CalibrationMode::Calibrate);
  EXPECT_TRUE(s.calibration.resumed);
  EXPECT_EQ(s.calibration.estimate.misalignment_rad, r.estimate.misalignment_rad);
  EXPECT_EQ(s.calibration.estimate.sigma_scale_factor, r.estimate.sigma_scale_factor);
  EXPECT_EQ(s.calibration.manoeuvre.distance_m, 900.0);
  EXPECT_EQ(e.navigator().filter().calibration().misalignment_rad, r.estimate.misalignment_rad);
  // Never over a calibration already running, and never an implausible checkpoint.
  e.replies().clear();
  c.id = 4;
  e.on_command(c);
  ASSERT_EQ(e.replies().size(), 1u);
  EXPECT_FALSE(e.replies()[0].ok);
  navd::NavEngine fresh(cfg, nav::DvlCalibration{});
  r.estimate.sigma_scale_factor = -1.0;
  c.body = navd::CmdCalibrationResume{r};
  fresh.on_command(c);
  ASSERT_EQ(fresh.replies().size(), 1u);
  EXPECT_FALSE(fresh.replies()[0].ok);
  navd::NavSnapshot f;
  fresh.fill(f);
  EXPECT_EQ(f.calibration.mode, nav::CalibrationMode::Navigate);
}

}  // namespace
