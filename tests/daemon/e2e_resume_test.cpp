// SPDX-License-Identifier: Apache-2.0
// kill -9 of navd in the middle of a calibration on the emulated vehicle, restart on the same
// navd.toml: navd continues the calibration from its checkpoint (calibrate mode, the estimates
// and sigma of the checkpoint as the prior, not a fresh prior; the manoeuvre counters kept; the
// status says it was resumed), its `history` answer holds the plots from before the kill with the
// restart marked, and, its stability window restored, the calibration converges again without a
// second wait of stable_window_s, and is accepted. The kill comes just after the first
// convergence, where a window that started over would cost the most. The checkpoint file is read
// with navd's own loader (daemon/record/calibration_checkpoint.hpp).
#include <gtest/gtest.h>

#include <algorithm>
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
// The uninterrupted calibration converges after ~460 s of collecting; the kill waits for it.
constexpr double kConvergedByS = 900.0;
// config/navd.toml's stable_window_s: a window that starts over needs this much collecting again
// (one sample a second, both ends included).
constexpr double kStableWindowS = 120.0;
constexpr std::size_t kWindowSamples = static_cast<std::size_t>(kStableWindowS) + 1;
// TRAJ03 is ~1630 s; the rest after it outlives the test.
const std::vector<std::string> kHoldAfter = {"--hold-after-s", "1200"};
constexpr double kScenarioS = 1630.0 + 1200.0;
constexpr double kPriorSigmaDeg = 5.0;  // config/navd.toml's prior_sigma_misalignment_deg
// Collecting after the restart until converged again. Resumed, sigma starts where it was at the
// kill (converged, or for k near its floor) and the window is restored full, so what holds it
// back is the window's spread: the estimate's step after the restart (cross-covariances lost,
// heading re-aligned to 1 deg) settles with the gains the filter had before the kill, within one
// window, and then has to age out of it (kStableWindowS). Measured: 27, 30 and 145 s in three
// runs (in the last, k's step had to leave the window). From a fresh prior the uninterrupted
// calibration needs ~460 s of collecting (sigma from 5 deg to 0.1 deg), never less than a full
// window plus the time sigma takes to fall, so this bound fails without the resume (measured
// with resume_within_s = 0 for the restart and the calibration started again: 513 s).
constexpr double kReconvergeBoundS = 2.0 * kStableWindowS;

std::vector<std::string> emulator_args() {
  auto a = sea_trial_emulator_args();
  a.insert(a.end(), kHoldAfter.begin(), kHoldAfter.end());
  return a;
}

std::string checkpoint_file(const System& sys) { return record::checkpoint_path(sys.dir() + "/state"); }

