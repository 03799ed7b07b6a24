// SPDX-License-Identifier: Apache-2.0
#include "tui/model/convergence_eta.hpp"

#include <algorithm>
#include <cmath>

#include "protocol/parameters.hpp"

namespace navd::tui {

namespace {

// Information that grew by less than this fraction over the fitted span is not growing: the
// manoeuvre adds nothing to that parameter (sigma flat).
constexpr double kMinGrowth = 0.01;
// Below this mean speed while collecting the vehicle is held, not manoeuvring.
constexpr double kMinPace_mps = 0.1;

struct Trend {
  bool enough = false;
  double slope_per_s = 0.0;  ///< d(threshold^2/sigma^2)/dt
  double span_s = 0.0;
};

// Least-squares slope of the information ratio (threshold/sigma)^2 against time over the last
// kEtaWindow_s of `pts`: 1/sigma^2 scaled by the threshold of its time (`threshold_now` where a
// sample has none), so a threshold that navd tightens as it goes slows the estimate down.
Trend ratio_trend(const std::vector<ParamPoint>& pts, double threshold_now) {
  Trend tr;
  if (pts.empty()) return tr;
  const double t_end = pts.back().t_s;
  double n = 0, st = 0, sq = 0, stt = 0, stq = 0, t_first = t_end;
  for (auto it = pts.rbegin(); it != pts.rend() && it->t_s >= t_end - kEtaWindow_s; ++it) {
    if (!(std::isfinite(it->sigma) && it->sigma > 0.0 && std::isfinite(it->t_s))) continue;
    const double thr = std::isfinite(it->threshold) && it->threshold > 0.0 ? it->threshold : threshold_now;
    const double t = it->t_s - t_end, q = thr * thr / (it->sigma * it->sigma);
    n += 1;
    st += t;
    sq += q;
    stt += t * t;
    stq += t * q;
    t_first = it->t_s;
  }
  const double den = n * stt - st * st;
  if (n < static_cast<double>(kEtaMinSamples) || t_end - t_first < kEtaMinSpan_s || !(den > 0.0)) return tr;
  tr.enough = true;
  tr.slope_per_s = (n * stq - st * sq) / den;
  tr.span_s = t_end - t_first;
  return tr;
}

const protocol::CalibrationParameter* live(const protocol::CalibrationInfo& c, std::size_t i) {
  for (const auto& p : c.parameters)
    if (p.name == protocol::kParameterNames[i]) return &p;
  return nullptr;
}

}  // namespace

ConvergenceEta estimate_convergence(const PlotStore& store, const protocol::CalibrationInfo& c) {
  ConvergenceEta e;
  if (c.state == "converged") {
    e.state = ConvergenceEta::State::converged;
    e.fraction = 1.0;
    e.remaining_s = e.remaining_m = 0.0;
    return e;
  }
  if (c.state != "collecting") return e;
  bool estimating = false, stalled = false, any_left = false;
  double info_fraction = 1.0, longest = 0.0;
  std::size_t stalled_param = 4;
  for (std::size_t i = 0; i < 4; ++i) {
    const protocol::CalibrationParameter* q = live(c, i);
    if (!q || !q->required || q->excluded) continue;
    if (!(std::isfinite(q->sigma) && q->sigma > 0.0 && std::isfinite(q->threshold) && q->threshold > 0.0)) continue;
    if (q->sigma <= q->threshold) continue;
    any_left = true;
    const double info_now = 1.0 / (q->sigma * q->sigma), info_thr = 1.0 / (q->threshold * q->threshold);
    const double info_0 = std::isfinite(q->prior_sigma) && q->prior_sigma > q->threshold ? 1.0 / (q->prior_sigma * q->prior_sigma) : 0.0;
    info_fraction = std::min(info_fraction, std::clamp((info_now - info_0) / (info_thr - info_0), 0.0, 1.0));
    const Trend tr = ratio_trend(store.params[i], q->threshold);
    if (!tr.enough) {
      estimating = true;
      continue;
    }
    const double ratio_now = info_now / info_thr;  // (threshold/sigma)^2, 1 at convergence
    if (!(tr.slope_per_s * tr.span_s > kMinGrowth * ratio_now)) {
      stalled = true;
      if (stalled_param == 4) stalled_param = i;
      continue;
    }
    const double left_s = (1.0 - ratio_now) / tr.slope_per_s;
    if (left_s >= longest) {
      longest = left_s;
      e.limiting = i;
    }
  }
  if (!any_left) {
    e.state = ConvergenceEta::State::at_threshold;
    e.fraction = 0.99;
    e.remaining_s = e.remaining_m = 0.0;
    return e;
  }
  // The information fraction is on the time scale too while the information grows linearly.
  e.fraction = std::min(info_fraction, 0.99);
  if (stalled) {
    e.state = ConvergenceEta::State::stalled;
    e.limiting = stalled_param;
    return e;
  }
  if (estimating) {
    e.state = ConvergenceEta::State::estimating;
    e.limiting = 4;
    return e;
  }
  e.state = ConvergenceEta::State::converging;
  e.remaining_s = longest;
  const protocol::Manoeuvre& m = c.manoeuvre;
  // A distance only at a pace that moves the vehicle (at rest the time is all there is to say).
  const double pace_mps = m.collecting_s > 0.0 && m.distance_m > 0.0 ? m.distance_m / m.collecting_s : m.speed_mps;
  if (std::isfinite(pace_mps) && pace_mps >= kMinPace_mps) e.remaining_m = longest * pace_mps;
  const double collected_s = std::isfinite(m.collecting_s) && m.collecting_s > 0.0 ? m.collecting_s : 0.0;
  e.fraction = collected_s + longest > 0.0 ? std::min(collected_s / (collected_s + longest), 0.99) : 0.0;
  return e;
}

}  // namespace navd::tui
