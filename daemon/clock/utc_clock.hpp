// SPDX-License-Identifier: Apache-2.0
// The UTC <-> CLOCK_MONOTONIC mapping, from PPS edges labelled with GNSS seconds or, without
// PPS, from GNSS sentence receive times minus ClockOptions::gnss_sentence_latency_s.
//
// Two fits of offset = UTC - monotonic (daemon/clock/offset_fit.hpp, last 16 pairs each):
//  - PPS: (edge, labelled second) pairs; the slope is the monotonic clock's rate error against
//    UTC (fitted once the pairs span 2 s). Accuracy: the edge jitter.
//  - GNSS: (t_rx - latency, sentence time) for the first sentence of each epoch; the slope is
//    taken from the PPS fit when there is one, else 0. Accuracy: the latency's variation and
//    its configured error.
// The PPS fit answers while it is no more than utc_stale_after_s older than the GNSS data,
// else the GNSS fit. Labels are checked: a label that disagrees with the GNSS sentence time
// by more than 0.5 s is refused (with the default convention that is a receiver sending its
// time before the pulse: see pps_message_before_edge); a label or sentence that contradicts
// its own fit by more than 0.5 s is a jump (leap second, receiver reset) once the next one
// confirms it: the fit is re-anchored and the jump counted. A single contradicting value is
// refused and counted (a stale sentence must not shift the clock by a second).
//
// Sync state at a given time: pps+gnss while an edge was labelled within pps_fresh_s; gnss
// while a GNSS time arrived within utc_stale_after_s; none otherwise. What a user gets with
// none: the mapping still answers from the last fit there was (underwater the vehicle keeps
// time from its last sync, as a commercial INS does: the monotonic clock's drift is a few ppm,
// the fitted rate removes most of it), and map() says it is stale, so outputs can say the
// time is held over; only when there never was a fit does it answer nothing.
//
// Answers are UTC between 1980-01-06 and 2200-01-01 (GNSS times outside are refused as
// absurd); arithmetic overflow gives no answer, never a wrapped one.
//
// Pure: no clock reads; every time is passed in. CLOCK_MONOTONIC ns and UTC (Unix ns, leap
// seconds as the receiver gives them) are separate int64 quantities.
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "daemon/clock/offset_fit.hpp"
#include "daemon/clock/pps_labeler.hpp"
#include "daemon/config/options.hpp"
#include "daemon/state/health.hpp"
#include "nav/navigator_state.hpp"

namespace navd {

struct UtcMapping {
  std::int64_t utc_unix_ns = 0;
  std::int64_t mono_ns = 0;
  SyncState source = SyncState::none;  ///< the fit that answered: pps_gnss or gnss
  bool stale = false;                  ///< > utc_stale_after_s from that fit's newest data
};

struct UtcClockStatus {
  SyncState state = SyncState::none;
  bool valid = false;          ///< a mapping exists (even if stale)
  double offset_s = 0.0;       ///< latest label (or sentence, without PPS) minus the prediction before it
  double jitter_s = 0.0;       ///< rms residual of the fit that answers
  double drift_ppm = 0.0;      ///< > 0: the monotonic clock runs fast against UTC (PPS fit only)
  std::uint64_t pps_edges = 0;
  std::uint64_t pps_rejected = 0;          ///< off period
  std::uint64_t pps_unlabelled = 0;        ///< accepted edges without a GNSS second
  std::uint64_t pps_labelled = 0;
  std::uint64_t seconds_without_edge = 0;  ///< GNSS seconds without an edge while PPS is expected
  std::uint64_t label_contradictions = 0;  ///< labels refused: > 0.5 s from the GNSS time or an unconfirmed jump
  std::uint64_t utc_jumps = 0;             ///< confirmed jumps of the answering fit: re-anchored
  std::uint64_t gnss_times = 0;            ///< time-carrying sentences accepted
  std::uint64_t gnss_contradictions = 0;   ///< sentences > 0.5 s off the GNSS fit, not yet confirmed
  std::uint64_t gnss_rejected = 0;         ///< absurd times (before 1980, after 2200, bad time of day)
  std::uint64_t time_of_day_without_date = 0;  ///< time-of-day sentences before any dated one
  std::uint64_t bad_edges = 0;             ///< edge stamps that are not a monotonic time
};

class UtcClock {
 public:
  explicit UtcClock(const ClockOptions& options);

  /// A PPS edge on CLOCK_MONOTONIC (libgpiod line events).
  void on_pps_edge(std::int64_t edge_mono_ns);
  /// A kernel PPS edge (CLOCK_REALTIME); the caller samples realtime - monotonic when reading it.
  void on_pps_edge_realtime(std::int64_t edge_realtime_ns, std::int64_t realtime_minus_mono_ns);
  /// A dated GNSS time (ZDA, RMC date + time) received at t_rx.
  void on_gnss_time(std::int64_t utc_unix_ns_of_sentence, std::int64_t t_rx_mono_ns);
  /// A time of day only (GGA, GLL, GST): dated through the current mapping, nearest day.
  void on_gnss_time_of_day(std::int64_t ns_of_day, std::int64_t t_rx_mono_ns);

  std::optional<std::int64_t> utc_from_mono(std::int64_t mono_ns) const;
  std::optional<std::int64_t> mono_from_utc(std::int64_t utc_unix_ns) const;
  /// The monotonic time of a time of day, the day chosen nearest to near_mono_ns (a GGA's time
  /// of validity is at most a few seconds before its receive stamp).
  std::optional<std::int64_t> mono_from_time_of_day(std::int64_t ns_of_day, std::int64_t near_mono_ns) const;
  /// utc_from_mono with the fit that answered and whether it is stale.
  std::optional<UtcMapping> map(std::int64_t mono_ns) const;

  UtcClockStatus status(std::int64_t now_mono_ns) const;
  /// The UTC part of the time-sync health (all but the imu_* fields).
  void fill(TimeSyncHealth& health, std::int64_t now_mono_ns) const;
  /// Every field the edges and sentences change, both ways (a recording's checkpoint,
  /// utc_clock_state.cpp); names begin with `prefix`. A reader throws std::invalid_argument.
  void visit_state(nav::StateArchive& a, const std::string& prefix);

 private:
  const clock_detail::OffsetFit* answering() const;
  static void visit_fit(nav::StateArchive& a, const std::string& prefix, clock_detail::OffsetFit& f);
  void add_label(const clock_detail::PpsLabel& label);
  std::optional<std::int64_t> dated(std::int64_t ns_of_day, std::int64_t near_mono_ns) const;

  ClockOptions options_;
  std::int64_t latency_ns_, stale_ns_, fresh_ns_;
  clock_detail::PpsLabeler labeler_;
  clock_detail::OffsetFit pps_fit_, gnss_fit_;
  bool have_epoch_ = false;
  std::int64_t last_epoch_utc_ = 0;
  std::optional<std::int64_t> gnss_jump_candidate_, pps_jump_candidate_;  // offsets awaiting confirmation
  bool have_label_ = false;
  std::int64_t last_label_mono_ = 0;
  double last_innovation_ns_ = 0.0;
  UtcClockStatus counters_;  // counter fields only; state etc. computed in status()
};

}  // namespace navd
