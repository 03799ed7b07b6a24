// SPDX-License-Identifier: Apache-2.0
// End-to-end: the simulator driving nav::Navigator. A seeded calibration on TRAJ03 converges and
// its estimate lies inside its own sigma; `navsim run --json` prints the contract's keys.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "sim/montecarlo.hpp"
#include "sim/paper_reports.hpp"
#include "sim/run.hpp"

namespace {

constexpr double kDeg = M_PI / 180.0;

sim::Scenario traj03(double a, double b, double g, double k) {
  sim::Scenario sc;
  sc.trajectory.name = "traj03";
  sc.seed = 7;
  sc.dvl.misalignment_rad = sim::Vec3(a, b, g) * kDeg;
  sc.dvl.scale_factor = k;
  return sc;
}

// The default scenario (waves, lever arms, paper noise). Bounds: 4 sigma per parameter (a
// 1-in-16000 event per parameter for a consistent Gaussian estimate).
TEST(Run, SeededCalibrationConvergesInsideSigma) {
  sim::Scenario sc = traj03(2.5, -1.5, 3.0, 0.05);
  const sim::RunResult r = sim::run_simulation(sc);
  std::printf("estimate (%.3f %.3f %.3f) deg sigma (%.3f %.3f %.3f) k %.5f +- %.5f, converged %s at %.0f s, wall %.2f s\n",
              r.misalignment_est_rad.x() / kDeg, r.misalignment_est_rad.y() / kDeg, r.misalignment_est_rad.z() / kDeg,
              r.misalignment_sigma_rad.x() / kDeg, r.misalignment_sigma_rad.y() / kDeg, r.misalignment_sigma_rad.z() / kDeg,
              r.scale_factor_est, r.scale_factor_sigma, r.converged ? "yes" : "no", r.convergence_time_s.value_or(-1),
              r.wall_s);
  EXPECT_TRUE(r.converged);
  for (int i = 0; i < 3; ++i)
    EXPECT_LT(std::abs(r.misalignment_est_rad[i] - r.misalignment_true_rad[i]), 4.0 * r.misalignment_sigma_rad[i]) << i;
  EXPECT_LT(std::abs(r.scale_factor_error), 4.0 * r.scale_factor_sigma);
  EXPECT_LT(r.misalignment_error_norm_deg, 1.0);
  EXPECT_LT(r.final_horizontal_error_m, 10.0);
  EXPECT_NEAR(r.distance_m, 2400.0, 1.0);
}

// Perfect sensors (no noise at all) with waves and zero lever arms: the estimate must be exact
// up to the filter's linearisation -- any model mismatch between simulator and core shows here.
TEST(Run, PerfectSensorsNoLeverArmEstimateExactly) {
  sim::Scenario sc = traj03(2.5, 2.5, 2.5, 0.07);
  sc.imu.noise = sc.dvl.noise = sc.gnss.noise = sc.depth.noise = false;
  sc.initial.apply = false;
  sc.dvl.lever_b_m.setZero();
  sc.gnss.lever_b_m.setZero();
  sc.depth.lever_b_m.setZero();
  const sim::RunResult r = sim::run_simulation(sc);
  EXPECT_LT(r.misalignment_error_norm_deg, 0.005);
  EXPECT_LT(std::abs(r.scale_factor_error), 5e-5);
  EXPECT_LT(r.final_horizontal_error_m, 0.05);
}

// Perfect sensors with waves and the lever arms: w_nb x l at the DVL changes by ~0.1 m/s within
// a wave period, so the core must use the angular rate at the DVL's time of validity (not the
// mean of the last IMU interval, half an interval earlier: that cost 0.12 deg of alpha and
// +0.0011 of scale factor at 100 Hz before nav commit 9fb6059; the bias scaled with the IMU
// interval: 0.241 deg at 50 Hz, 0.012 at 1000 Hz). Bound: 10x the residual after the fix.
TEST(Run, PerfectSensorsWithWavesAndLeverArms) {
  sim::Scenario sc = traj03(2.5, 2.5, 2.5, 0.07);
  sc.imu.noise = sc.dvl.noise = sc.gnss.noise = sc.depth.noise = false;
  sc.initial.apply = false;
  const sim::RunResult r = sim::run_simulation(sc);
  std::printf("perfect sensors, waves, lever arm: |misalignment error| %.4f deg, scale factor error %.6f\n",
              r.misalignment_error_norm_deg, r.scale_factor_error);
  EXPECT_LT(r.misalignment_error_norm_deg, 0.005);
  EXPECT_LT(std::abs(r.scale_factor_error), 2e-4);
}

TEST(Run, KnownAndNoneModes) {
  sim::Scenario sc = traj03(-1.6, 1.5, 2.3, 0.0);
  sc.gnss.enabled = false;
  sim::RunOptions opt;
  opt.history_interval_s = 1.0;
  sc.calibration = sim::CalibrationMode::Known;
  const sim::RunResult known = sim::run_simulation(sc, opt);
  sc.calibration = sim::CalibrationMode::None;
  const sim::RunResult none = sim::run_simulation(sc, opt);
  auto rms_velocity_error = [](const sim::RunResult& r) {
    double v2 = 0;
    for (const sim::RunSample& s : r.history) v2 += s.velocity_error_ned_mps.head<2>().squaredNorm();
    return std::sqrt(v2 / static_cast<double>(std::max<std::size_t>(r.history.size(), 1)));
  };
  const double v_known = rms_velocity_error(known), v_none = rms_velocity_error(none);
  std::printf("no GNSS, misalignment (-1.6, 1.5, 2.3) deg: max error known %.1f m, none %.1f m; rms velocity error "
              "known %.4f, none %.4f m/s\n",
              known.max_horizontal_error_m, none.max_horizontal_error_m, v_known, v_none);
  EXPECT_FALSE(known.converged);
  EXPECT_FALSE(known.convergence_time_s.has_value());
  // The figure-eight closes on itself, so a heading misalignment (2.3 deg) mostly rotates the
  // dead-reckoned path about the start: the error peaks far from the start (2.3 deg x ~300 m
  // ~ 12 m, plus the uncalibrated pitch/roll terms) and shrinks again at the end. Known
  // calibration leaves the initial position and heading errors (3 m, 0.28 deg) only.
  EXPECT_GT(none.max_horizontal_error_m, 1.5 * known.max_horizontal_error_m);
  // Velocity: an uncalibrated 2.3 deg heading misalignment at 1.5 m/s is a 0.06 m/s cross-track
  // error all along (paper fig. 4); calibrated, only the DVL noise remains (~3 mm/s).
  EXPECT_GT(v_none, 0.04);
  EXPECT_GT(v_none, 10.0 * v_known);
}

// Each run's seed depends on (master seed, trajectory, run index) only: the thread count and
// scheduling must not change any number.
TEST(MonteCarlo, ReproducibleAcrossThreadCounts) {
  sim::Scenario base;
  base.duration_s = 60.0;
  sim::MonteCarloConfig c;
  c.set = 2;
  c.runs = 3;
  c.trajectories = {"traj01", "traj03"};
  c.progress = false;
  c.threads = 1;
  const auto a = sim::run_montecarlo(base, c);
  c.threads = 3;
  const auto b = sim::run_montecarlo(base, c);
  ASSERT_EQ(a.size(), 6u);
  ASSERT_EQ(b.size(), 6u);
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].seed, b[i].seed);
    EXPECT_EQ(a[i].misalignment_est_rad, b[i].misalignment_est_rad);
    EXPECT_EQ(a[i].scale_factor_est, b[i].scale_factor_est);
    EXPECT_EQ(a[i].final_horizontal_error_m, b[i].final_horizontal_error_m);
  }
  // Set 2 draws: fixed (2.5, 2.5, 2.5) deg and 7 %, speed within [1.3, 2.0] m/s.
  const sim::Scenario s = sim::montecarlo_scenario(base, 2, "traj02", 4, 1);
  EXPECT_NEAR(s.dvl.misalignment_rad.x(), 2.5 * kDeg, 1e-15);
  EXPECT_EQ(s.dvl.scale_factor, 0.07);
  EXPECT_GE(s.trajectory.speed_mps, 1.3);
  EXPECT_LE(s.trajectory.speed_mps, 2.0);
  const sim::Scenario s1 = sim::montecarlo_scenario(base, 1, "traj02", 4, 1);
  EXPECT_LE(s1.dvl.misalignment_rad.cwiseAbs().maxCoeff(), 5.0 * kDeg);
  EXPECT_NE(s1.seed, sim::montecarlo_scenario(base, 1, "traj02", 5, 1).seed);
}

