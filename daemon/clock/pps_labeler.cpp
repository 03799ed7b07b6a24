// SPDX-License-Identifier: Apache-2.0
#include "daemon/clock/pps_labeler.hpp"

#include <cmath>

namespace navd::clock_detail {
namespace {
std::int64_t to_ns(double s) { return std::isfinite(s) ? std::llround(s * 1e9) : 0; }
}  // namespace

PpsLabeler::PpsLabeler(const ClockOptions& o)
    : before_edge_(o.pps_message_before_edge),
      max_age_ns_(to_ns(o.pps_label_max_age_s)),
      tolerance_ns_(std::isfinite(o.pps_period_tolerance_s) ? o.pps_period_tolerance_s * 1e9 : 0.0),
      expected_always_(o.pps_expected),
      stale_ns_(to_ns(o.utc_stale_after_s)) {}

bool PpsLabeler::pps_expected(std::int64_t now) const {
  return expected_always_ || (have_raw_ && now - last_raw_ <= stale_ns_);
}

bool PpsLabeler::whole_seconds(std::int64_t spacing_ns, double second_ns) const {
  const double d = static_cast<double>(spacing_ns);
  const double n = std::round(d / second_ns);
  return n >= 1.0 && std::abs(d - n * second_ns) <= tolerance_ns_;
}

void PpsLabeler::expire(std::int64_t now) {
  if (pending_edge_ && now - pending_edge_mono_ > max_age_ns_) {
    pending_edge_ = false;
    ++counters_.unlabelled;
  }
  if (pending_second_ && now - pending_second_rx_ > max_age_ns_) {
    pending_second_ = false;
    if (pps_expected(now)) ++counters_.seconds_without_edge;
  }
}

std::optional<PpsLabel> PpsLabeler::on_edge(std::int64_t e, double second_ns) {
  if (!(second_ns > 0.5e9 && second_ns < 1.5e9)) second_ns = 1e9;
  expire(e);
  ++counters_.edges;
  // Against the last accepted edge (a glitch between two good edges is refused alone) or the
  // last raw one (after a phase change the new train is accepted from its second edge on); a
  // train silent for longer than the stale time starts afresh.
  const bool ok = !have_accepted_ || e - last_accepted_ > stale_ns_ ||
                  whole_seconds(e - last_accepted_, second_ns) ||
                  (have_raw_ && whole_seconds(e - last_raw_, second_ns));
  have_raw_ = true;
  last_raw_ = e;
  if (!ok) {
    ++counters_.rejected;
    return std::nullopt;
  }
  have_accepted_ = true;
  last_accepted_ = e;
  if (!before_edge_) {
    if (pending_edge_) ++counters_.unlabelled;
    pending_edge_ = true;
    pending_edge_mono_ = e;
    return std::nullopt;
  }
  if (pending_second_ && e >= pending_second_rx_) {
    pending_second_ = false;
    ++counters_.labelled;
    return PpsLabel{e, pending_second_utc_};
  }
  ++counters_.unlabelled;
  return std::nullopt;
}

std::optional<PpsLabel> PpsLabeler::on_second(std::int64_t second_utc, std::int64_t t_rx) {
  expire(t_rx);
  if (have_second_ && second_utc == last_second_) return std::nullopt;  // same epoch, later sentence
  have_second_ = true;
  last_second_ = second_utc;
  if (!before_edge_) {
    if (pending_edge_ && t_rx >= pending_edge_mono_) {
      pending_edge_ = false;
      ++counters_.labelled;
      return PpsLabel{pending_edge_mono_, second_utc};
    }
    if (pps_expected(t_rx)) ++counters_.seconds_without_edge;
    return std::nullopt;
  }
  if (pending_second_ && pps_expected(t_rx)) ++counters_.seconds_without_edge;
  pending_second_ = true;
  pending_second_utc_ = second_utc;
  pending_second_rx_ = t_rx;
  return std::nullopt;
}

}  // namespace navd::clock_detail
