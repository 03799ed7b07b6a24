// SPDX-License-Identifier: Apache-2.0
// navtui end to end in tmux (docs/tui.md, "Testing a TUI"): the real program in detached panes
// of 80x24 and 160x48, driven with send-keys and read with capture-pane. A replay of the
// scripted calibration (telemetry_script.hpp) stepped record by record shows the pre-checks,
// the instruction changing, the plots growing and convergence; against a fake navd the keys
// accept only gamma and k, a restart shows "reconnecting" and then the restored plots. Every
// screen asserted on is written to SCREENS_DIR/screens_<test>.txt; the replay's screens must be
// the view model's text for the same records and keys row for row, which is what docs/tui.md's
// captures are made of (tests/tui/docs_test.cpp).
#include <gtest/gtest.h>

#include <sstream>
#include <thread>
#include <utility>

#include "fake_navd.hpp"
#include "model_harness.hpp"
#include "protocol/parameters.hpp"
#include "telemetry_script.hpp"
#include "tmux_pane.hpp"

namespace navd::tui {
namespace {

using namespace std::chrono_literals;
using test::has;
using test::has_braille;
using test::quote;
using test::Screens;
using test::Tmux;

/// The rows of a screen that do not depend on where and when it runs: without the header (the
/// temp file's path) and the stored calibration's age in days (navtui's clock), trailing blank
/// rows dropped.
std::string comparable(const std::string& screen) {
  std::istringstream in(screen);
  std::vector<std::string> rows;
  bool header = true;
  for (std::string row; std::getline(in, row);) {
    if (std::exchange(header, false)) continue;
    if (row.find("days ago") != std::string::npos) continue;
    while (!row.empty() && row.back() == ' ') row.pop_back();
    rows.push_back(row);
  }
  while (!rows.empty() && rows.back().empty()) rows.pop_back();
  std::string out;
  for (const std::string& r : rows) out += r + "\n";
  return out;
}

/// What the real navtui draws in the pane is the view model's text for the same records and
/// keys (so the captures docs/tui.md takes from the model are what navtui shows).
void expect_model_screen(const Tmux& tmux, const test::Harness& model, int w, int h, bool utf8) {
  const std::string want = comparable(model.screen(w, h, utf8).text);
  std::string have;
  const auto deadline = std::chrono::steady_clock::now() + 20s;
  while (std::chrono::steady_clock::now() < deadline && (have = comparable(tmux.capture())) != want)
    std::this_thread::sleep_for(50ms);
  EXPECT_EQ(have, want);
}

// Step the paused replay so that record `index` is the latest shown.
struct Stepper {
  const Tmux& tmux;
  std::size_t shown = 0;  // records played so far
  void to(std::size_t index) {
    if (index + 1 > shown) tmux.keys("n", static_cast<int>(index + 1 - shown));
    shown = std::max(shown, index + 1);
  }
};

void walk_replay(int w, int h, const std::string& locale, const std::string& name) {
  test::TempDir dir;
  ASSERT_FALSE(dir.path.empty());
  const test::ScriptedRun run = test::scripted_calibration();
  const std::string file = dir.path + "/telemetry.jsonl";
  test::write_telemetry(run.lines, file);
  Tmux tmux(dir.path, w, h, locale, "--replay " + quote(file) + " --paused");
  ASSERT_TRUE(tmux.ok());
  Screens screens(name);
  const bool utf8 = locale != "C";
  Stepper step{tmux};
  test::Harness model;  // the same records and keys through the view model
  model.conn = test::replaying(file);

  step.to(0);
  model.play(0);
  ASSERT_TRUE(tmux.wait_for("[not yet] INS aligned")) << tmux.capture();
  EXPECT_TRUE(tmux.wait_for("Wait: INS alignment not finished"));
  screens.add("Step 1, pre-checks: INS still aligning", tmux.capture());
  expect_model_screen(tmux, model, w, h, utf8);
  step.to(6);
  model.play(6);
  ASSERT_TRUE(tmux.wait_for("[not yet] DVL bottom lock")) << tmux.capture();
  std::string s = tmux.capture();
  EXPECT_TRUE(has(s, "[ok]      INS aligned"));
  EXPECT_TRUE(has(s, "[ok]      GNSS fix and quality"));
  screens.add("Step 1, pre-checks: waiting for bottom lock", s);
  expect_model_screen(tmux, model, w, h, utf8);

  step.to(run.first_collecting + 40);
  model.play(run.first_collecting + 40);
  ASSERT_TRUE(tmux.wait_for("Complete a full starboard loop")) << tmux.capture();
  ASSERT_TRUE(tmux.wait_for("Calibration 2/4 Manoeuvre"));
  s = tmux.capture();
  EXPECT_TRUE(has(s, "Progress ")) << s;
  EXPECT_EQ(has_braille(s), utf8);
  screens.add("Step 2, manoeuvre: the starboard loop", s);
  expect_model_screen(tmux, model, w, h, utf8);

  step.to(run.first_paused + 2);
  model.play(run.first_paused + 2);
  ASSERT_TRUE(tmux.wait_for("GNSS lost: estimation paused")) << tmux.capture();
  screens.add("Step 2, paused: GNSS lost during the port loop", tmux.capture());
  expect_model_screen(tmux, model, w, h, utf8);

  step.to(run.first_paused + 30);
  model.play(run.first_paused + 30);
  ASSERT_TRUE(tmux.wait_for("Complete a full port loop")) << tmux.capture();
  s = tmux.capture();
  EXPECT_FALSE(has(s, "estimation paused"));
  screens.add("Step 2, manoeuvre: the port loop, resumed", s);

  expect_model_screen(tmux, model, w, h, utf8);
  tmux.keys("3");
  handle_key(model.ui, '3', &model.status, model.conn);
  ASSERT_TRUE(tmux.wait_for("Calibration 3/4 Convergence")) << tmux.capture();
  ASSERT_TRUE(tmux.wait_for("NOT CONVERGED"));
  const std::string before = tmux.capture();
  EXPECT_EQ(has_braille(before), utf8);
  screens.add("Step 3, convergence while collecting", before);
  expect_model_screen(tmux, model, w, h, utf8);

  step.to(run.lines.size() - 1);
  model.play(run.lines.size() - 1);
  ASSERT_TRUE(tmux.wait_for("CONVERGED after")) << tmux.capture();
  s = tmux.capture();
  EXPECT_TRUE(has(s, utf8 ? "α     [--] not excited" : "alpha [--] not excited")) << s;
  EXPECT_TRUE(has(s, "k     [ok] good"));
  EXPECT_NE(s, before);  // the plots grew
  screens.add("Step 3, converged", s);
  expect_model_screen(tmux, model, w, h, utf8);

  tmux.keys("4");
  for (int key : {int{'4'}, int{'b'}, kKeyEnter}) handle_key(model.ui, key, &model.status, model.conn);
  ASSERT_TRUE(tmux.wait_for("Decision: old vs new")) << tmux.capture();
  tmux.keys("b");
  tmux.keys("Enter");
  // A replay writes nothing: navtui says so instead of asking.
  ASSERT_TRUE(tmux.wait_for("read-only: replay of a recording")) << tmux.capture();
  s = tmux.capture();
  EXPECT_TRUE(has(s, "[x]    ") && has(s, "[ ]    "));
  screens.add("Step 4, decision (replay: read-only)", s);
  expect_model_screen(tmux, model, w, h, utf8);
}

TEST(TuiTmux, ReplayWalksTheWizard80x24Utf8) { walk_replay(80, 24, "C.UTF-8", "replay_80x24_utf8"); }
TEST(TuiTmux, ReplayWalksTheWizard160x48Utf8) { walk_replay(160, 48, "C.UTF-8", "replay_160x48_utf8"); }
TEST(TuiTmux, ReplayWalksTheWizard80x24Ascii) { walk_replay(80, 24, "C", "replay_80x24_ascii"); }

TEST(TuiTmux, ReplayPlaysByItselfToConvergence) {
  test::TempDir dir;
  const test::ScriptedRun run = test::scripted_calibration();
  const std::string file = dir.path + "/telemetry.jsonl";
  test::write_telemetry(run.lines, file);
  Tmux tmux(dir.path, 80, 24, "C.UTF-8", "--replay " + quote(file) + " --speed 1000");
  ASSERT_TRUE(tmux.ok());
  EXPECT_TRUE(tmux.wait_for("CONVERGED after", 60s)) << tmux.capture();
  EXPECT_TRUE(tmux.wait_for("replay ended"));
}

TEST(TuiTmux, TooSmallTerminalSaysWhatItNeeds) {
  test::TempDir dir;
  const std::string file = dir.path + "/telemetry.jsonl";
  test::write_telemetry(test::scripted_calibration().lines, file);
  Tmux tmux(dir.path, 50, 15, "C", "--replay " + quote(file));
  ASSERT_TRUE(tmux.ok());
  EXPECT_TRUE(tmux.wait_for("terminal too small: need 60x18 (have 50x15)")) << tmux.capture();
}

protocol::History history_from(const test::ScriptedRun& run) {
  protocol::History h;
  h.active = true;
  const protocol::Status& first = run.lines[run.first_collecting];
  h.started_t_s = first.calibration.started_t_s;
  h.origin = {43.5, 10.25, 0.1};
  for (std::size_t i = run.first_collecting; i < run.lines.size(); ++i) {
    const protocol::Status& s = run.lines[i];
    protocol::HistorySample x;
    x.t_s = s.t_s;
    for (const auto& p : s.calibration.parameters)
      if (auto k = protocol::parameter_index(p.name)) x.params[static_cast<std::size_t>(*k)] = {p.estimate, p.sigma};
    h.samples.push_back(x);
    const double r = 6378137.0, d2r = 3.14159265358979323846 / 180.0;
    h.track.push_back({s.t_s, (s.position.lat_deg - 43.5) * d2r * r, (s.position.lon_deg - 10.25) * d2r * r * std::cos(43.5 * d2r),
                       s.attitude.heading_deg});
  }
  return h;
}

TEST(TuiTmux, KeysAcceptOnlyGammaAndKAndARestartRestoresThePlots) {
  test::TempDir dir;
  const test::ScriptedRun run = test::scripted_calibration();
  const protocol::Status converged = run.lines.back();
  test::FakeNavd navd(dir.path + "/navd.sock", converged, history_from(run));
  Tmux tmux(dir.path, 80, 24, "C.UTF-8", "--socket " + quote(dir.path + "/navd.sock"));
  ASSERT_TRUE(tmux.ok());
  Screens screens("live_80x24");
  ASSERT_TRUE(tmux.wait_for("CONVERGED after")) << tmux.capture();
  ASSERT_TRUE(has_braille(tmux.capture()));  // the history's plots
  screens.add("Step 3, converged (live, plots restored from navd's history)", tmux.capture());

  tmux.keys("4");
  ASSERT_TRUE(tmux.wait_for("Decision: old vs new"));
  tmux.keys("b");  // keep the stored beta; alpha is not excited and off already
  tmux.keys("Enter");
  ASSERT_TRUE(tmux.wait_for("only=gamma,k")) << tmux.capture();
  std::string s = tmux.capture();
  EXPECT_TRUE(has(s, "Kept as stored: α +0.000°, β +0.500°")) << s;
  screens.add("Step 4, the confirmation says what will be written", s);
  EXPECT_EQ(navd.count(protocol::Command::calibration_accept), 0);  // nothing before the confirmation
  tmux.keys("y");
  ASSERT_TRUE(tmux.wait_for("accepted γ, k")) << tmux.capture();
  screens.add("Step 4, after the accept: the stored calibration", tmux.capture());
  std::vector<protocol::Request> accepts;
  for (const auto& r : navd.requests())
    if (r.cmd == protocol::Command::calibration_accept) accepts.push_back(r);
  ASSERT_EQ(accepts.size(), 1u);
  EXPECT_EQ(accepts[0].accept.only, (std::array<bool, 4>{false, false, true, true}));
  EXPECT_FALSE(accepts[0].accept.force);
  const protocol::CalibrationValues stored = navd.stored();
  EXPECT_EQ(stored.misalignment_deg[0], converged.calibration.stored.misalignment_deg[0]);
  EXPECT_EQ(stored.misalignment_deg[1], converged.calibration.stored.misalignment_deg[1]);
  EXPECT_EQ(stored.misalignment_deg[2], converged.calibration.estimate.misalignment_deg[2]);
  EXPECT_EQ(stored.scale_factor, converged.calibration.estimate.scale_factor);

  // Away until navtui has shown it noticed (a fixed time away could end before a loaded machine
  // draws the screen), then back.
  navd.restart(std::chrono::hours(1));
  ASSERT_TRUE(tmux.wait_for("reconnecting")) << tmux.capture();
  screens.add("navd restarted: reconnecting", tmux.capture());
  navd.come_back();
  ASSERT_TRUE(tmux.wait_for("connected " + dir.path)) << tmux.capture();
  EXPECT_GE(navd.count(protocol::Command::history), 2);
  tmux.keys("3");
  ASSERT_TRUE(tmux.wait_for("Calibration 3/4"));
  ASSERT_TRUE(tmux.wait_for("CONVERGED after"));
  EXPECT_TRUE(has_braille(tmux.capture()));
  screens.add("Reconnected: the plots restored", tmux.capture());

  navd.refuse_commands("permission denied: uid 65534 is not in group navd");
  tmux.keys("4");
  ASSERT_TRUE(tmux.wait_for("Decision: old vs new"));
  tmux.keys("b");  // a new calibration generation: the toggles started again from the verdicts
  tmux.keys("Enter");
  ASSERT_TRUE(tmux.wait_for("only=gamma,k")) << tmux.capture();
  tmux.keys("y");
  ASSERT_TRUE(tmux.wait_for("READ-ONLY")) << tmux.capture();
  EXPECT_TRUE(tmux.wait_for("read-only: permission denied: uid 65534 is not in group navd"));
  screens.add("Commands refused: read-only, with navd's reason", tmux.capture());
}

}  // namespace
}  // namespace navd::tui