// Outage statistics from a synthetic history: a linear drift of 1 m per 100 s north while
// moving east at 1 m/s.
TEST(PaperReports, OutageStatistics) {
  sim::Scenario sc;
  sc.gnss.outages = {{100.0, 200.0}};
  sim::RunResult r;
  for (int t = 0; t <= 400; ++t) {
    sim::RunSample s;
    s.t_s = t;
    s.truth_ned_m = sim::Vec3(0, t, 0);
    s.position_error_ned_m = sim::Vec3(t >= 100 && t <= 300 ? (t - 100) * 0.01 : 0.0, 0, 0);
    s.velocity_error_ned_mps = sim::Vec3(0.01, 0, 0);
    r.history.push_back(s);
  }
  const auto o = sim::outage_stats(sc, r);
  ASSERT_EQ(o.size(), 1u);
  EXPECT_NEAR(o[0].max_north_error_m, 2.0, 1e-12);
  EXPECT_NEAR(o[0].distance_m, 200.0, 1e-9);
  EXPECT_NEAR(o[0].error_percent_of_distance, 1.0, 1e-9);
  EXPECT_NEAR(o[0].velocity_error_norm_std_mps, 0.0, 1e-12);
}

std::string run_command(const std::string& cmd) {
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), &pclose);
  char buf[4096];
  while (p && fgets(buf, sizeof buf, p.get())) out += buf;
  return out;
}

TEST(Run, CliJsonKeys) {
  const std::string out =
      run_command(std::string(NAVSIM_EXE) + " run --trajectory traj03 --seed 7 --duration-s 300 --json");
  const nlohmann::json j = nlohmann::json::parse(out);
  for (const char* k : {"misalignment_true_deg", "misalignment_est_deg", "misalignment_sigma_deg"}) {
    ASSERT_TRUE(j.contains(k)) << k;
    EXPECT_EQ(j[k].size(), 3u) << k;
  }
  for (const char* k : {"misalignment_error_norm_deg", "scale_factor_true", "scale_factor_est", "scale_factor_sigma",
                        "scale_factor_error", "converged", "convergence_time_s", "distance_m", "duration_s",
                        "final_horizontal_error_m", "wall_s"})
    EXPECT_TRUE(j.contains(k)) << k;
  EXPECT_NEAR(j["duration_s"].get<double>(), 300.0, 1e-9);
  EXPECT_TRUE(j["convergence_time_s"].is_null() || j["convergence_time_s"].is_number());
}

}  // namespace
