// SPDX-License-Identifier: Apache-2.0
// Writes calibration checkpoints on a thread of its own, so that the fsync never runs on the
// I/O thread that stamps sensor bytes. offer() keeps only the newest checkpoint: a slow disk
// skips intermediate ones, never queues them. discard() removes the file (the calibration ended).
#pragma once
#include <condition_variable>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "daemon/record/calibration_checkpoint.hpp"

namespace navd::record {

class CheckpointWriter {
 public:
  /// `on_error` is called from the writer thread with each failure's text.
  CheckpointWriter(std::string path, std::function<void(const std::string&)> on_error);
  ~CheckpointWriter();
  CheckpointWriter(const CheckpointWriter&) = delete;
  CheckpointWriter& operator=(const CheckpointWriter&) = delete;

  void offer(const CalibrationCheckpoint& c);
  void discard();
  /// Blocks until everything offered so far is on disk (or failed).
  void flush();
  const std::string& path() const { return path_; }
  std::uint64_t written() const;

 private:
  void run();

  std::string path_;
  std::function<void(const std::string&)> on_error_;
  mutable std::mutex mu_;
  std::condition_variable cv_;
  std::optional<CalibrationCheckpoint> pending_;
  bool discard_pending_ = false;
  bool busy_ = false;
  bool stop_ = false;
  std::uint64_t written_ = 0;
  std::thread thread_;
};

}  // namespace navd::record
