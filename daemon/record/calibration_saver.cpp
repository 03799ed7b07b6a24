// SPDX-License-Identifier: Apache-2.0
#include "daemon/record/calibration_saver.hpp"

#include <utility>

namespace navd::record {

CalibrationSaver::CalibrationSaver(SaveFn save) : save_(std::move(save)) {
  if (!save_)
    save_ = [](const std::string& path, const StoredCalibration& stored) { return save_calibration(path, stored); };
  thread_ = std::thread([this] { run(); });
}

CalibrationSaver::~CalibrationSaver() {
  {
    std::lock_guard lock(mutex_);
    stop_ = true;
  }
  wake_.notify_one();
  thread_.join();
}

void CalibrationSaver::save(std::string path, StoredCalibration stored, DoneFn done) {
  {
    std::lock_guard lock(mutex_);
    jobs_.push_back(Job{std::move(path), std::move(stored), std::move(done)});
  }
  wake_.notify_one();
}

void CalibrationSaver::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    wake_.wait(lock, [this] { return stop_ || !jobs_.empty(); });
    if (jobs_.empty()) return;  // stop_ and nothing left to save
    Job job = std::move(jobs_.front());
    jobs_.pop_front();
    lock.unlock();
    const SaveResult r = save_(job.path, job.stored);
    if (job.done) job.done(r);
    lock.lock();
  }
}

}  // namespace navd::record
