// SPDX-License-Identifier: Apache-2.0
// Keeps the calibration in progress across a navd restart: every few seconds of calibrate mode
// the I/O thread hands the snapshot's estimates, sigma and manoeuvre, the stability window and
// the plots' history rows sampled since the checkpoint before to a checkpoint writer thread,
// which keeps the whole history and does the disk I/O (hours of history are never copied on
// the I/O thread); when the
// calibration ends the checkpoint is removed. At start, a checkpoint written within
// [calibration] resume_within_s becomes a resume command for the engine (with the window) and a
// history to restore (daemon/record/calibration_checkpoint.hpp has the file).
#pragma once
#include <cstdint>
#include <optional>
#include <string>

#include "daemon/app/calibration_resume_window.hpp"
#include "daemon/config/options.hpp"
#include "daemon/control/calibration_history.hpp"
#include "daemon/core/engine_command.hpp"
#include "daemon/state/snapshot.hpp"
#include "daemon/record/checkpoint_writer.hpp"

namespace navd {

class CalibrationResumer {
 public:
  static constexpr double kPeriod_s = 2.0;

  explicit CalibrationResumer(const DaemonConfig& cfg);

  /// The resume command for the engine when a usable checkpoint is on disk (logs what it found).
  std::optional<EngineCommand> startup_command(std::uint64_t id, nav::Time t_rx);
  /// The checkpoint's history (once, after startup_command found one), for CalibrationHistory::restore.
  std::optional<protocol::History> take_restored_history();
  /// The engine's reply to the resume command: true if `r` was it (logged here).
  bool on_reply(const EngineReply& r);
  /// Every snapshot polled from the navigation thread (the stability window is followed here).
  void observe(const NavSnapshot& s) { window_.observe(s.calibration); }
  /// Once a second from the I/O thread: checkpoint (every kPeriod_s) or remove.
  void tick(const NavSnapshot& s, double now_s, const CalibrationHistory& history);
  /// History rows copied on the calling thread by the checkpoints so far: all of them for the
  /// first checkpoint of a calibration, then only those sampled since the one before.
  std::uint64_t history_rows_copied() const { return rows_copied_; }

 private:
  /// The history rows the writer does not have yet (all of them when earlier ones changed).
  std::optional<record::HistoryUpdate> history_update(const NavSnapshot& s, const CalibrationHistory& history);

  double within_s_;
  record::CheckpointWriter writer_;
  ResumeWindowTracker window_;
  std::optional<protocol::History> restored_history_;
  std::uint64_t missed_reported_ = 0;
  std::optional<std::uint64_t> pending_id_;  ///< resume command not answered yet
  bool file_may_exist_ = true;               ///< a leftover (stale, corrupt) is removed too
  double last_write_s_ = -1e300;
  /// What the writer has of the history: up to which row, at which revision (none: a replace next).
  struct Handed {
    std::uint64_t revision = 0;
    std::uint64_t end_row = 0;
  };
  std::optional<Handed> handed_;
  std::uint64_t rows_copied_ = 0;
};

}  // namespace navd
