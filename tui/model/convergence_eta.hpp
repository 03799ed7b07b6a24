// SPDX-License-Identifier: Apache-2.0
// How long the pilot must keep manoeuvring: the time (and distance at the pace so far) until
// every required parameter's sigma reaches its threshold, from the sigma trend in the plots'
// history. While a manoeuvre excites a parameter its information 1/sigma^2 grows about linearly
// with the data (the information of independent measurements adds up: the information form of
// the Kalman filter, Bar-Shalom, Li and Kirubarajan, "Estimation with Applications to Tracking
// and Navigation", 2001), so a
// straight line fitted to 1/sigma^2 against time over the recent samples, extrapolated to
// 1/threshold^2, says when sigma gets there. navd may tighten a threshold as the calibration
// goes on (a drift target), so the line is fitted to (threshold/sigma)^2, each sample with the
// threshold of its time, and extrapolated to 1. The progress is then the time collected over the
// time collected plus the time still needed: linear in the pilot's clock, unlike navd's
// information ratio, which reads 78 % after half a minute of a ten-minute calibration. Pure.
#pragma once
#include <cstddef>

#include "protocol/status.hpp"
#include "tui/model/plot_store.hpp"

namespace navd::tui {

struct ConvergenceEta {
  enum class State {
    not_collecting,  ///< no calibration collecting: nothing to estimate
    estimating,      ///< too few samples for a trend yet
    converging,      ///< remaining_s is the estimate (at the recent rate; may be hours early on)
    stalled,         ///< the limiting parameter's sigma does not fall: the manoeuvre adds nothing
    at_threshold,    ///< every required sigma is below its threshold: navd waits for stability
    converged,
  } state = State::not_collecting;
  double remaining_s = protocol::kUnknown;  ///< until the last required sigma reaches its threshold
  double remaining_m = protocol::kUnknown;  ///< the same at the manoeuvre's mean speed so far (unknown at rest)
  double fraction = 0.0;                    ///< 0..1 on the time scale; 1 only when converged
  std::size_t limiting = 4;                 ///< the parameter that takes longest (0..3), 4: none
};

/// Samples a trend needs, and the recent span it is fitted over.
inline constexpr std::size_t kEtaMinSamples = 8;
inline constexpr double kEtaMinSpan_s = 20.0;
inline constexpr double kEtaWindow_s = 120.0;
/// Beyond this the time to go is said as "over 4 h at this rate", not as a time to plan with.
inline constexpr double kEtaPlannable_s = 4.0 * 3600.0;

/// The estimate for the calibration `c` from `store`'s sigma history (the same calibration's).
ConvergenceEta estimate_convergence(const PlotStore& store, const protocol::CalibrationInfo& c);

}  // namespace navd::tui
