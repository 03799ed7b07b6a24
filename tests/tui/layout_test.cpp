// SPDX-License-Identifier: Apache-2.0
// Nothing a pilot reads is cut at 80x24: every line of every panel, the header, the key line and
// the overlays fit their room, for every line of the scripted calibration in every wizard step
// and the overview, ASCII and UTF-8, with the confirmations, notices and connection states; and
// every instruction navd's calibration manager can send (nav/calibration_manager.hpp, texts and
// codes from nav itself) is one whole line at 80 columns with its code in the panel's title.
#include <gtest/gtest.h>

#include <set>

#include "model_harness.hpp"
#include "nav/calibration_manager.hpp"
#include "nav/solution.hpp"
#include "tui/model/format.hpp"
#include "tui/model/words.hpp"

namespace navd::tui {
namespace {

using test::Harness;

/// Every piece of text of the frame that does not fit where it is drawn, with where and why.
std::vector<std::string> cut_lines(const Frame& f) {
  std::vector<std::string> cut;
  auto over = [&](const std::string& where, const std::string& text, int room) {
    if (display_width(text) > room)
      cut.push_back(where + " (" + std::to_string(display_width(text)) + " > " + std::to_string(room) + " columns): " + text);
  };
  over("header", f.header.text(), f.width);
  over("keys", f.keys.text(), f.width);
  for (const Panel& p : f.panels) {
    over(p.id + " title", " " + p.title + " ", p.width - 4);
    for (std::size_t i = 0; i < p.lines.size(); ++i) {
      const std::string where = p.id + " line " + std::to_string(i + 1);
      if (static_cast<int>(i) >= p.height - 2) cut.push_back(where + " below the panel's " + std::to_string(p.height - 2) + " rows: " + p.lines[i].text());
      else over(where, p.lines[i].text(), p.width - 2);
    }
  }
  if (f.overlay) {
    // The overlay's box as frame_text and the renderer size it.
    int w = display_width(f.overlay->title) + 6;
    for (const Line& l : f.overlay->lines) w = std::max(w, display_width(l.text()) + 4);
    w = std::min(w, f.width);
    const int h = std::min(static_cast<int>(f.overlay->lines.size()) + 2, f.height - 2);
    over("overlay title", " " + f.overlay->title + " ", w - 4);
    for (std::size_t i = 0; i < f.overlay->lines.size(); ++i) {
      const std::string where = "overlay line " + std::to_string(i + 1);
      if (static_cast<int>(i) >= h - 2) cut.push_back(where + " below the box: " + f.overlay->lines[i].text());
      else over(where, f.overlay->lines[i].text(), w - 4);
    }
  }
  return cut;
}

/// Warnings as navd words them (daemon/control/warnings.cpp) on the emulated vehicle.
const std::vector<std::string>& live_warnings() {
  static const std::vector<std::string> w{
      "no stored DVL calibration (no stored calibration (/tmp/navd-test-4Q7azh/state/calibration.toml does not exist): "
      "starting from the zero calibration): using the zero calibration",
      "GNSS lost: dead reckoning on the DVL (horizontal sigma 12.4 m)",
      "gnss (gnss): no data for 12 s",
      "DVL disagrees with the INS by 7.3 sigma for 12 s",
      "GNSS position rejected for 30 s (rejected_gate)",
      "PPS not in use: time from GNSS sentences only",
      "IMU queue overflowed 12 times: the navigation thread fell behind",
      "recording dropped 1234 records"};
  return w;
}

/// The time-sync, output and recording lines at their widest: IMU gaps, large counters, a
/// serial output, a long recording path.
void widest_timing(protocol::Status& s) {
  s.time_sync.state = "gnss";
  s.time_sync.offset_s = -0.123456;
  s.time_sync.jitter_s = 0.0012345;
  s.time_sync.pps_edges = 1234567;
  s.time_sync.imu_gaps = 123456;
  s.outputs = {{"nmea", "udp", "192.168.100.200:10110", 1, 123456789, 9999999999, 0, 12345},
               {"autopilot", "serial", "/dev/serial/by-id/usb-FTDI_FT232R_USB_UART_A50285BI-if00-port0", 0, 1234567, 0, 0, 0}};
  s.recording = {true, "/var/lib/navd-sea-trial/recordings/2025-06-01T10-00-00Z-navd-raw-sensor-data.navlog", 12345678901, 123456, 42};
}

struct View {
  Screen screen;
  Step step;
};
constexpr View kViews[] = {{Screen::wizard, Step::prechecks},
                           {Screen::wizard, Step::manoeuvre},
                           {Screen::wizard, Step::convergence},
                           {Screen::wizard, Step::decision},
                           {Screen::overview, Step::prechecks}};

/// The cut lines of `h`'s current status in every view, 80x24, ASCII and UTF-8, tagged with `what`.
void collect(Harness& h, const std::string& what, std::set<std::string>& out) {
  const UiState saved = h.ui;
  for (const View& v : kViews)
    for (bool utf8 : {false, true}) {
      h.ui.screen = v.screen;
      h.ui.step = v.step;
      for (const std::string& c : cut_lines(h.screen(80, 24, utf8).frame))
        out.insert(what + (v.screen == Screen::overview ? " overview" : " step " + std::to_string(static_cast<int>(v.step))) +
                   (utf8 ? " utf8: " : " ascii: ") + c);
    }
  h.ui = saved;
}

std::string listed(const std::set<std::string>& cuts) {
  std::string s;
  int n = 0;
  for (const std::string& c : cuts) {
    if (++n > 400) return s + "... and " + std::to_string(cuts.size() - 400) + " more\n";
    s += c + "\n";
  }
  return s;
}

TEST(TuiLayout, NothingIsCutAt80x24ThroughTheWholeCalibration) {
  Harness h;
  h.conn = test::replaying("/home/pilot/recordings/2025-06-01-sea-trial/telemetry.jsonl");
  std::set<std::string> cuts;
  // Every line as navtui's loop sees it (append, follow), in every view.
  for (std::size_t i = 0; i < h.run.lines.size(); ++i) {
    append(h.store, h.run.lines[i]);
    h.status = h.run.lines[i];
    follow(h.ui, &h.status);
    collect(h, "line " + std::to_string(i), cuts);
  }
  EXPECT_TRUE(cuts.empty()) << cuts.size() << " cut:\n" << listed(cuts);
}

TEST(TuiLayout, NothingIsCutAt80x24InConfirmationsNoticesAndConnectionStates) {
  std::set<std::string> cuts;
  for (std::size_t line : {Harness().run.first_port_loop + 10, Harness().run.lines.size() - 1}) {
    Harness h;
    h.play(line);
    const std::string at = "line " + std::to_string(line);
    for (Confirm c : {Confirm::accept, Confirm::force_accept, Confirm::reject, Confirm::restart}) {
      h.ui.confirm = c;
      h.ui.accept = {false, true, true, true};
      collect(h, at + " confirm " + std::to_string(static_cast<int>(c)), cuts);
    }
    h.ui.confirm = Confirm::none;
    h.ui.help = true;
    collect(h, at + " help", cuts);
    h.ui.help = false;
    // What navd or navtui may say after a command or a restart.
    for (const char* n : {"navd restarted: the calibration in progress was lost with it",
                          "calibration.accept refused: gamma: sigma 0.210 deg above the threshold 0.150 deg; k: not stable",
                          "permission denied: uid 65534 is not in group navd"}) {
      h.ui.notice = Notice{n, Style::warn};
      collect(h, at + " notice", cuts);
    }
    h.ui.notice.reset();
    // Every reason navd can give (docs/protocol.md, calibration.reason), in the verdict and the
    // force confirmation.
    const protocol::Status kept = h.status;
    for (const char* why : {"ins_not_fine_aligned", "no_gnss", "gnss_reacquiring", "gnss_poor_quality", "no_bottom_lock",
                            "sigma_above_threshold", "estimate_not_stable", "stability_window_not_filled", "estimate_out_of_bounds"}) {
      h.status.calibration.reason = why;
      h.status.calibration.state = "collecting";
      collect(h, at + " reason " + why, cuts);
      h.ui.confirm = Confirm::force_accept;
      collect(h, at + " forced, reason " + why, cuts);
      h.ui.confirm = Confirm::none;
      h.status.calibration.state = "waiting_for_preconditions";
      collect(h, at + " waiting, reason " + why, cuts);
    }
    h.status = kept;
    // Every verdict the filter can give on the DVL's velocity (nav/solution.hpp), with the DVL's
    // altitude: the bottom-lock pre-check.
    for (int i = 0; i < static_cast<int>(nav::UpdateStatus::kCount); ++i) {
      h.status.aiding[1].status = nav::to_string(static_cast<nav::UpdateStatus>(i));
      h.status.sensors[2].altitude_m = 123.4;
      collect(h, at + " dvl " + h.status.aiding[1].status, cuts);
    }
    h.status = kept;
    h.conn.state = Connection::State::reconnecting;
    h.conn.source = "/run/user/1000/navd-sea-trial-2025-06-01/control/navd.sock";
    h.conn.detail = "retry in 5000 ms: connect: No such file or directory";
    collect(h, at + " reconnecting", cuts);
    h.conn = test::connected();
    h.conn.read_only = true;
    h.conn.read_only_reason = "permission denied: uid 65534 is not in group navd";
    collect(h, at + " read-only", cuts);
    // navd's store message names the file, loaded or not.
    h.status.calibration.store.message = "loaded the stored calibration from /var/lib/navd-sea-trial/state/calibration.toml";
    collect(h, at + " long store message", cuts);
    // No stored calibration: navd's message names the file it looked for.
    h.conn = test::connected();
    h.status.calibration.store.loaded = false;
    h.status.calibration.store.message = "no stored calibration (/var/lib/navd/state/calibration.toml): using the zero calibration";
    collect(h, at + " not stored", cuts);
    // The overview's live content as navd sends it on the emulated vehicle: its own warnings
    // (daemon/control/warnings.cpp: the store's path, GNSS lost), the time sync with IMU gaps,
    // outputs, a long recording path, and numbers at their widest.
    h.status = kept;
    h.status.warnings = live_warnings();
    for (std::size_t n : {std::size_t{1}, std::size_t{2}, live_warnings().size()}) {
      h.status.warnings.assign(live_warnings().begin(), live_warnings().begin() + static_cast<std::ptrdiff_t>(n));
      widest_timing(h.status);
      collect(h, at + " overview live, " + std::to_string(n) + " warnings", cuts);
    }
    h.status = kept;
  }
  EXPECT_TRUE(cuts.empty()) << cuts.size() << " cut:\n" << listed(cuts);
}

/// A panel's lines as one text, the continuation indents of wrapped lines folded back.
std::string panel_text(const Panel* p) {
  std::string t;
  for (const Line& l : p->lines) {
    const std::string s = l.text();
    t += (s.starts_with("! ") || s.starts_with("  ") ? s.substr(2) : s) + " ";
  }
  return t;
}

TEST(TuiLayout, TheOverviewWrapsLongWarningsAndTimeSyncAndSaysWhatItCannotShow) {
  Harness h;
  h.play(h.run.first_collecting + 5);
  h.ui.screen = Screen::overview;
  // navd's warning with the store's path, the time sync with IMU gaps: whole at 80x24.
  const std::string store = "no stored DVL calibration (no stored calibration (/var/lib/navd/calibration.toml does not exist): "
                            "starting from the zero calibration): using the zero calibration";
  h.status.warnings = {store};
  h.status.time_sync.imu_gaps = 12;
  h.status.time_sync.pps_edges = 1234;
  test::Shot s = h.screen(80, 24, true);
  const Panel* w = s.frame.panel("warnings");
  ASSERT_NE(w, nullptr);
  ASSERT_EQ(w->lines.size(), 3u) << s.text;
  EXPECT_TRUE(w->lines[0].text().starts_with("! ")) << s.text;
  EXPECT_TRUE(w->lines[1].text().starts_with("  ")) << s.text;
  EXPECT_TRUE(w->lines[2].text().starts_with("  ")) << s.text;
  EXPECT_NE(panel_text(w).find(store), std::string::npos) << s.text;
  ASSERT_NE(s.frame.panel("timing"), nullptr);
  const std::string sync = s.frame.panel("timing")->lines.at(0).text();
  EXPECT_TRUE(sync.starts_with("Sync pps+gnss  offset ")) << s.text;
  EXPECT_NE(sync.find("IMU gaps 12"), std::string::npos) << s.text;
  // What has no row says so: "... N more lines".
  EXPECT_NE(s.frame.panel("timing")->lines.back().text().find(" more line"), std::string::npos) << s.text;
  std::vector<std::string> cut = cut_lines(s.frame);
  EXPECT_TRUE(cut.empty()) << listed({cut.begin(), cut.end()});

  // Everything at its widest and more warnings than rows: a marker, nothing cut unseen; 160x48
  // shows every warning and every time-sync item whole.
  h.status.warnings = live_warnings();
  widest_timing(h.status);
  s = h.screen(80, 24, true);
  EXPECT_NE(s.frame.panel("warnings")->lines.back().text().find(" more line"), std::string::npos) << s.text;
  EXPECT_NE(s.frame.panel("timing")->lines.back().text().find(" more line"), std::string::npos) << s.text;
  cut = cut_lines(s.frame);
  EXPECT_TRUE(cut.empty()) << listed({cut.begin(), cut.end()});
  s = h.screen(160, 48, true);
  cut = cut_lines(s.frame);
  EXPECT_TRUE(cut.empty()) << listed({cut.begin(), cut.end()});
  for (const std::string& warning : live_warnings()) EXPECT_NE(panel_text(s.frame.panel("warnings")).find(warning), std::string::npos) << warning << "\n" << s.text;
  const std::string timing = panel_text(s.frame.panel("timing"));
  for (const char* item : {"IMU gaps 123456", "PPS edges 1234567", "offset -123.456 ms", "12345 errors", "42 dropped", "12345 MB",
                           "/dev/serial/by-id/usb-FTDI_FT232R_USB_UART_A50285BI-if00-port0"})
    EXPECT_NE(timing.find(item), std::string::npos) << item << "\n" << s.text;
  EXPECT_EQ(timing.find(" more line"), std::string::npos) << s.text;
}

/// Every instruction the calibration manager has, as (code, navd's text), from nav itself.
std::vector<std::pair<std::string, std::string>> navd_instructions() {
  std::vector<std::pair<std::string, std::string>> all;
  for (int i = 0; i < 256; ++i) {
    const auto pi = static_cast<nav::PilotInstruction>(i);
    const std::string code = nav::code_name(pi);
    if (code == "?") break;
    all.emplace_back(code, nav::to_string(pi));
  }
  return all;
}

TEST(TuiLayout, EveryInstructionNavdCanSendIsOneWholeLineAt80Columns) {
  const auto all = navd_instructions();
  ASSERT_GE(all.size(), 16u);  // none ... vary_speed (nav/calibration_manager.hpp)
  std::set<std::string> codes;
  for (const auto& [code, text] : all) {
    codes.insert(code);
    SCOPED_TRACE(code);
    // navtui has its own words for every code, for a navd that sends none.
    EXPECT_NE(instruction_text(code, ""), code);
    for (bool utf8 : {false, true})
      for (Step step : {Step::prechecks, Step::manoeuvre}) {
        Harness h;
        h.play(step == Step::prechecks ? 6 : h.run.first_collecting + 20);
        h.status.calibration.instruction = {code, text};
        h.ui.step = step;
        const test::Shot s = h.screen(80, 24, utf8);
        const Panel* now = s.frame.panel("now");
        ASSERT_NE(now, nullptr);
        EXPECT_EQ(now->title, "Now [" + code + "]");
        ASSERT_FALSE(now->lines.empty());
        const std::string shown = now->lines[0].text();
        EXPECT_EQ(shown, "> " + (text.empty() ? instruction_text(code, "") : text));
        EXPECT_LE(display_width(shown), now->width - 2) << shown;
        // And on screen, whole, on one row.
        EXPECT_NE(s.text.find(shown), std::string::npos) << s.text;
        EXPECT_NE(s.text.find(" Now [" + code + "] "), std::string::npos) << s.text;
        const std::vector<std::string> cut = cut_lines(s.frame);
        EXPECT_TRUE(cut.empty()) << listed({cut.begin(), cut.end()});
      }
  }
  // The protocol's list of codes (docs/protocol.md, calibration.instruction) is exactly nav's.
  EXPECT_EQ(codes, (std::set<std::string>{"none", "wait_alignment", "wait_gnss_fix", "wait_gnss_settling", "wait_gnss_quality",
                                          "wait_bottom_lock", "review_and_accept", "get_under_way", "starboard_loop", "port_loop",
                                          "straight_leg", "change_speed", "keep_turning_both_ways", "keep_going_straight",
                                          "keep_turning", "vary_speed"}));
}

}  // namespace
}  // namespace navd::tui
