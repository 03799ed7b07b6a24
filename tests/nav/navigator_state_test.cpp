// SPDX-License-Identifier: Apache-2.0
// The navigator's state as plain values (nav/navigator_state.hpp): a navigator restored from a
// running one's values continues exactly as the running one does (bit for bit: the same
// operations on the same numbers), with a calibration in progress, the adaptive DVL noise and
// the sound-speed state running; values that do not fit are refused with the field's name.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <cstring>

#include "nav/eskf.hpp"
#include "simple_scenario.hpp"

using namespace nav;
using namespace navtest;

namespace {

/// Bitwise (NaN-safe) equality of two states' values; the first difference named.
::testing::AssertionResult same_bits(const NavigatorState& a, const NavigatorState& b) {
  if (a.reals.size() != b.reals.size() || a.integers.size() != b.integers.size())
    return ::testing::AssertionFailure() << "different field sets";
  for (const auto& [name, v] : a.reals) {
    const auto it = b.reals.find(name);
    if (it == b.reals.end()) return ::testing::AssertionFailure() << name << " missing";
    if (it->second.size() != v.size() || std::memcmp(v.data(), it->second.data(), v.size() * sizeof(double)) != 0)
      return ::testing::AssertionFailure() << name << " differs";
  }
  for (const auto& [name, v] : a.integers) {
    const auto it = b.integers.find(name);
    if (it == b.integers.end() || it->second != v) return ::testing::AssertionFailure() << name << " differs";
  }
  return ::testing::AssertionSuccess();
}

struct Feed {
  SimpleScenario sc;
  NavigatorConfig cfg = simple_config(sc);
  SimpleGenerator gen{sc, cfg.imu, 11};
  int k = 0;
  DvlVelocity dvl_in_flight;
  /// The next 10 ms of inputs to every navigator given (the same values to each). The DVL's
  /// arrive 30 ms after their time of validity (through the state history).
  void step(std::initializer_list<Navigator*> navs) {
    ++k;
    const ImuSample s = gen.step();
    for (Navigator* n : navs) ASSERT_EQ(n->propagate(s), StepStatus::Ok);
    if (k % 20 == 0) dvl_in_flight = gen.dvl(cfg.dvl);
    if (k % 20 == 3)
      for (Navigator* n : navs) n->update(dvl_in_flight);
    if (k % 100 == 0) {
      const GnssPosition g = gen.gnss();
      for (Navigator* n : navs) n->update(g);
    }
    if (k % 1000 == 0) {
      SoundSpeed c;
      c.t_valid = gen.truth().t;
      c.speed_mps = 1500.0 + 0.001 * k;
      for (Navigator* n : navs) n->update(c);
    }
  }
};

TEST(NavigatorState, ARestoredNavigatorContinuesBitForBit) {
  Feed run;
  ASSERT_TRUE(run.cfg.dvl.adaptive_noise);
  Navigator live(run.cfg);
  live.initialize(perturbed_start(run.gen.truth(), run.gen));
  live.calibration().start_calibration(run.gen.truth().t);
  // 90 s: calibrating, well past the transients; the covariance between two formations
  // (covariance_interval_s) and a DVL ping in flight.
  for (int i = 0; i < 9001; ++i) run.step({&live});
  ASSERT_GT(run.cfg.covariance_interval_s, run.sc.dt_s);

  NavigatorState st;
  live.save_state(st);
  EXPECT_GT(st.reals.at("eskf.P").size(), 1000u);
  Navigator resumed(run.cfg);
  std::string error;
  ASSERT_TRUE(resumed.restore_state(st, error)) << error;
  NavigatorState again;
  resumed.save_state(again);
  EXPECT_TRUE(same_bits(st, again)) << "the values do not read back as written";

  // The reference a version-1 marker gave: the nominal state and diagonal sigmas only.
  Navigator nominal_only(run.cfg);
  InitialState init;
  const Solution& s0 = live.solution();
  init.t = s0.t;
  init.position = s0.position;
  init.velocity_n_mps = s0.velocity_n_mps;
  init.rpy_rad = s0.rpy_rad;
  init.sigma_position_ned_m = s0.sigma_position_ned_m;
  init.sigma_velocity_ned_mps = s0.sigma_velocity_ned_mps;
  init.sigma_attitude_rad = s0.sigma_attitude_rad;
  init.gyro_bias_radps = s0.gyro_bias_radps;
  init.accel_bias_mps2 = s0.accel_bias_mps2;
  nominal_only.initialize(init);

  double nominal_only_worst_m = 0.0;
  for (int i = 0; i < 6000; ++i) {
    run.step({&live, &resumed, &nominal_only});
    const Solution& a = live.solution();
    const Solution& b = resumed.solution();
    ASSERT_EQ(a.t, b.t);
    ASSERT_EQ(a.position.lat_rad, b.position.lat_rad) << "at step " << i;
    ASSERT_EQ(a.position.lon_rad, b.position.lon_rad) << "at step " << i;
    ASSERT_EQ(a.position.h_m, b.position.h_m) << "at step " << i;
    ASSERT_EQ(a.rpy_rad, b.rpy_rad) << "at step " << i;
    ASSERT_EQ(a.sigma_position_ned_m, b.sigma_position_ned_m) << "at step " << i;
    ASSERT_EQ(a.dvl.misalignment_rad, b.dvl.misalignment_rad) << "at step " << i;
    ASSERT_EQ(a.dvl.sigma_scale_factor, b.dvl.sigma_scale_factor) << "at step " << i;
    ASSERT_EQ(live.calibration().status().progress, resumed.calibration().status().progress);
    ASSERT_EQ(live.calibration().status().manoeuvre.loops, resumed.calibration().status().manoeuvre.loops);
    nominal_only_worst_m = std::max(nominal_only_worst_m, std::fabs(nominal_only.solution().sigma_position_ned_m.x() -
                                                                    a.sigma_position_ned_m.x()));
  }
  NavigatorState end_live, end_resumed;
  live.save_state(end_live);
  resumed.save_state(end_resumed);
  EXPECT_TRUE(same_bits(end_live, end_resumed));
  // The test can tell: the nominal state alone (no cross-covariances, no calibration run) differs.
  EXPECT_GT(nominal_only_worst_m, 1e-6);
  EXPECT_EQ(nominal_only.calibration().mode(), CalibrationMode::Navigate);
  EXPECT_EQ(resumed.calibration().mode(), CalibrationMode::Calibrate);
}

// What the navigation thread pays on request (hold_state: a copy into storage allocated once) and
// what the I/O thread pays to turn it into values; printed, not asserted (no timing asserts).
TEST(NavigatorState, CostOfACheckpointIsPrinted) {
  Feed run;
  Navigator live(run.cfg);
  live.initialize(perturbed_start(run.gen.truth(), run.gen));
  live.calibration().start_calibration(run.gen.truth().t);
  for (int i = 0; i < 3000; ++i) run.step({&live});
  HeldNavigatorState held(run.cfg);
  constexpr int kN = 200;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < kN; ++i) live.hold_state(held);
  const auto t1 = std::chrono::steady_clock::now();
  NavigatorState st;
  for (int i = 0; i < kN; ++i) held.save(st);
  const auto t2 = std::chrono::steady_clock::now();
  const auto us = [](auto d) { return std::chrono::duration<double, std::micro>(d).count() / kN; };
  std::printf("hold_state (navigation thread): %.1f us; values (another thread): %.1f us; %zu reals, %zu integers\n",
              us(t1 - t0), us(t2 - t1), [&] {
                std::size_t n = 0;
                for (const auto& [k, v] : st.reals) n += v.size();
                return n;
              }(), st.integers.size());
  EXPECT_EQ(held.solution().t, live.solution().t);
}

