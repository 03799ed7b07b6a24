// SPDX-License-Identifier: Apache-2.0
// The DVL calibration through the daemon, as the pilot does it: the emulator plays TRAJ03 (the
// figure-eight) with the sea-trial mounting, navd aligns moored in waves, `navctl calibration
// start`, status polled until the calibration manager says converged, `navctl calibration
// accept`. Asserted: it converges while the vehicle is still on the manoeuvre; the stored file
// (read by navd's own loader) holds exactly the accepted values; their error against
// DIR/truth.json is within 3 sigma of the sigma navd claims, the angles also within 0.15 deg
// (the aim); navctl status then reports the new calibration in use.
#include <gtest/gtest.h>

#include <iostream>

#include "e2e_calibration_util.hpp"

namespace {

using namespace navd_e2e;

// Speed 10, not faster: the roll misalignment (alpha) is the weakest parameter (observed only
// through the small sway and heave velocities), and timing noise of the wall-clock transports
// grows with the speed on navd's scaled clock. Measured on the shared 2-core machine under
// load: alpha error 0.05-0.11 deg at 10x, 0.19-0.39 deg (2.4-5.4 sigma) at 20x; beta, gamma and
// k within 1.4 sigma at both. No IMU queue overflow, gap or counter reset at either speed (the
// counters are printed below). At 10x the moored alignment takes 30 s of wall time and the
// manoeuvre to convergence (~460 s) about 46 s.
constexpr double kSpeed = 10.0;
constexpr double kMooredS = 300.0;  // the gyrocompass's coarse window (nav::AlignmentConfig)
// The emulated scenario: moored, TRAJ03 (~1630 s), 300 s at rest after it.
constexpr double kScenarioS = kMooredS + 1630.0 + 300.0;
// The bound: 3 sigma per parameter. The scenario's seed is fixed, so the sensor data
// are the same in every run and only the delivery timing varies: the estimate is nearly the
// same draw each time, unlike the alignment checks (kSigmaBound) whose timing-dependent errors
// are fresh draws in every CI pass.
constexpr double kCalibrationSigmaBound = 3.0;
constexpr double kMaxMisalignmentErrorDeg = 0.15;
// k's aim (0.0015) is not asserted here: navd accepts k at sigma ~0.0019 (its convergence
// threshold), so one run meets 0.0015 only as a draw. Under CPU load the delivery timing, scaled
// by the speed, moved k by up to 2.4 sigma (0.0046) where the idle run gives 0.17 sigma: the
// 3-sigma bound above holds, a fixed 0.0015 does not. The aim is measured over the Monte Carlo
// (docs/results.md).
constexpr double kScaleFactorAim = 0.0015;
// The vehicle is under way on TRAJ03 above this speed (moored/at rest it only heaves and sways).
constexpr double kUnderWayMps = 0.5;

std::string imu_counters(const json& st) {
  std::ostringstream s;
  for (const auto& sensor : st["sensors"])
    if (sensor.value("name", "") == "imu") s << "imu queue_overflows " << sensor.value("queue_overflows", -1) << ", ";
  const auto& ts = st["time_sync"];
  s << "imu_gaps " << ts.value("imu_gaps", -1) << ", imu_lost_samples " << ts.value("imu_lost_samples", -1)
    << ", imu_counter_resets " << ts.value("imu_counter_resets", -1);
  return s.str();
}

TEST(E2eCalibration, ConvergesOnTheFigureEightAndTheAcceptedValuesAreStored) {
  System sys({kSpeed, kMooredS, sea_trial_emulator_args()});
  ASSERT_TRUE(sys.start()) << sys.logs();
  const auto truth = read_truth_json(sys);
  ASSERT_TRUE(truth) << navd_test::read_file(sys.dir() + "/truth.json");

  const auto aligned = sys.wait_mode({"navigating"}, wall_for(900.0, kSpeed));
  ASSERT_TRUE(aligned && aligned->value("mode", "") == "navigating") << (aligned ? aligned->dump() : "") << sys.logs();
  const NavctlOutcome started = navctl(sys, "calibration start");
  ASSERT_EQ(started.exit_code, 0) << started.out;

  // Poll until converged, then accept. "converged" is the manager's end state at that instant:
  // it may lose it again before the accept arrives (the estimate's stability window), so a
  // refused accept goes back to polling.
  std::optional<json> converged, accept_reply;
  std::string refusals;
  poll_until(
      [&] {
        const auto st = sys.status();
        if (!st || (*st)["calibration"].value("state", "") != "converged") return false;
        converged = st;
        const NavctlOutcome acc = navctl(sys, "calibration accept");
        if (acc.exit_code == 0 && acc.result) {
          accept_reply = acc.result;
          return true;
        }
        refusals += acc.out;
        return false;
      },
      wall_for(kScenarioS, kSpeed));
  if (!accept_reply) {
    const auto last = sys.status();
    FAIL() << "never converged and accepted; refusals: " << refusals << "\n"
           << (last ? imu_counters(*last) + "\nlast status " + last->dump() : "no status") << sys.logs();
  }
  std::cout << "converged: " << (*converged)["calibration"].dump() << "\n" << imu_counters(*converged) << "\n";

  // Within the manoeuvre: the vehicle was still under way on TRAJ03 when navd converged.
  const auto t_converged = utc_to_truth_s(converged->value("utc", ""));
  ASSERT_TRUE(t_converged) << converged->dump();
  const auto speed = truth_speed_mps(sys, *t_converged);
  ASSERT_TRUE(speed) << "no truth at " << *t_converged;
  EXPECT_GT(*speed, kUnderWayMps) << "converged at t = " << *t_converged << " s, not under way";

  ASSERT_TRUE(accept_reply->value("saved", false)) << accept_reply->dump();
  const auto accepted = cal_values(accept_reply->value("new", json::object()));
  ASSERT_TRUE(accepted) << accept_reply->dump();
  EXPECT_EQ(accept_reply->value("accepted", json::array()), json({"alpha", "beta", "gamma", "k"}))
      << "every parameter converged, so every one is taken";

  // The stored file, as navd will load it at its next start.
  const navd::record::LoadResult loaded = navd::record::load_calibration(stored_calibration_path(sys));
  ASSERT_TRUE(loaded.stored) << loaded.message;
  const CalValues stored = cal_values(loaded.stored->current.calibration);
  const CalValues sigma = cal_sigmas(loaded.stored->current.calibration);
  EXPECT_TRUE(same_values(stored, *accepted)) << "stored " << to_string(stored) << " accepted " << to_string(*accepted);
  EXPECT_EQ(loaded.stored->current.source, "accept");
  EXPECT_EQ(loaded.stored->history.size(), 1u);

  // Against the truth, per parameter.
  for (std::size_t i = 0; i < 3; ++i) {
    const double err = stored.misalignment_deg[i] - truth->misalignment_deg[i];
    std::cout << "misalignment[" << i << "] " << stored.misalignment_deg[i] << " deg, truth "
              << truth->misalignment_deg[i] << ", error " << err << " deg = " << err / sigma.misalignment_deg[i]
              << " sigma (sigma " << sigma.misalignment_deg[i] << ")\n";
    EXPECT_GT(sigma.misalignment_deg[i], 0.0);
    EXPECT_LE(std::abs(err), kCalibrationSigmaBound * sigma.misalignment_deg[i]) << "misalignment " << i;
    EXPECT_LE(std::abs(err), kMaxMisalignmentErrorDeg) << "misalignment " << i;
  }
  const double k_err = stored.scale_factor - truth->scale_factor;
  std::cout << "scale factor " << stored.scale_factor << ", truth " << truth->scale_factor << ", error " << k_err
            << " = " << k_err / sigma.scale_factor << " sigma (sigma " << sigma.scale_factor << ")\n";
  EXPECT_GT(sigma.scale_factor, 0.0);
  EXPECT_LE(std::abs(k_err), kCalibrationSigmaBound * sigma.scale_factor);
  std::cout << "scale factor error " << (std::abs(k_err) <= kScaleFactorAim ? "within" : "beyond")
            << " the aim " << kScaleFactorAim << " in this run\n";

  // navd now runs on the new calibration and says so.
  const auto after = sys.status();
  ASSERT_TRUE(after) << sys.logs();
  const json& cal = (*after)["calibration"];
  EXPECT_EQ(cal.value("mode", ""), "navigate") << cal.dump();
  const auto in_use = cal_values(cal.value("stored", json::object()));
  ASSERT_TRUE(in_use) << cal.dump();
  EXPECT_TRUE(same_values(*in_use, *accepted)) << "status stored " << to_string(*in_use);
  EXPECT_TRUE(cal["store"].value("loaded", false)) << cal.dump();
  EXPECT_EQ(cal["store"].value("history", -1), 1) << cal.dump();
  EXPECT_GT(cal["store"].value("accepted_unix_s", 0.0), 0.0) << cal.dump();
  EXPECT_EQ(after->value("mode", ""), "navigating");
  std::cout << "after the accept: " << imu_counters(*after) << "\n";
}

}  // namespace
