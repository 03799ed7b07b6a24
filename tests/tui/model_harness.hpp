// SPDX-License-Identifier: Apache-2.0
// The scripted calibration (telemetry_script.hpp) played into a PlotStore and a UiState as
// navtui's main loop does (append, then follow), and a frame of it as text: the view model tests,
// the layout checks and the docs captures all look at navtui through this.
#pragma once
#include <string>

#include "telemetry_script.hpp"
#include "tui/model/view_model.hpp"

namespace navd::tui::test {

struct Shot {
  Frame frame;
  std::string text;
};

inline Connection connected() {
  Connection c;
  c.state = Connection::State::connected;
  c.source = "/run/navd/navd.sock";
  return c;
}

/// The connection ReplaySource reports for `file` (tui/client/replay_source.cpp).
inline Connection replaying(const std::string& file) {
  Connection c;
  c.state = Connection::State::replay;
  c.source = file;
  c.read_only = true;
  c.read_only_reason = "replay of a recording: commands go nowhere";
  return c;
}

/// A fixed "now" for the stored calibration's age: ten days after the script's newest accept.
inline constexpr double kScriptNow_unix_s = 1748000000 + 10 * 86400.0;

struct Harness {
  ScriptedRun run = scripted_calibration();
  PlotStore store;
  UiState ui;
  protocol::Status status;
  Connection conn = connected();
  double now_unix_s = kScriptNow_unix_s;
  std::size_t played = 0;  ///< lines played so far

  /// Play the run on up to line `upto` (inclusive), as navtui receives it: each line once, in order.
  void play(std::size_t upto) {
    for (; played <= upto && played < run.lines.size(); ++played) {
      append(store, run.lines[played]);
      status = run.lines[played];
      follow(ui, &status);
    }
  }
  Shot screen(int w = 80, int h = 24, bool utf8 = false) const {
    ViewInputs in;
    in.status = &status;
    in.store = &store;
    in.width = w;
    in.height = h;
    in.caps = {utf8, false};
    in.ui = &ui;
    in.conn = conn;
    in.now_unix_s = now_unix_s;
    Shot s{build_frame(in), {}};
    for (const std::string& row : frame_text(s.frame)) s.text += row + "\n";
    return s;
  }
};

}  // namespace navd::tui::test
