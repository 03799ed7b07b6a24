// SPDX-License-Identifier: Apache-2.0
// Writes calibration checkpoints on a thread of its own, so that neither the fsync nor the copy
// and formatting of the plots' history run on the I/O thread that stamps sensor bytes. offer()
// keeps only the newest checkpoint: a slow disk skips intermediate ones, never queues them. The
// history comes as updates (daemon/record/history_update.hpp): the writer keeps the whole of it
// and extends it by each update, all of them in order, written or skipped. discard() removes the
// file (the calibration ended).
#pragma once
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "daemon/record/calibration_checkpoint.hpp"
#include "daemon/record/history_update.hpp"

namespace navd::record {

class CheckpointWriter {
 public:
  /// `on_error` is called from the writer thread with each failure's text.
  CheckpointWriter(std::string path, std::function<void(const std::string&)> on_error);
  ~CheckpointWriter();
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  /// `c` with its history whole (a copy of it: for callers without a history of their own).
  void offer(const CalibrationCheckpoint& c);
  /// `c` (its history field unused) with the update of the history written with it; nullopt:
  /// written without a history (and the next update must be a replace).
  void offer(CalibrationCheckpoint c, std::optional<HistoryUpdate> history);
  void discard();
  /// Blocks until everything offered so far is on disk (or failed).
  void flush();
  const std::string& path() const { return path_; }
  std::uint64_t written() const;

 private:
  void run();
  /// Writer thread: the queued updates applied to history_ (nullopt entries clear it).
  void apply(std::vector<std::optional<HistoryUpdate>>& updates);

  std::string path_;
  std::function<void(const std::string&)> on_error_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::optional<CalibrationCheckpoint> pending_;
  std::vector<std::optional<HistoryUpdate>> updates_;  ///< since the writer last took them, oldest first
  bool discard_pending_ = false;
  bool busy_ = false;
  bool stop_ = false;
  std::uint64_t written_ = 0;
  std::optional<HistoryUpdate> history_;  ///< writer thread only: the history of the newest checkpoint
  std::thread thread_;
};

}  // namespace navd::record
