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
  std::optional<HistoryUpdate> h;
  if (c.history) h = HistoryUpdate{*c.history, true, 0, 0};
  CalibrationCheckpoint rest = c;
  rest.history.reset();
  offer(std::move(rest), std::move(h));
}

void CheckpointWriter::offer(CalibrationCheckpoint c, std::optional<HistoryUpdate> history) {
  c.history.reset();
  {
    std::lock_guard lock(mu_);
    pending_ = std::move(c);
    updates_.push_back(std::move(history));
    discard_pending_ = false;
  }
  cv_.notify_all();
}

void CheckpointWriter::discard() {
  {
    std::lock_guard lock(mu_);
    pending_.reset();
    updates_.push_back(std::nullopt);  // the history goes with the file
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

void CheckpointWriter::apply(std::vector<std::optional<HistoryUpdate>>& updates) {
  for (std::optional<HistoryUpdate>& u : updates) {
    if (!u) {
      history_.reset();
      continue;
    }
    if (!history_) history_.emplace();
    extend(*history_, std::move(*u));
  }
  updates.clear();
}

void CheckpointWriter::run() {
  std::unique_lock lock(mu_);
  std::vector<std::optional<HistoryUpdate>> updates;
  for (;;) {
    cv_.wait(lock, [this] { return stop_ || pending_ || discard_pending_; });
    // On stop the last offered checkpoint is still written: a clean stop keeps it too.
    if (!pending_ && !discard_pending_) return;
    std::optional<CalibrationCheckpoint> c = std::move(pending_);
    pending_.reset();
    updates.swap(updates_);
    const bool discard = discard_pending_;
    discard_pending_ = false;
    busy_ = true;
    lock.unlock();
    apply(updates);  // the rows' copying and freeing here, not on the offering thread
    std::string error;
    if (c) error = save_checkpoint(path_, *c, history_ ? &history_->history : nullptr);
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