TEST(NavigatorState, ValuesThatDoNotFitAreRefusedByName) {
  Feed run;
  Navigator live(run.cfg);
  live.initialize(perturbed_start(run.gen.truth(), run.gen));
  for (int i = 0; i < 500; ++i) run.step({&live});
  NavigatorState st;
  live.save_state(st);
  const auto refused = [&](NavigatorState bad, const std::string& why) {
    Navigator n(run.cfg);
    std::string error;
    EXPECT_FALSE(n.restore_state(bad, error));
    EXPECT_NE(error.find(why), std::string::npos) << error;
    EXPECT_EQ(n.solution().phase, AlignPhase::Uninitialised) << "changed although refused";
  };
  NavigatorState bad = st;
  bad.reals.erase("eskf.P");
  refused(bad, "eskf.P: missing");
  bad = st;
  bad.reals["eskf.P"].pop_back();
  refused(bad, "eskf.P: 1023 values, expected 1024");
  bad = st;
  bad.reals["from.another.version"] = {1.0};
  refused(bad, "fields this navigator does not have");
  bad = st;
  bad.format = NavigatorState::kFormat + 1;
  refused(bad, "state format");
  bad = st;
  bad.integers["eskf.history.size"] = {1'000'000};
  refused(bad, "beyond the configured history");
  bad = st;
  bad.integers["solution.phase"] = {static_cast<std::int64_t>(AlignPhase::Coarse)};
  refused(bad, "not navigating");
}

}  // namespace