/// navd's answer to the `history` request (docs/protocol.md), waited for with a generous deadline.
std::optional<json> history(const System& sys) {
  ControlConnection c(sys.socket_path());
  if (!c.send_line(R"({"protocol":"navd.v1","id":1,"cmd":"history"})")) return std::nullopt;
  std::string text;
  const auto end = std::chrono::steady_clock::now() + 20s;
  while (text.find('\n') == std::string::npos && std::chrono::steady_clock::now() < end) text += c.read_all(200ms);
  try {
    const json reply = json::parse(text.substr(0, text.find('\n')));
    if (!reply.value("ok", false)) return std::nullopt;
    return reply.at("result");
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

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

  // Wait until a checkpoint written after the first convergence is on disk, then kill at once.
  std::optional<record::CalibrationCheckpoint> cp;
  ASSERT_TRUE(poll_until(
      [&] {
        cp = read_checkpoint(sys);
        return cp && cp->resume.convergence_time_s >= 0.0;
      },
      wall_for(kAlignS + kConvergedByS * 2, kSpeed)))
      << "no checkpoint after the calibration converged" << sys.logs();
  sys.navd().signal(SIGKILL);
  ASSERT_TRUE(sys.navd().wait_exit(10s));
  ASSERT_TRUE(WIFSIGNALED(sys.navd().status()) && WTERMSIG(sys.navd().status()) == SIGKILL) << sys.logs();
  cp = read_checkpoint(sys);  // the last one written before the kill
  ASSERT_TRUE(cp) << navd_test::read_file(checkpoint_file(sys));
  const CalValues cp_values = cal_values(cp->resume.estimate), cp_sigma = cal_sigmas(cp->resume.estimate);
  std::cout << "checkpoint at the kill: " << to_string(cp_values) << ", sigma " << to_string(cp_sigma) << ", "
            << cp->resume.manoeuvre.collecting_s << " s collected, " << cp->resume.manoeuvre.distance_m << " m\n";
  ASSERT_LT(cp_sigma.misalignment_deg[2], 0.5 * kPriorSigmaDeg) << "nothing learnt before the kill";
  // The checkpoint carries the plots and the stability window (one sample a second of collecting).
  ASSERT_TRUE(cp->history) << navd_test::read_file(checkpoint_file(sys));
  const std::vector<navd::protocol::HistorySample>& before = cp->history->samples;
  std::cout << "checkpoint: " << before.size() << " history samples, " << cp->resume.window.size()
            << " stability-window samples\n";
  ASSERT_GE(before.size(), 100u);
  ASSERT_FALSE(cp->resume.window.empty());

  // Restarted on the same navd.toml: calibrating at once, from the checkpoint.
  ASSERT_TRUE(sys.start_navd()) << "navd did not come back after the kill" << sys.logs();
  std::optional<json> resumed;
  ASSERT_TRUE(poll_until(
      [&] {
        resumed = sys.status();
        return resumed && (*resumed)["calibration"].value("mode", "") == "calibrate";
      },
      60s))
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
  EXPECT_LE(sig->scale_factor, cp_sigma.scale_factor * (1.0 + 1e-6)) << cal.dump();
  // The angles below their convergence thresholds: the checkpoint comes after the first
  // convergence and sigma only falls (no random walk), where a fresh prior is 10 to 50 times
  // above them. Not k: its threshold adds the sound-speed floor, which a resume evaluates afresh
  // from the restart (measured: sigma 0.00185 against a threshold of 0.00169 there).
  ASSERT_EQ(cal.value("parameters", json::array()).size(), 4u) << cal.dump();
  for (const json& p : cal["parameters"]) {
    if (p.value("name", "") == "k") continue;
    EXPECT_LE(p.value("sigma", 1e9), p.value("threshold", 0.0)) << p.dump();
  }
  const double restart_collecting_s = cal["manoeuvre"].value("collecting_s", 0.0);
  EXPECT_GE(cal["manoeuvre"].value("distance_m", 0.0), cp->resume.manoeuvre.distance_m) << cal.dump();
  EXPECT_GE(cal["manoeuvre"].value("collecting_s", 0.0), cp->resume.manoeuvre.collecting_s) << cal.dump();
  EXPECT_GE(cal["manoeuvre"].value("straight_legs", -1), cp->resume.manoeuvre.straight_legs) << cal.dump();

  // The history a client connecting now gets: the samples from before the kill, each at the same
  // time since the calibration started, then the restart marked where they end.
  std::optional<json> hist;
  ASSERT_TRUE(poll_until(
      [&] {
        hist = history(sys);
        return hist && hist->value("active", false) && hist->contains("resumed_t_s") &&
               hist->value("parameters", json::array()).size() > before.size();
      },
      wall_for(600.0, kSpeed)))
      << (hist ? hist->dump().substr(0, 2000) : "no history answer") << sys.logs();
  const json& params = (*hist)["parameters"];
  const double started_s = hist->value("started_t_s", 0.0);
  const double resumed_t_s = hist->value("resumed_t_s", 0.0);
  for (std::size_t i = 0; i < before.size(); ++i) {
    const json& p = params[i];
    ASSERT_NEAR(p.value("t_s", 0.0) - started_s, before[i].t_s - cp->history->started_t_s, 1e-3) << "sample " << i;
    ASSERT_EQ(p["gamma"].value("estimate", 0.0), before[i].params[2].estimate) << "sample " << i;
    ASSERT_EQ(p["k"].value("sigma", 0.0), before[i].params[3].sigma) << "sample " << i;
  }
  EXPECT_NEAR(params[before.size() - 1].value("t_s", 0.0), resumed_t_s, 1e-6);
  EXPECT_GT(params[before.size()].value("t_s", 0.0), resumed_t_s) << "the new samples come after the mark";

  // It goes on to converge and is accepted (a refused accept goes back to polling, as in
  // e2e_calibration_test.cpp: the stability window may be lost again before it arrives).
  std::optional<json> accept_reply;
  std::string refusals;
  double reconverged_collecting_s = -1.0;
  double window_wait_s = 0.0;  // collecting after the checkpoint while the window was not full
  poll_until(
      [&] {
        const auto s = sys.status();
        if (s && (*s)["calibration"].value("reason", "") == "stability_window_not_filled")
          window_wait_s = std::max(window_wait_s, (*s)["calibration"]["manoeuvre"].value("collecting_s", 0.0) -
                                                      cp->resume.manoeuvre.collecting_s);
        if (!s || (*s)["calibration"].value("state", "") != "converged") return false;
        if (reconverged_collecting_s < 0.0)
          reconverged_collecting_s = (*s)["calibration"]["manoeuvre"].value("collecting_s", -1.0);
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
  // The restored window judged stability from the first second of collecting again: no wait for
  // a window to fill (kStableWindowS of collecting if it had started over; only the samples the
  // checkpoint lacks, should the I/O thread have missed some). Converged again within
  // kReconvergeBoundS of collecting after the restart (counted from the restart's own status,
  // so a calibration started over from zero is measured the same way).
  const double collected_again_s = reconverged_collecting_s - cp->resume.manoeuvre.collecting_s;
  const double since_restart_s = reconverged_collecting_s - restart_collecting_s;
  std::cout << "converged again after " << collected_again_s << " s of collecting since the checkpoint, "
            << since_restart_s << " s since the restart (bound " << kReconvergeBoundS << " s); "
            << "stability window not full for " << window_wait_s << " s of it\n";
  EXPECT_LE(since_restart_s, kReconvergeBoundS) << "the resumed calibration took as long as a fresh one";
  EXPECT_LE(window_wait_s, static_cast<double>(kWindowSamples - std::min(kWindowSamples, cp->resume.window.size())) + 2.0)
      << cp->resume.window.size() << " window samples checkpointed";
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
