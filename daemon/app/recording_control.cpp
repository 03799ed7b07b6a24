// SPDX-License-Identifier: Apache-2.0
#include "daemon/app/recording_control.hpp"

#include <boost/asio/post.hpp>
#include <chrono>
#include <filesystem>

#include "daemon/app/command_mapping.hpp"
#include "daemon/app/recording_prologue.hpp"
#include "daemon/app/state_marker.hpp"
#include "daemon/app/version.hpp"
#include "daemon/log/log.hpp"

namespace navd {

void RecordingControl::start(std::function<void(bool ok)> then) {
  record::LogHeader h;
  h.navd_version = kNavdVersion;
  h.created_utc_ns = utc_now_().value_or(0);
  h.config_text = cfg_.source_text;
  for (std::size_t i = 0; i < cfg_.sensors.size(); ++i)
    h.sources.push_back(record::SourceInfo{static_cast<std::uint16_t>(i), cfg_.sensors[i].name,
                                           to_string(cfg_.sensors[i].kind), to_string(cfg_.sensors[i].protocol)});
  const std::string dir =
      cfg_.recording.directory.empty() ? cfg_.state_directory + "/recordings" : cfg_.recording.directory;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  // The writer makes the file (after the previous one's fsync): this thread goes on stamping.
  recorder_.start(dir, h, [this, dir, then = std::move(then)](bool ok) mutable {
    boost::asio::post(io_, [this, dir, ok, then = std::move(then)] {
      if (ok)
        log::info("recording into {}", recorder_.stats().file);
      else
        log::error("recording: cannot start in {}: {}", dir, recorder_.stats().last_error);
      if (then) then(ok);
    });
  });
  static_cast<void>(nav_.poll_snapshot());  // the newest state for a recording started mid-run
  for (const std::string& m : recording_prologue(start_.stored.current.calibration, nav_.snapshot().solution))
    recorder_.write_marker(kCommandSource, time_.now(), m);
  file_expected_ = true;
  ++file_generation_;
  begin_checkpoint();
}

void RecordingControl::begin_checkpoint() {
  if (!save_channels_) return;
  if (nav_.snapshot().solution.phase != nav::AlignPhase::Navigating) {
    log::info("recording: no checkpoint at the file's start (the filter is {}): its replay aligns",
              nav::to_string(nav_.snapshot().solution.phase));
    return;
  }
  if (checkpoint_pending_) {
    // The previous request's answer would be from before this cut: drop it, ask again.
    EngineState stale;
    nav::Solution unused;
    if (!nav_.take_state(stale, unused)) return;  // not answered yet: this file goes without
    checkpoint_pending_ = false;
  }
  nav::NavigatorState channels;
  save_channels_(channels);
  const std::int64_t now = time_.now();
  recorder_.write_marker(kCommandSource, now, cut_marker(++cut_id_, channels));
  checkpoint_pending_ = nav_.request_state(now);
  checkpoint_generation_ = file_generation_;
}

void RecordingControl::new_file() {
  if (!recorder_.recording()) return;
  recorder_.close();
  start();
}

void RecordingControl::command(const protocol::Request& request, ReplyCallback done) {
  if (request.cmd == protocol::Command::record_start) {
    if (!recorder_.recording()) {
      start([this, id = request.id, done](bool ok) {
        if (ok)
          done(protocol::ok_reply(id, {{"recording", recorder_.recording()}, {"file", recorder_.stats().file}}));
        else
          done(protocol::error_reply(id, "recording could not start: " + recorder_.stats().last_error));
      });
      return;
    }
  } else {
    recorder_.close();
  }
  done(protocol::ok_reply(request.id, {{"recording", recorder_.recording()}, {"file", recorder_.stats().file}}));
}

void RecordingControl::record_command(std::int64_t t_ns, const protocol::Request& request) {
  if (recorder_.recording()) recorder_.write_marker(kCommandSource, t_ns, command_marker(request));
}

void RecordingControl::update_prologue(const NavSnapshot& s) {
  if (!recorder_.recording()) return;
  EngineState st;
  nav::Solution sol;
  if (checkpoint_pending_ && nav_.take_state(st, sol)) {
    checkpoint_pending_ = false;
    if (checkpoint_generation_ == file_generation_) serialize_checkpoint(std::move(st), sol);  // else another file's
  }
  if (recorder_.stats().file != file_) {
    file_ = recorder_.stats().file;
    if (!file_expected_ && !file_.empty()) {  // rotated by size
      ++file_generation_;
      begin_checkpoint();
    }
    file_expected_ = false;
  }
  std::string prologue;
  for (const std::string& m : recording_prologue(start_.stored.current.calibration, s.solution)) {
    if (!prologue.empty()) prologue += '\n';
    prologue += m;
  }
  recorder_.set_file_prologue(kCommandSource, prologue);
}

void RecordingControl::serialize_checkpoint(EngineState st, const nav::Solution& sol) {
  // ~180 kB of text takes 10-25 ms: on the I/O thread it would hold back the IMU bytes' stamps.
  // The marker goes into its file when done, a few records after the cut it names (the replay
  // looks for it in the file's opening seconds); a newer file by then does not take it.
  const std::uint64_t generation = file_generation_, cut = cut_id_;
  serializer_ = std::jthread([this, st = std::move(st), sol, generation, cut] {
    const auto t0 = std::chrono::steady_clock::now();
    std::optional<std::string> m = state_marker(sol, st, cut);
    const double took_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    boost::asio::post(io_, [this, m = std::move(m), generation, took_ms] {
      if (!m || generation != file_generation_ || !recorder_.recording()) return;
      recorder_.write_marker(kCommandSource, time_.now(), *m);
      log::info("recording: the file's exact checkpoint written ({} bytes, serialized in {:.1f} ms off the I/O thread)",
                m->size(), took_ms);
    });
  });
}

void RecordingControl::flush() {
  if (recorder_.recording()) recorder_.flush();
}

void RecordingControl::fill(RecordingHealth& h) const {
  const record::RecorderStats& rs = recorder_.stats();
  h.active = recorder_.recording();
  h.file = rs.file;
  h.bytes = rs.bytes;
  h.records = rs.records;
  h.dropped = rs.dropped_records;
}

}  // namespace navd
