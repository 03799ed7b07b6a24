// SPDX-License-Identifier: Apache-2.0
// kill -9 of navd in the middle of a calibration on the emulated vehicle, restart on the same
// navd.toml: navd continues the calibration from its checkpoint (calibrate mode, the estimates
// and sigma of the checkpoint as the prior, not a fresh prior; the manoeuvre counters kept; the
// status says it was resumed), and that calibration still converges and is accepted. The
// checkpoint file is read with navd's own loader (daemon/record/calibration_checkpoint.hpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <iostream>

#include "daemon/record/calibration_checkpoint.hpp"
#include "e2e_calibration_util.hpp"

namespace {

using namespace navd_e2e;
namespace record = navd::record;

constexpr double kSpeed = 10.0;
// Under way on TRAJ03 from the start: navd aligns in motion from GNSS (at the start and after the
// restart) to a 1 deg heading sigma, about 60 simulated s.
constexpr double kMooredS = 0.0;
constexpr double kAlignS = 900.0;
// Collected before the kill: enough that sigma is far below the prior (a fresh start would show
// the configured 5 deg), well short of convergence (~460 s).
constexpr double kCollectS = 150.0;
// TRAJ03 is ~1630 s; the rest after it outlives the test.
const std::vector<std::string> kHoldAfter = {"--hold-after-s", "1200"};
constexpr double kScenarioS = 1630.0 + 1200.0;
constexpr double kPriorSigmaDeg = 5.0;  // config/navd.toml's prior_sigma_misalignment_deg

std::vector<std::string> emulator_args() {
  auto a = sea_trial_emulator_args();
  a.insert(a.end(), kHoldAfter.begin(), kHoldAfter.end());
  return a;
}

std::string checkpoint_file(const System& sys) { return record::checkpoint_path(sys.dir() + "/state"); }

/// The checkpoint on disk, taken whatever its age.
std::optional<record::CalibrationCheckpoint> read_checkpoint(const System& sys) {
  return record::load_checkpoint(checkpoint_file(sys), record::unix_now_ns(), 1e9).checkpoint;
}

TEST(E2eResume, KillNineMidCalibrationThenTheRestartContinuesItAndConverges) {
  System sys({kSpeed, kMooredS, emulator_args(), kQuickAlignmentHeadingSigmaDeg});
  ASSERT_TRUE(sys.start_emulator()) << sys.logs();
  sys.append_to_config("[calibration]\nresume_within_s = 600.0\n");
  ASSERT_TRUE(sys.start_navd()) << sys.logs();
  const auto truth = read_truth_json(sys);
  ASSERT_TRUE(truth);
  auto st = sys.wait_mode({"navigating"}, wall_for(kAlignS, kSpeed));
  ASSERT_TRUE(st && st->value("mode", "") == "navigating") << (st ? st->dump() : "no status") << sys.logs();
  const NavctlOutcome started = navctl(sys, "calibration start");
  ASSERT_EQ(started.exit_code, 0) << started.out;
  const auto fresh = sys.status();
  ASSERT_TRUE(fresh);
  EXPECT_TRUE((*fresh)["calibration"]["resumed"].is_null()) << (*fresh)["calibration"].dump();

  // Wait until a checkpoint holding kCollectS of collecting is on disk, then kill at once.
  std::optional<record::CalibrationCheckpoint> cp;
  ASSERT_TRUE(poll_until(
      [&] {
        cp = read_checkpoint(sys);
        return cp && cp->resume.manoeuvre.collecting_s >= kCollectS;
      },
      wall_for(kAlignS + kCollectS * 2, kSpeed)))
      << "no checkpoint with " << kCollectS << " s collected" << sys.logs();
  sys.navd().signal(SIGKILL);
  ASSERT_TRUE(sys.navd().wait_exit(10s));
  ASSERT_TRUE(WIFSIGNALED(sys.navd().status()) && WTERMSIG(sys.navd().status()) == SIGKILL) << sys.logs();
  cp = read_checkpoint(sys);  // the last one written before the kill
  ASSERT_TRUE(cp) << navd_test::read_file(checkpoint_file(sys));
  const CalValues cp_values = cal_values(cp->resume.estimate), cp_sigma = cal_sigmas(cp->resume.estimate);
  std::cout << "checkpoint at the kill: " << to_string(cp_values) << ", sigma " << to_string(cp_sigma) << ", "
            << cp->resume.manoeuvre.collecting_s << " s collected, " << cp->resume.manoeuvre.distance_m << " m\n";
  ASSERT_LT(cp_sigma.misalignment_deg[2], 0.5 * kPriorSigmaDeg) << "nothing learnt before the kill";

  // Restarted on the same navd.toml: calibrating at once, from the checkpoint.
  ASSERT_TRUE(sys.start_navd()) << "navd did not come back after the kill" << sys.logs();
  std::optional<json> resumed;
  ASSERT_TRUE(poll_until(
      [&] {
        resumed = sys.status();
        return resumed && (*resumed)["calibration"].value("mode", "") == "calibrate";
      },
      10s))
      << (resumed ? (*resumed)["calibration"].dump() : "no status") << sys.logs();
  const json& cal = (*resumed)["calibration"];
  ASSERT_TRUE(cal["resumed"].is_string()) << cal.dump();
  EXPECT_NE(cal["resumed"].get<std::string>().find("resumed after a navd restart"), std::string::npos) << cal.dump();
  EXPECT_NE(cal["resumed"].get<std::string>().find("cross-covariances"), std::string::npos) << cal.dump();
  const auto est = cal_values(cal.value("estimate", json::object()));
  const auto sig = cal_values(cal.value("sigma", json::object()));
  ASSERT_TRUE(est && sig) << cal.dump();
  // Not a fresh prior: the checkpoint's sigma (the estimate has not moved yet, or only a little
  // if navd already aligned and collects again).
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_LE(sig->misalignment_deg[i], cp_sigma.misalignment_deg[i] * (1.0 + 1e-6)) << cal.dump();
    EXPECT_NEAR(est->misalignment_deg[i], cp_values.misalignment_deg[i], 3.0 * cp_sigma.misalignment_deg[i]) << cal.dump();
  }
  EXPECT_LT(sig->misalignment_deg[2], 0.5 * kPriorSigmaDeg) << cal.dump();
  EXPECT_GE(cal["manoeuvre"].value("distance_m", 0.0), cp->resume.manoeuvre.distance_m) << cal.dump();
  EXPECT_GE(cal["manoeuvre"].value("collecting_s", 0.0), cp->resume.manoeuvre.collecting_s) << cal.dump();
  EXPECT_GE(cal["manoeuvre"].value("straight_legs", -1), cp->resume.manoeuvre.straight_legs) << cal.dump();

