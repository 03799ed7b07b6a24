// SPDX-License-Identifier: Apache-2.0
// Saves the calibration store on a thread of its own: a save fsyncs twice (the file and its
// directory), which on a busy or failing disk takes as long as the disk wants, and the thread
// that asks (the Asio loop) also stamps the sensor bytes. Saves run one at a time in the order
// asked, so the last one asked is the file that remains; the result goes to a callback that the
// caller posts back to its own thread.
#pragma once
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <thread>

#include "daemon/record/calibration_store.hpp"

namespace navd::record {

class CalibrationSaver {
 public:
  using SaveFn = std::function<SaveResult(const std::string& path, const StoredCalibration& stored)>;
  using DoneFn = std::function<void(const SaveResult&)>;

  /// `save` defaults to save_calibration() with kDefaultMaxHistory (a test makes it slow).
  explicit CalibrationSaver(SaveFn save = {});
  /// Finishes every save asked for: an accepted calibration is never left unsaved at exit.
  ~CalibrationSaver();
  CalibrationSaver(const CalibrationSaver&) = delete;
  CalibrationSaver& operator=(const CalibrationSaver&) = delete;

  /// Queues a save of a copy of `stored`; `done` runs on the saver's thread afterwards.
  void save(std::string path, StoredCalibration stored, DoneFn done);

 private:
  struct Job {
    std::string path;
    StoredCalibration stored;
    DoneFn done;
  };
  void run();

  SaveFn save_;
  std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<Job> jobs_;
  bool stop_ = false;
  std::thread thread_;
};

}  // namespace navd::record
