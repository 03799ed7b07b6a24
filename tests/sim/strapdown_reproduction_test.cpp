// SPDX-License-Identifier: Apache-2.0
// The test that matters: perfect increments from the simulator's truth, fed to nav::Strapdown,
// must reproduce the truth over each whole built-in trajectory (~1630 s, waves on). The two sides
// share only nav/earth.hpp, so a sign or convention error on either side shows up here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "nav/strapdown.hpp"
#include "sim/ideal_imu.hpp"
#include "sim/scenario.hpp"
#include "sim/sensor_streams.hpp"

namespace {

struct Errors {
  double horizontal_m = 0, vertical_m = 0, velocity_mps = 0, attitude_rad = 0;
};

Errors reproduce(sim::Scenario sc) {
  sc.imu.noise = false;
  const sim::Truth truth = sim::make_truth(sc);
  const sim::TruthState s0 = truth.at(0.0);
  nav::Strapdown sd;
  nav::NavState init;
  init.t = nav::Time{0};
  init.position = s0.position;
  init.v_n_mps = s0.v_n_mps;
  init.q_n_b = nav::Quat(s0.C_n_b);
  sd.reset(init);
  const std::int64_t dt = sim::imu_period_ns(sc);
  const std::int64_t end = std::llround(truth.duration_s() * 1e9 / static_cast<double>(dt)) * dt;
  Errors e;
  const sim::IdealImu ideal(truth, dt);
  const nav::Earth& earth = nav::Earth::wgs84();
  for (std::int64_t t = dt; t <= end; t += dt) {
    const nav::ImuSample m = ideal.sample(t);
    sd.step(m.t, nav::Increments{m.dt_s, m.dtheta_b_rad, m.dvel_b_mps});
    if (t % 1'000'000'000 != 0) continue;  // compare once per second
    const sim::TruthState s = truth.at(static_cast<double>(t) * 1e-9);
    const nav::Vec3 dp = earth.ned_from_geodetic(s.position, sd.state().position);
    e.horizontal_m = std::max(e.horizontal_m, dp.head<2>().norm());
    e.vertical_m = std::max(e.vertical_m, std::abs(dp.z()));
    e.velocity_mps = std::max(e.velocity_mps, (sd.state().v_n_mps - s.v_n_mps).norm());
    const nav::Quat dq(s.C_n_b.transpose() * sd.state().q_n_b.toRotationMatrix());
    e.attitude_rad = std::max(e.attitude_rad, nav::rotvec_from_quat(dq).norm());
  }
  std::printf("%-8s lat %6.1f lon %7.1f: max horizontal %.2e m, vertical %.2e m, velocity %.2e m/s, attitude %.2e rad\n",
              sc.trajectory.name.c_str(), sc.start.lat_deg, sc.start.lon_deg, e.horizontal_m, e.vertical_m,
              e.velocity_mps, e.attitude_rad);
  return e;
}

// Bounds. Measured (GCC 12, -O2): without waves the truth and the mechanization agree to
// ~2e-6 m over 1630 s (traj01, 78 deg N), which checks every Earth-rate, transport-rate,
// Coriolis and gravity term of both sides. With the wave motion (roll/pitch rates up to ~3 deg/s
// at 0.6-3 x 1.26 rad/s) the residual grows to ~2e-3 m horizontal, 5e-4 m vertical, 3e-6 m/s,
// 2e-9 rad: the truncation of the two-sample coning/sculling and second-order velocity/position
// integration at 100 Hz for oscillatory motion (per-step residuals ~ (w dt)^3 of the wave terms,
// rectified by the coning product), accumulated over 163 000 steps. The bounds are 5x those
// numbers; the target (< 0.1 m) is 50x above the horizontal bound.
constexpr double kHorizontalBound_m = 0.01;
constexpr double kVerticalBound_m = 0.0025;
constexpr double kVelocityBound_mps = 1.5e-5;
constexpr double kAttitudeBound_rad = 1e-8;  // 0.002 arcsec

class Reproduction : public ::testing::TestWithParam<const char*> {};

TEST_P(Reproduction, PerfectIncrementsReproduceTruth) {
  sim::Scenario sc;
  sc.trajectory.name = GetParam();
  const Errors e = reproduce(sc);
  EXPECT_LT(e.horizontal_m, kHorizontalBound_m);
  EXPECT_LT(e.vertical_m, kVerticalBound_m);
  EXPECT_LT(e.velocity_mps, kVelocityBound_mps);
  EXPECT_LT(e.attitude_rad, kAttitudeBound_rad);
}

INSTANTIATE_TEST_SUITE_P(Builtins, Reproduction, ::testing::Values("traj01", "traj02", "traj03", "straight", "stationary"));

TEST(Reproduction, SouthernHemisphereAcrossAntimeridian) {
  sim::Scenario sc;
  sc.trajectory.name = "traj03";
  sc.start.lat_deg = -41.3;
  sc.start.lon_deg = 179.995;  // the figure-eight crosses 180 deg
  sc.start.heading_deg = 90.0;
  const Errors e = reproduce(sc);
  EXPECT_LT(e.horizontal_m, kHorizontalBound_m);
  EXPECT_LT(e.velocity_mps, kVelocityBound_mps);
  EXPECT_LT(e.attitude_rad, kAttitudeBound_rad);
}

TEST(Reproduction, HighLatitudeNoWaves) {
  sim::Scenario sc;
  sc.trajectory.name = "traj01";
  sc.start.lat_deg = 78.0;
  sc.waves.enabled = false;
  const Errors e = reproduce(sc);
  EXPECT_LT(e.horizontal_m, kHorizontalBound_m);
  EXPECT_LT(e.attitude_rad, kAttitudeBound_rad);
}

}  // namespace
