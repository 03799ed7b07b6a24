// SPDX-License-Identifier: Apache-2.0
#include "daemon/app/calibration_resume.hpp"

#include <algorithm>

#include "daemon/log/log.hpp"

namespace navd {

CalibrationResumer::CalibrationResumer(const DaemonConfig& cfg)
    : within_s_(cfg.calibration_resume_within_s),
      writer_(record::checkpoint_path(cfg.state_directory),
              [](const std::string& e) { log::warn("calibration checkpoint: {}", e); }),
      window_(nav::stability_window_length(cfg.nav.calibration)) {}

std::optional<EngineCommand> CalibrationResumer::startup_command(std::uint64_t id, nav::Time t_rx) {
  if (!(within_s_ > 0.0)) return std::nullopt;
  record::CheckpointLoadResult r =
      record::load_checkpoint(writer_.path(), record::unix_now_ns(), within_s_);
  switch (r.status) {
    case record::CheckpointLoad::none: return std::nullopt;
    case record::CheckpointLoad::stale:
    case record::CheckpointLoad::corrupt: log::warn("{}", r.message); return std::nullopt;
    case record::CheckpointLoad::loaded: break;
  }
  log::warn("resuming the DVL calibration interrupted by a navd restart: {}", r.message);
  EngineCommand cmd;
  cmd.id = id;
  cmd.t_rx = t_rx;
  cmd.body = CmdCalibrationResume{r.checkpoint->resume};
  window_.seed(r.checkpoint->resume.window);
  restored_history_ = std::move(r.checkpoint->history);
  if (r.checkpoint->resume.window.empty())
    log::info("the checkpoint has no stability window (an older navd's): the resumed calibration fills it again");
  pending_id_ = id;
  return cmd;
}

std::optional<protocol::History> CalibrationResumer::take_restored_history() {
  std::optional<protocol::History> h = std::move(restored_history_);
  restored_history_.reset();
  return h;
}

bool CalibrationResumer::on_reply(const EngineReply& r) {
  if (!pending_id_ || r.id != *pending_id_) return false;
  pending_id_.reset();
  if (r.ok)
    log::info("DVL calibration resumed after a navd restart (cross-covariances with the rest of the state lost)");
  else
    log::warn("DVL calibration checkpoint not resumed: {}", r.reason.data());
  if (!r.ok) window_.drop_seed();
  return true;
}

std::optional<record::HistoryUpdate> CalibrationResumer::history_update(const NavSnapshot& s,
                                                                      const CalibrationHistory& history) {
  // The history follows the telemetry (10 Hz): just after a start it may still hold the
  // calibration before. Then none is written, and the next one goes whole.
  if (!history.active() || history.generation() != s.calibration.generation) {
    handed_.reset();
    return std::nullopt;
  }
  record::HistoryUpdate u;
  u.replace = !handed_ || handed_->revision != history.revision();
  const std::uint64_t from = u.replace ? 0 : handed_->end_row;
  u.history = history.history_since(from);
  u.oldest_row = history.oldest_row();
  u.first_row = std::max(from, u.oldest_row);
  rows_copied_ += u.history.samples.size();
  handed_ = Handed{history.revision(), history.end_row()};
  return u;
}

void CalibrationResumer::tick(const NavSnapshot& s, double now_s, const CalibrationHistory& history) {
  if (pending_id_) return;  // the resume not applied yet
  if (within_s_ > 0.0 && s.calibration.mode == nav::CalibrationMode::Calibrate) {
    if (now_s - last_write_s_ < kPeriod_s) return;
    last_write_s_ = now_s;
    record::CalibrationCheckpoint c;
    c.written_unix_ns = record::unix_now_ns();
    c.resume.estimate = s.calibration.estimate;
    c.resume.manoeuvre = s.calibration.manoeuvre;
    c.resume.convergence_time_s = s.calibration.convergence_time_s;
    c.resume.window = window_.window();
    if (window_.missed() > missed_reported_) {
      log::warn("calibration checkpoint: {} stability-window samples not seen (I/O thread stalled): a resume would "
                "refill the window from the newest ones", window_.missed() - missed_reported_);
      missed_reported_ = window_.missed();
    }
    writer_.offer(std::move(c), history_update(s, history));
    file_may_exist_ = true;
  } else if (file_may_exist_) {
    writer_.discard();  // accepted, rejected or aborted (or resume off): nothing to continue
    handed_.reset();
    file_may_exist_ = false;
    last_write_s_ = -1e300;
  }
}

}  // namespace navd
