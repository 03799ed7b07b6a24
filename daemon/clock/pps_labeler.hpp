// SPDX-License-Identifier: Apache-2.0
// Pairs PPS edges with the GNSS second they begin. An edge is accepted when its spacing from
// the previous accepted (or the previous raw) edge is a whole number of seconds within
// pps_period_tolerance_s; the pairing follows ClockOptions::pps_message_before_edge:
//  - false (default): the ZDA/RMC that follows the edge within pps_label_max_age_s names it
//    (the sentence's time floored to the second is the second that began at the edge);
//  - true: the sentence that precedes the edge within pps_label_max_age_s names it.
// Only the first sentence of each second takes part (GGA, RMC, ZDA of one epoch name the same
// second). Every edge and second that cannot be paired is counted, never guessed. Pure.
#pragma once
#include <cstdint>
#include <optional>

#include "daemon/config/options.hpp"

namespace navd {
class UtcClock;
}  // namespace navd

namespace navd::clock_detail {

struct PpsLabel {
  std::int64_t edge_mono_ns = 0;
  std::int64_t second_utc_ns = 0;  ///< UTC (Unix ns, whole second) that began at the edge
};

struct PpsLabelerCounters {
  std::uint64_t edges = 0;
  std::uint64_t rejected = 0;             ///< spacing not a whole number of seconds
  std::uint64_t unlabelled = 0;           ///< accepted edges no GNSS second named
  std::uint64_t seconds_without_edge = 0; ///< GNSS seconds without an edge while PPS is expected
  std::uint64_t labelled = 0;
};

class PpsLabeler {
 public:
  friend class navd::UtcClock;  // its checkpoint (utc_clock_state.cpp)
  explicit PpsLabeler(const ClockOptions& options);

  /// `mono_per_utc_second_ns`: the monotonic length of one UTC second as currently estimated
  /// (1e9 without an estimate), so that the period check holds across a gap of several seconds.
  std::optional<PpsLabel> on_edge(std::int64_t edge_mono_ns, double mono_per_utc_second_ns);
  /// A GNSS second (UTC floored to the second) received at t_rx.
  std::optional<PpsLabel> on_second(std::int64_t second_utc_ns, std::int64_t t_rx_mono_ns);

  const PpsLabelerCounters& counters() const { return counters_; }
  bool have_edge() const { return have_raw_; }
  std::int64_t last_edge_mono_ns() const { return last_raw_; }

 private:
  void expire(std::int64_t now_mono_ns);
  bool pps_expected(std::int64_t now_mono_ns) const;
  bool whole_seconds(std::int64_t spacing_ns, double second_ns) const;

  bool before_edge_;
  std::int64_t max_age_ns_;
  double tolerance_ns_;
  bool expected_always_;
  std::int64_t stale_ns_;

  bool have_accepted_ = false, have_raw_ = false;
  std::int64_t last_accepted_ = 0, last_raw_ = 0;
  bool pending_edge_ = false;  // after-edge mode: an accepted edge waiting for its second
  std::int64_t pending_edge_mono_ = 0;
  bool pending_second_ = false;  // before-edge mode: a second waiting for its edge
  std::int64_t pending_second_utc_ = 0, pending_second_rx_ = 0;
  bool have_second_ = false;
  std::int64_t last_second_ = 0;
  PpsLabelerCounters counters_;
};

}  // namespace navd::clock_detail
