// SPDX-License-Identifier: Apache-2.0
// The calibration's history for clients that connect mid-way (the TUI's plots after a
// reconnect): the four parameters and the track, sampled every period_s of solution time while
// a calibration runs, in a ring allocated once (default span 4 h). A new calibration (start,
// generation or start time changed) clears it; after accept/reject the last one stays readable.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <vector>

#include "daemon/state/snapshot.hpp"
#include "protocol/history.hpp"

namespace navd {

class CalibrationHistory {
 public:
  static constexpr double kDefaultSpan_s = 4.0 * 3600.0;

  /// period_s <= 0 or not finite is taken as 1 s; capacity 0 = kDefaultSpan_s / period_s.
  explicit CalibrationHistory(double period_s, std::size_t capacity = 0);

  void observe(const NavSnapshot& snap);
  protocol::History history() const { return history_since(0); }
  /// The same with only the rows numbered `from_row` and later (rows are numbered in the order
  /// they were sampled, over every calibration of this object; those that left the ring are not).
  protocol::History history_since(std::uint64_t from_row) const;
  /// The number the next row sampled will have.
  std::uint64_t end_row() const { return pushed_; }
  /// The number of the oldest row in the ring.
  std::uint64_t oldest_row() const { return pushed_ - size_; }
  /// Changes when rows already sampled change or go other than by the ring's overwriting (a new
  /// calibration, a restore, a time shift): rows taken at an older revision are taken again.
  std::uint64_t revision() const { return revision_; }
  /// The history checkpointed before a navd restart: taken over (instead of starting empty) by
  /// the first resumed calibration observed, its times moved to the new process's time base
  /// (the same time since the calibration started) and resumed_t_s set where it ends.
  void restore(protocol::History h);

  /// A calibration runs, and its generation (the history()'s fields, without copying the rows).
  bool active() const { return active_; }
  std::uint32_t generation() const { return generation_; }
  std::size_t size() const { return size_; }
  std::size_t capacity() const { return ring_.size(); }

 private:
  struct Row {
    double t_s = 0.0;
    std::array<protocol::ParameterSample, 4> params{};
    double north_m = 0.0, east_m = 0.0, heading_deg = 0.0;
  };
  void restart(const NavSnapshot& snap);
  void adopt_restored(const NavSnapshot& snap);
  void shift_times(double dt_s);
  void set_origin(const nav::Geodetic& origin);
  void push(const Row& row);

  double period_s_;
  std::vector<Row> ring_;
  std::size_t head_ = 0, size_ = 0;
  std::uint64_t pushed_ = 0;    ///< rows sampled (or restored) so far
  std::uint64_t revision_ = 0;
  bool truncated_ = false;
  bool active_ = false;
  bool ever_ = false;
  std::uint32_t generation_ = 0;
  nav::Time started_;
  nav::Geodetic origin_;
  double metres_per_rad_lat_ = 0.0, metres_per_rad_lon_ = 0.0;
  nav::Time last_sample_;
  bool have_sample_ = false;
  std::optional<protocol::History> pending_restore_;  ///< until a resumed calibration is seen
  bool restored_ = false;                             ///< this calibration's rows came from it
  std::size_t restored_rows_ = 0;                     ///< the oldest rows in the ring that did
  std::optional<double> resumed_t_s_;
};

}  // namespace navd