  // It goes on to converge and is accepted (a refused accept goes back to polling, as in
  // e2e_calibration_test.cpp: the stability window may be lost again before it arrives).
  std::optional<json> accept_reply;
  std::string refusals;
  poll_until(
      [&] {
        const auto s = sys.status();
        if (!s || (*s)["calibration"].value("state", "") != "converged") return false;
        const NavctlOutcome acc = navctl(sys, "calibration accept");
        if (acc.exit_code == 0 && acc.result) {
          accept_reply = acc.result;
          return true;
        }
        refusals += acc.out;
        return false;
      },
      wall_for(kScenarioS, kSpeed));
  const auto last = sys.status();
  ASSERT_TRUE(accept_reply) << "never converged and accepted after the resume; refusals: " << refusals << "\n"
                            << (last ? (*last)["calibration"].dump() : "no status") << sys.logs();
  ASSERT_TRUE(accept_reply->value("saved", false)) << accept_reply->dump();
  const auto accepted = cal_values(accept_reply->value("new", json::object()));
  ASSERT_TRUE(accepted) << accept_reply->dump();
  std::cout << "accepted after the resume: " << to_string(*accepted) << ", truth " << to_string(*truth) << "\n";
  // Loose bounds: the mounting was found, not left at the stored zero or the prior. Not the
  // uninterrupted run's accuracy (e2e_calibration_test.cpp): the restart re-aligns to a 1 deg
  // heading sigma and loses the cross-covariances, the sound-speed state among them; measured
  // here: k off by 0.0045 (0.0015 uninterrupted), beta and gamma within 0.04 deg.
  for (std::size_t i = 1; i < 3; ++i)
    EXPECT_NEAR(accepted->misalignment_deg[i], truth->misalignment_deg[i], 0.5) << "parameter " << i;
  EXPECT_NEAR(accepted->scale_factor, truth->scale_factor, 0.012);

  // The calibration ended: its checkpoint goes, so a later restart does not resume it.
  EXPECT_TRUE(poll_until([&] { return !std::filesystem::exists(checkpoint_file(sys)); }, 20s))
      << navd_test::read_file(checkpoint_file(sys));
  const auto after = sys.status();
  ASSERT_TRUE(after);
  EXPECT_EQ((*after)["calibration"].value("mode", ""), "navigate");
  EXPECT_TRUE((*after)["calibration"]["resumed"].is_null());
}

}  // namespace
