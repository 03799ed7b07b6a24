// SPDX-License-Identifier: Apache-2.0
// docs/tui.md's screenshots are what navtui shows: the scripted calibration (telemetry_script.hpp)
// played as `navtui --replay telemetry.jsonl --paused` steps it, and a live session against navd,
// through the pure view model and its text rendering (frame_text, which the tmux test checks
// against the real program's screen), in 80x24 UTF-8 and ASCII and 160x48; compared with the
// doc's generated region. Regenerate the doc with
//   NAVTUI_UPDATE_DOCS=1 ctest --test-dir BUILD -R TuiDocs
#include <gtest/gtest.h>

#include <set>

#include "doc_region.hpp"
#include "model_harness.hpp"

namespace navd::tui {
namespace {

using test::DocCapture;
using test::Harness;

const char* const kUpdate = "NAVTUI_UPDATE_DOCS=1 ctest --test-dir BUILD -R TuiDocs (then review the diff of docs/tui.md)";

struct Size {
  int w, h;
  bool utf8;
  std::string name() const { return std::to_string(w) + "x" + std::to_string(h) + (utf8 ? "-utf8" : "-ascii"); }
  std::string title() const {
    return std::to_string(w) + "×" + std::to_string(h) + ", " + (utf8 ? "UTF-8" : "ASCII (LC_ALL=C)");
  }
};

/// The replay as navtui shows it when stepped record by record (ReplaySource's detail).
void replay_at(Harness& h, std::size_t index) {
  h.play(index);
  h.conn = test::replaying("telemetry.jsonl");
  h.conn.detail = std::to_string(index + 1) + " records, PAUSED";
}

std::vector<DocCapture> replay_captures(Size z) {
  std::vector<DocCapture> out;
  const std::string section = "Replay of the scripted calibration, " + z.title();
  auto shot = [&](Harness& h, const std::string& id, const std::string& title) {
    out.push_back({"replay-" + z.name() + "-" + id, section, title, h.screen(z.w, z.h, z.utf8).text});
  };
  Harness h;
  const test::ScriptedRun& run = h.run;
  replay_at(h, 0);
  shot(h, "aligning", "Step 1, pre-checks: INS still aligning");
  handle_key(h.ui, 'o', &h.status, h.conn);
  shot(h, "overview-aligning", "Overview while coarse-aligning: attitude, speed and sigma not known yet");
  handle_key(h.ui, 'w', &h.status, h.conn);
  replay_at(h, 6);
  shot(h, "bottom-lock", "Step 1, pre-checks: waiting for bottom lock");
  replay_at(h, run.first_collecting + 40);
  shot(h, "starboard-loop", "Step 2, manoeuvre: the starboard loop");
  replay_at(h, run.first_paused + 2);
  shot(h, "paused", "Step 2, paused: GNSS lost during the port loop");
  handle_key(h.ui, 'o', &h.status, h.conn);
  shot(h, "overview-paused", "Overview, GNSS lost: the warning, rejects apart from data not used");
  handle_key(h.ui, 'w', &h.status, h.conn);
  replay_at(h, run.first_paused + 30);
  shot(h, "port-loop", "Step 2, manoeuvre: the port loop, resumed");
  handle_key(h.ui, '3', &h.status, h.conn);
  shot(h, "collecting", "Step 3, convergence while collecting");
  replay_at(h, run.lines.size() - 1);
  shot(h, "converged", "Step 3, converged");
  handle_key(h.ui, '4', &h.status, h.conn);
  handle_key(h.ui, 'b', &h.status, h.conn);
  handle_key(h.ui, kKeyEnter, &h.status, h.conn);  // a replay sends nothing: navtui says so
  shot(h, "decision", "Step 4, decision (replay: read-only)");
  return out;
}

std::vector<DocCapture> live_captures() {
  std::vector<DocCapture> out;
  const Size z{80, 24, true};
  const std::string section = "Live against navd, " + z.title();
  auto shot = [&](Harness& h, const std::string& id, const std::string& title) {
    out.push_back({"live-" + id, section, title, h.screen(z.w, z.h, z.utf8).text});
  };
  Harness h;
  h.play(h.run.lines.size() - 1);
  handle_key(h.ui, '4', &h.status, h.conn);
  handle_key(h.ui, 'b', &h.status, h.conn);  // keep the stored beta; alpha is not excited, off already
  handle_key(h.ui, kKeyEnter, &h.status, h.conn);
  shot(h, "confirm", "Step 4, the confirmation says what will be written");
  handle_key(h.ui, 'n', &h.status, h.conn);

  h.conn.state = Connection::State::reconnecting;
  h.conn.detail = "retry in 1000 ms: connect: Connection refused";
  handle_key(h.ui, '3', &h.status, h.conn);
  shot(h, "reconnecting", "navd stopped: reconnecting (the plots stay until navd answers)");

  // navd back after a restart: it kept the stored calibration, not the calibration in progress
  // (an empty history, docs/protocol.md), and it aligns again.
  h.conn = test::connected();
  restore(h.store, protocol::History{});
  protocol::Status again = h.run.lines[0];
  again.uptime_s = 4.0;
  again.calibration.mode = "navigate";
  again.calibration.state = "idle";
  again.calibration.reason = "none";
  again.calibration.instruction = {"none", ""};
  again.calibration.started_t_s = protocol::kUnknown;
  h.status = again;
  follow(h.ui, &h.status);
  shot(h, "restarted", "navd restarted: the calibration in progress is lost, navd aligns again");

  Harness r;
  r.play(r.run.lines.size() - 1);
  r.conn.read_only = true;
  r.conn.read_only_reason = "permission denied: uid 65534 is not in group navd";
  handle_key(r.ui, '4', &r.status, r.conn);
  handle_key(r.ui, kKeyEnter, &r.status, r.conn);
  shot(r, "read-only", "Commands refused: read-only, with navd's reason");
  return out;
}

std::vector<DocCapture> all_captures() {
  std::vector<DocCapture> all;
  for (Size z : {Size{80, 24, true}, Size{80, 24, false}, Size{160, 48, true}}) {
    auto c = replay_captures(z);
    all.insert(all.end(), c.begin(), c.end());
  }
  auto live = live_captures();
  all.insert(all.end(), live.begin(), live.end());
  return all;
}

TEST(TuiDocs, TheScreenshotsInTheDocAreWhatNavtuiShows) {
  const std::string md = test::captures_markdown(all_captures());
  const std::string why = test::check_or_update_region(DOCS_TUI_MD, "captures", md, kUpdate);
  EXPECT_TRUE(why.empty()) << why;
}

TEST(TuiDocs, TheCapturesAreDeterministicAndEachHasItsOwnId) {
  const auto a = all_captures(), b = all_captures();
  ASSERT_EQ(a.size(), b.size());
  std::set<std::string> ids;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].screen, b[i].screen) << a[i].id;
    EXPECT_TRUE(ids.insert(a[i].id).second) << a[i].id;
  }
}

TEST(TuiDocs, AChangedScreenFailsWithADiffAndTheUpdateCommand) {
  const std::string doc = "# x\n<!-- captures: begin -->\nold\n<!-- captures: end -->\ntail\n";
  const auto r = test::find_region(doc, "captures");
  ASSERT_TRUE(r);
  EXPECT_EQ(doc.substr(r->begin, r->end - r->begin), "old\n");
  EXPECT_EQ(test::line_diff("a\nb\nc\n", "a\nB\nc\n"), "line 2:\n- b\n+ B\n");
  EXPECT_FALSE(test::find_region("<!-- captures: begin -->\nno end\n", "captures"));
}

}  // namespace
}  // namespace navd::tui
