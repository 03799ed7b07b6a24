// SPDX-License-Identifier: Apache-2.0
#include "daemon/record/checkpoint_writer.hpp"

namespace navd::record {

CheckpointWriter::CheckpointWriter(std::string path, std::function<void(const std::string&)> on_error)
    : path_(std::move(path)), on_error_(std::move(on_error)), thread_([this] { run(); }) {}

CheckpointWriter::~CheckpointWriter() {
  {
    std::lock_guard lock(mu_);
    stop_ = true;
  }
  cv_.notify_all();
  thread_.join();
}

void CheckpointWriter::offer(const CalibrationCheckpoint& c) {
  {
    std::lock_guard lock(mu_);
    pending_ = c;
    discard_pending_ = false;
  }
  cv_.notify_all();
}

void CheckpointWriter::discard() {
  {
    std::lock_guard lock(mu_);
    pending_.reset();
    discard_pending_ = true;
  }
  cv_.notify_all();
}

void CheckpointWriter::flush() {
  std::unique_lock lock(mu_);
  cv_.wait(lock, [this] { return stop_ || (!pending_ && !discard_pending_ && !busy_); });
}

std::uint64_t CheckpointWriter::written() const {
  std::lock_guard lock(mu_);
  return written_;
}

void CheckpointWriter::run() {
  std::unique_lock lock(mu_);
  for (;;) {
    cv_.wait(lock, [this] { return stop_ || pending_ || discard_pending_; });
    // On stop the last offered checkpoint is still written: a clean stop keeps it too.
    if (!pending_ && !discard_pending_) return;
    std::optional<CalibrationCheckpoint> c = std::move(pending_);
    pending_.reset();
    const bool discard = discard_pending_;
    discard_pending_ = false;
    busy_ = true;
    lock.unlock();
    std::string error;
    if (c) error = save_checkpoint(path_, *c);
    else if (discard) remove_checkpoint(path_, &error);
    lock.lock();
    busy_ = false;
    if (c && error.empty()) ++written_;
    if (!error.empty() && on_error_) {
      lock.unlock();
      on_error_(error);
      lock.lock();
    }
    cv_.notify_all();
  }
}

}  // namespace navd::record
