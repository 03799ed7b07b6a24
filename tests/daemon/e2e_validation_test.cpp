// SPDX-License-Identifier: Apache-2.0
// The calibration validated as docs/calibration-ux.md asks ("a validation leg with GNSS withheld
// from the filter, but recorded, reports drift as % of distance travelled — not on reciprocal
// legs alone"), through the whole system: the emulator's realistic vehicle drives the TRAJ03
// figure-eight and then a straight transit (traj03-transit, 3400 m: the 2400 m eight and a
// 1000 m leg); navd aligns in motion, calibrates on the eight and the calibration is accepted
// at its first convergence; GNSS is cut on the transit. Asserted: the dead-reckoning error
// accumulated over the leg (the error at its end minus the error at the cut: the GNSS's own
// time-correlated error at the cut is not the calibration's) is within 3 x the drift navd
// predicted before the accept (calibration.predicted_drift_percent_dt) times the distance
// dead-reckoned, plus what the DVL's velocity bias alone adds (not a drift per distance:
// 3 sigma of a 2 mm/s, 300 s Gauss-Markov bias integrated over the leg, sigma sqrt(2 tau T)).
#include <gtest/gtest.h>

#include <iostream>

#include "e2e_calibration_util.hpp"

namespace {

using namespace navd_e2e;

constexpr double kSpeed = 10.0;  // as the calibration test (e2e_calibration_test.cpp)
// Scenario time: the eight (30 s accelerating + 1600 s) ends at ~1630 s; GNSS is cut 70 s into
// the transit and the leg is measured 550 s later, before the vehicle stops (~2300 s).
constexpr double kCutS = 1700.0;
constexpr double kMeasureS = 2250.0;
constexpr double kTrackSpeedMps = 1.5;
// The emulated DVL's bias (config/sim/realistic.toml), told to navd as bias_sigma_mps/bias_tau_s.
constexpr double kDvlBiasSigmaMps = 0.002, kDvlBiasTauS = 300.0;

TEST(E2eValidation, DeadReckoningDriftOnATransitIsWithinThreeTimesThePredicted) {
  System::Options o{kSpeed, 0.0,
                    {"--seed", "11", "--misalignment-deg", "-0.8,1.1,-2.4", "--scale-factor", "0.032", "--length-m",
                     "3400", "--gnss-outage", std::to_string(kCutS) + ",1000"},
                    kQuickAlignmentHeadingSigmaDeg};
  o.trajectory = "traj03-transit";
  System sys(o);
  ASSERT_TRUE(sys.start()) << sys.logs();
  const auto aligned = sys.wait_mode({"navigating"}, wall_for(600.0, kSpeed));
  ASSERT_TRUE(aligned && aligned->value("mode", "") == "navigating") << sys.logs();
  ASSERT_EQ(navctl(sys, "calibration start").exit_code, 0);

  // Accept at the first convergence (a refused accept: the state changed under it, poll again).
  std::optional<json> converged;
  poll_until(
      [&] {
        const auto st = sys.status();
        if (!st || (*st)["calibration"].value("state", "") != "converged") return false;
        if (navctl(sys, "calibration accept").exit_code != 0) return false;
        converged = st;
        return true;
      },
      wall_for(kCutS, kSpeed));
  ASSERT_TRUE(converged) << "not converged and accepted before the GNSS cut" << sys.logs();
  const json& cal = (*converged)["calibration"];
  ASSERT_TRUE(cal["predicted_drift_percent_dt"].is_number()) << cal.dump();
  const double predicted_percent = cal["predicted_drift_percent_dt"].get<double>();
  EXPECT_GT(predicted_percent, 0.0);
  EXPECT_LT(predicted_percent, 1.0) << "a converged calibration implies less than 1 % of distance";
  const double converged_at_s = truth_time_s(*converged);
  ASSERT_LT(converged_at_s, kCutS) << converged->dump();

  // The error at the cut and at the end of the leg, against the truth.
  const auto at_cut = status_at_truth_s(sys, kCutS, kSpeed);
  ASSERT_TRUE(at_cut) << sys.logs();
  const auto e0 = horizontal_error_m(sys, *at_cut);
  const auto at_end = status_at_truth_s(sys, kMeasureS, kSpeed);
  ASSERT_TRUE(at_end) << sys.logs();
  EXPECT_NE(at_end->value("mode", ""), "navigating") << "GNSS is cut: navd must say it dead-reckons";
  const auto e1 = horizontal_error_m(sys, *at_end);
  ASSERT_TRUE(e0 && e1);
  const double leg_s = truth_time_s(*at_end) - truth_time_s(*at_cut);
  const double distance_m = kTrackSpeedMps * leg_s;
  const double drift_m = std::hypot((*e1)[0] - (*e0)[0], (*e1)[1] - (*e0)[1]);
  const double bias_margin_m = 3.0 * kDvlBiasSigmaMps * std::sqrt(2.0 * kDvlBiasTauS * leg_s);
  const double bound_m = 3.0 * predicted_percent / 100.0 * distance_m + bias_margin_m;
  std::cout << "[validation] converged at " << converged_at_s << " s, predicted " << predicted_percent
            << " % DT; leg " << leg_s << " s, " << distance_m << " m dead-reckoned: drift " << drift_m << " m = "
            << 100.0 * drift_m / distance_m << " % DT (bound " << bound_m << " m); navd sigma at the end "
            << horizontal_sigma_m(*at_end) << " m\n";
  EXPECT_LE(drift_m, bound_m) << "at the cut " << at_cut->dump() << "\nat the end " << at_end->dump();
  // And the sigma navd claims at the end covers the error it has.
  EXPECT_EQ(position_outside_sigma(sys, *at_end, 2.0), "") << at_end->dump();
}

}  // namespace
