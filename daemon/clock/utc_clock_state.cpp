// SPDX-License-Identifier: Apache-2.0
// UtcClock's state as named values: the PPS labeler, both offset fits, the jump candidates and
// the counters. Configuration-derived members (latencies, tolerances) are not state.
#include <stdexcept>

#include "daemon/clock/utc_clock.hpp"

namespace navd {

using nav::archive_integer;
using nav::archive_real;

namespace {

void optional(nav::StateArchive& a, const std::string& name, std::optional<std::int64_t>& v) {
  std::int64_t x[2] = {v.has_value(), v.value_or(0)};
  a.integers(name, x, 2);
  v = x[0] ? std::optional<std::int64_t>(x[1]) : std::nullopt;
}

}  // namespace

void UtcClock::visit_fit(nav::StateArchive& a, const std::string& p, clock_detail::OffsetFit& f) {
  std::array<std::int64_t, 2 * clock_detail::OffsetFit::kCapacity> pairs{};
  for (std::size_t i = 0; i < f.pairs_.size(); ++i) pairs[2 * i] = f.pairs_[i].mono_ns, pairs[2 * i + 1] = f.pairs_[i].offset_ns;
  a.integers(p + "pairs", pairs.data(), pairs.size());
  for (std::size_t i = 0; i < f.pairs_.size(); ++i) f.pairs_[i] = {pairs[2 * i], pairs[2 * i + 1]};
  archive_integer(a, p + "head", f.head_);
  archive_integer(a, p + "count", f.count_);
  if (a.reading() && (f.head_ >= f.pairs_.size() || f.count_ > f.pairs_.size()))
    throw std::invalid_argument(p + "head or count beyond the fit's capacity");
  archive_integer(a, p + "latest_mono", f.latest_mono_);
  archive_integer(a, p + "fitted", f.fitted_);
  archive_integer(a, p + "ref_mono", f.ref_mono_);
  archive_integer(a, p + "ref_offset", f.ref_offset_);
  archive_real(a, p + "a", f.a_);
  archive_real(a, p + "slope", f.slope_);
  archive_real(a, p + "rms_ns", f.rms_ns_);
  archive_integer(a, p + "slope_fitted", f.slope_fitted_);
}

void UtcClock::visit_state(nav::StateArchive& a, const std::string& p) {
  clock_detail::PpsLabeler& l = labeler_;
  archive_integer(a, p + "pps.have_accepted", l.have_accepted_);
  archive_integer(a, p + "pps.have_raw", l.have_raw_);
  archive_integer(a, p + "pps.last_accepted", l.last_accepted_);
  archive_integer(a, p + "pps.last_raw", l.last_raw_);
  archive_integer(a, p + "pps.pending_edge", l.pending_edge_);
  archive_integer(a, p + "pps.pending_edge_mono", l.pending_edge_mono_);
  archive_integer(a, p + "pps.pending_second", l.pending_second_);
  archive_integer(a, p + "pps.pending_second_utc", l.pending_second_utc_);
  archive_integer(a, p + "pps.pending_second_rx", l.pending_second_rx_);
  archive_integer(a, p + "pps.have_second", l.have_second_);
  archive_integer(a, p + "pps.last_second", l.last_second_);
  clock_detail::PpsLabelerCounters& lc = l.counters_;
  std::uint64_t* lcs[] = {&lc.edges, &lc.rejected, &lc.unlabelled, &lc.seconds_without_edge, &lc.labelled};
  static_assert(sizeof(lc) == sizeof(lcs), "a labeler counter is not in this list");
  for (std::size_t i = 0; i < std::size(lcs); ++i) archive_integer(a, p + "pps.counter." + std::to_string(i), *lcs[i]);
  visit_fit(a, p + "pps_fit.", pps_fit_);
  visit_fit(a, p + "gnss_fit.", gnss_fit_);
  archive_integer(a, p + "have_epoch", have_epoch_);
  archive_integer(a, p + "last_epoch_utc", last_epoch_utc_);
  optional(a, p + "gnss_jump_candidate", gnss_jump_candidate_);
  optional(a, p + "pps_jump_candidate", pps_jump_candidate_);
  archive_integer(a, p + "have_label", have_label_);
  archive_integer(a, p + "last_label_mono", last_label_mono_);
  archive_real(a, p + "last_innovation_ns", last_innovation_ns_);
  UtcClockStatus& c = counters_;
  archive_integer(a, p + "status.state", c.state);
  archive_integer(a, p + "status.valid", c.valid);
  double r[3] = {c.offset_s, c.jitter_s, c.drift_ppm};
  a.reals(p + "status.values", r, 3);
  c.offset_s = r[0], c.jitter_s = r[1], c.drift_ppm = r[2];
  std::uint64_t* cs[] = {&c.pps_edges,           &c.pps_rejected, &c.pps_unlabelled,       &c.pps_labelled,
                         &c.seconds_without_edge, &c.label_contradictions, &c.utc_jumps,    &c.gnss_times,
                         &c.gnss_contradictions, &c.gnss_rejected, &c.time_of_day_without_date, &c.bad_edges};
  for (std::size_t i = 0; i < std::size(cs); ++i) archive_integer(a, p + "status.counter." + std::to_string(i), *cs[i]);
}

}  // namespace navd
