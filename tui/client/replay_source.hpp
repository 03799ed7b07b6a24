// SPDX-License-Identifier: Apache-2.0
// `navtui --replay FILE`: a recorded telemetry stream (one JSON line each, as `navctl watch
// --json` prints them; plain Status objects as `navctl status --json` prints are read too)
// played back at its own pace times --speed, for training and for tests. Space pauses, `n`
// steps one record. Bad lines are counted and skipped, never fatal.
#pragma once
#include <chrono>
#include <cstdint>
#include <fstream>
#include <optional>
#include <string>
#include <vector>

#include "protocol/result.hpp"
#include "protocol/status.hpp"
#include "tui/model/ui_state.hpp"

namespace navd::tui {

class ReplaySource {
 public:
  using Clock = std::chrono::steady_clock;
  /// A pause longer than this in the recording is shortened to it (a gap, not a wait).
  static constexpr double kMaxGap_s = 10.0;
  static constexpr std::size_t kMaxPerCall = 4096;

  static protocol::Result<ReplaySource> open(const std::string& path, double speed, Clock::time_point now);

  /// The records due by `now`, oldest first.
  std::vector<protocol::Status> due(Clock::time_point now);
  /// How long the caller may sleep before the next record is due.
  std::chrono::milliseconds until_next(Clock::time_point now) const;
  void toggle_pause(Clock::time_point now);
  /// While paused: the next record now.
  std::optional<protocol::Status> step();
  bool paused() const { return paused_; }
  const Connection& connection() const { return conn_; }

 private:
  ReplaySource() = default;
  /// Read ahead to the next good record; false at the end of the file.
  bool load_next();
  void describe();

  std::string path_;
  std::ifstream file_;
  double speed_ = 1.0;
  bool paused_ = false;
  bool ended_ = false;
  std::optional<protocol::Status> next_;
  double last_t_s_ = protocol::kUnknown;
  Clock::time_point next_due_{};
  std::uint64_t played_ = 0, skipped_ = 0, line_no_ = 0;
  std::string first_error_;
  Connection conn_;
};

}  // namespace navd::tui
