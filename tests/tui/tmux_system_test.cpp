// SPDX-License-Identifier: Apache-2.0
// navtui end to end against the real system (label e2e): `navsim emulate` at 10x real time and
// navd on the navd.toml it writes (tests/daemon/e2e_system.hpp: private directory, free ports,
// process groups killed), navtui in tmux panes of 80x24 and 160x48 driven only with keys. The
// pilot waits for the pre-checks, starts the calibration with `s y`, watches the instruction
// change through the figure-eight and the plots grow, and at convergence accepts only gamma and
// k with `4`, the toggles, Enter and `y`; navd's stored calibration must then hold exactly that:
// the estimates of gamma and k, the old alpha and beta. Mid-calibration navtui itself is restarted
// (a dropped ssh session) and draws the plots again from navd's history at once; after the accept a
// second calibration is started and navd is stopped (SIGTERM) and started again on the same
// navd.toml: the panes say "reconnecting", then navtui says the calibration in progress was lost
// (navd runs with [calibration] resume_within_s = 0: a restart beyond the resume window, so the
// calibration and its history were in memory only), navd's history is empty, and what navd keeps
// on disk, the stored calibration and its history, is shown again. Screens go to
// SCREENS_DIR/screens_system_*.txt, and with NAVTUI_UPDATE_DOCS=1 into docs/tui.md.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/un.h>

#include <array>
#include <cstring>
#include <iostream>
#include <regex>
#include <set>
#include <thread>
#include <vector>

#include "doc_region.hpp"
#include "e2e_system.hpp"
#include "tmux_pane.hpp"

namespace navd::tui {
namespace {

using namespace std::chrono_literals;
using navd_e2e::json;
using test::has;
using test::braille_cells;
using test::has_braille;
using test::quote;
using test::Screens;
using test::Tmux;

/// The instruction code in the "Now" panel's title ("Now [code]"), "" when none is on screen.
std::string instruction_code(const std::string& screen) {
  static const std::regex re(R"(Now \[([a-z_]+)\])");
  std::smatch m;
  return std::regex_search(screen, m, re) ? m[1].str() : std::string();
}

/// The decision table's accept toggles, alpha..k, read from the screen; nullopt when not shown.
std::optional<std::array<bool, 4>> toggles(const std::string& screen) {
  static const std::array<std::regex, 4> rows = {std::regex(R"(\[([x ])\]\s+α )"), std::regex(R"(\[([x ])\]\s+β )"),
                                                 std::regex(R"(\[([x ])\]\s+γ )"), std::regex(R"(\[([x ])\]\s+k )")};
  std::array<bool, 4> t{};
  for (std::size_t i = 0; i < 4; ++i) {
    std::smatch m;
    if (!std::regex_search(screen, m, rows[i])) return std::nullopt;
    t[i] = m[1].str() == "x";
  }
  return t;
}

/// The columns from `from_col` on of every row (one code point a cell, as navtui draws).
std::string columns_from(const std::string& screen, int from_col) {
  std::string out;
  int col = 0;
  for (std::size_t i = 0; i < screen.size();) {
    const unsigned char c = static_cast<unsigned char>(screen[i]);
    const std::size_t len = c < 0x80 ? 1 : (c >> 5) == 6 ? 2 : (c >> 4) == 14 ? 3 : 4;
    if (c == '\n') col = -1;
    if (col >= from_col || c == '\n') out.append(screen, i, len);
    i += len;
    ++col;
  }
  return out;
}

/// navd's `history` result (docs/protocol.md, "History") read from its socket; nullopt when
/// navd does not answer within a few seconds.
std::optional<json> navd_history(const std::string& socket_path) {
  const int fd = ::socket(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return std::nullopt;
  sockaddr_un a{};
  a.sun_family = AF_UNIX;
  std::strncpy(a.sun_path, socket_path.c_str(), sizeof a.sun_path - 1);
  std::string line;
  const std::string request = R"({"protocol":"navd.v1","id":1,"cmd":"history"})" "\n";
  if (::connect(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0 &&
      ::send(fd, request.data(), request.size(), MSG_NOSIGNAL) == static_cast<ssize_t>(request.size())) {
    char buf[65536];
    pollfd p{fd, POLLIN, 0};
    while (line.find('\n') == std::string::npos && line.size() < (64u << 20) && ::poll(&p, 1, 30000) > 0) {
      const ssize_t n = ::recv(fd, buf, sizeof buf, 0);
      if (n <= 0) break;
      line.append(buf, static_cast<std::size_t>(n));
    }
  }
  ::close(fd);
  try {
    const json j = json::parse(line.substr(0, line.find('\n')));
    if (j.value("ok", false) && j.contains("result")) return j["result"];
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

/// With NAVTUI_UPDATE_DOCS=1: this run's screens into docs/tui.md's "system-captures" region.
void publish(const std::vector<const Screens*>& all) {
  const char* update = std::getenv("NAVTUI_UPDATE_DOCS");
  if (!update || std::string(update) != "1") return;
  std::vector<test::DocCapture> captures;
  for (const Screens* screens : all) {
    const std::string size = screens->name().substr(screens->name().find('_') + 1);
    int n = 0;
    for (const auto& [title, screen] : screens->shots())
      captures.push_back({"system-" + size + "-" + std::to_string(++n), "The real system, " + size + ", UTF-8", title, screen});
  }
  // This region is an example of one run (times and values differ from run to run): it is
  // written, never compared.
  const std::string md = test::captures_markdown(captures);
  const auto doc = test::read_text(DOCS_TUI_MD);
  const auto region = doc ? test::find_region(*doc, "system-captures") : std::nullopt;
  ASSERT_TRUE(region) << DOCS_TUI_MD << " has no system-captures region";
  std::ofstream(DOCS_TUI_MD, std::ios::binary | std::ios::trunc) << doc->substr(0, region->begin) << md << doc->substr(region->end);
}

double parameter(const json& values, std::size_t i) {
  return i < 3 ? values["misalignment_deg"][i].get<double>() : values["scale_factor"].get<double>();
}

TEST(TuiSystem, PilotCalibratesWithKeysAndTheStoreHoldsWhatWasAccepted) {
  // The sea-trial mounting of scripts/run.sh, so the accepted values are clearly not the stored zero.
  // 10x as scripts/run.sh: at 20x a loaded 2-core machine starves navd and the solution suffers.
  navd_e2e::System sys({10.0, 300.0, {"--seed", "7", "--misalignment-deg", "0.69,-2.19,1.36", "--scale-factor", "0.054",
                                      "--hold-after-s", "600"}});
  // The restart below is one beyond the resume window: navd does not continue the calibration
  // from its checkpoint (that path is E2eResume's), so navtui's "lost" path is what is shown.
  ASSERT_TRUE(sys.start_emulator()) << sys.logs();
  sys.append_to_config("[calibration]\nresume_within_s = 0.0\n");
  ASSERT_TRUE(sys.start_navd()) << sys.logs();
  const std::string socket = "--socket " + quote(sys.socket_path());
  Tmux small(sys.dir(), 80, 24, "C.UTF-8", socket);
  Tmux large(sys.dir(), 160, 48, "C.UTF-8", socket);
  ASSERT_TRUE(small.ok() && large.ok());
  Screens screens("system_80x24");
  Screens big("system_160x48");

  // Step 1: the pre-checks pass one by one while navd aligns moored in waves.
  ASSERT_TRUE(small.wait_for("Pre-checks")) << small.capture();
  screens.add("Step 1, pre-checks while navd aligns", small.capture());
  ASSERT_TRUE(small.wait_for("[ok]      INS aligned", 120s)) << small.capture() << sys.logs();
  ASSERT_TRUE(small.wait_for("[ok]      GNSS fix and quality", 30s)) << small.capture();
  ASSERT_TRUE(small.wait_for("[ok]      DVL bottom lock", 30s)) << small.capture();
  // The DVL's own altitude report (the emulator's Water Linked output over its flat seabed,
  // sim/wire_export.hpp), as navd passes it on (sensors[].altitude_m).
  std::string s = small.capture();
  {
    static const std::regex shown(R"(\[ok\]      DVL bottom lock      bottom lock, altitude ([0-9.]+) m)");
    std::smatch m;
    ASSERT_TRUE(std::regex_search(s, m, shown)) << s;
    const json st = sys.status().value_or(json());
    double reported = -1.0;
    for (const auto& x : st.value("sensors", json::array()))
      if (x.value("kind", "") == "dvl" && x.contains("altitude_m") && x["altitude_m"].is_number()) reported = x["altitude_m"].get<double>();
    ASSERT_GE(reported, 0.0) << "navd reports no DVL altitude: " << st.dump().substr(0, 600);
    // Moored in waves the altitude moves by a few decimetres between the screen and the status.
    EXPECT_NEAR(std::stod(m[1].str()), reported, 2.0) << s;
  }
  EXPECT_TRUE(has(s, "press s to start one")) << s;
  screens.add("Step 1, pre-checks: aligned, GNSS and bottom lock ok, not yet under way", s);

  // Start with the keys; nothing is sent before the confirmation.
  const json before = sys.status().value_or(json());
  ASSERT_TRUE(before.is_object());
  const std::uint64_t generation = before["calibration"].value("generation", std::uint64_t{0});
  small.keys("s");
  ASSERT_TRUE(small.wait_for("Restart the calibration?")) << small.capture();
  small.keys("y");
  json started;
  ASSERT_TRUE(navd_e2e::poll_until(
      [&] {
        started = sys.status().value_or(json());
        return started.is_object() && started["calibration"].value("mode", "") == "calibrate";
      },
      30s))
      << small.capture();
  EXPECT_GT(started["calibration"].value("generation", std::uint64_t{0}), generation);

  // Step 2 follows by itself once navd collects; the instruction changes through the manoeuvre.
  // The large pane shows the convergence plots next to the instruction: they must grow.
  std::vector<std::string> codes;
  std::string first_plots, last_plots;
  bool respawned = false;
  int cells_before_respawn = 0, restored_cells = 0;
  bool converged = false;
  const auto deadline = std::chrono::steady_clock::now() + 150s;
  while (std::chrono::steady_clock::now() < deadline) {
    s = small.capture();
    if (has(s, "CONVERGED after")) {
      converged = true;
      break;
    }
    // The instruction as the pilot sees it, in step 1 (waiting) and step 2 (manoeuvre).
    const std::string code = instruction_code(s);
    if (!code.empty() && (codes.empty() || codes.back() != code)) {
      codes.push_back(code);
      const bool manoeuvre = has(s, "Calibration 2/4 Manoeuvre");
      if (manoeuvre) {
        EXPECT_TRUE(has_braille(s)) << s;  // the track plot
      }
      screens.add(std::string(manoeuvre ? "Step 2, manoeuvre: " : "Step 1, waiting: ") + code, s);
    }
    const std::string l = large.capture();
    if (has(l, "Calibration 2/4 Manoeuvre") && has_braille(l)) {
      if (first_plots.empty()) {
        first_plots = l;
        big.add("Step 2, manoeuvre with the convergence plots (early)", l);
      }
      last_plots = l;
      // The pilot's ssh session drops and navtui starts again: the plots come back from navd's
      // history at once, not only from the telemetry that follows. The restored plots have at
      // least most of the cells they had (the x axis rescales as time goes on, so not exactly
      // the same cells); a navtui drawing only what it received since it connected has a few
      // samples, which draw ~150 cells here (TuiViewModel.RestoredPlotsDrawManyMoreCells...:
      // 148 for one sample against 767 for 41), so the restart waits for plots of 400 cells.
      const int cells = braille_cells(columns_from(l, 80));
      if (!respawned && cells >= 400) {
        respawned = true;
        ASSERT_TRUE(large.respawn());
        ASSERT_TRUE(large.wait_for("connected ", 30s)) << large.capture();
        ASSERT_TRUE(large.wait_for("Calibration 2/4 Manoeuvre")) << large.capture();
        const std::string again = large.capture();
        restored_cells = braille_cells(columns_from(again, 80));
        EXPECT_GE(restored_cells, cells * 3 / 4) << "before the restart of navtui:\n" << l << "after:\n" << again;
        big.add("navtui restarted mid-calibration: the plots restored from navd's history", again);
        cells_before_respawn = cells;
      }
    }
    std::this_thread::sleep_for(250ms);
  }
  ASSERT_TRUE(converged) << small.capture() << sys.logs();
  EXPECT_TRUE(respawned) << "the plots never had enough cells to restart navtui on";
  std::cout << "navtui restarted mid-calibration: " << cells_before_respawn << " plot cells before, " << restored_cells
            << " right after it connected\n";
  big.add("Step 2, manoeuvre with the convergence plots (late)", last_plots);
  // At convergence the instruction turns to the review (step 2 of the large pane shows it).
  large.keys("2");
  ASSERT_TRUE(large.wait_for("[review_and_accept]")) << large.capture();
  big.add("Step 2 after convergence: the instruction says review and accept", large.capture());
  codes.push_back("review_and_accept");
  // The instruction changed through the run: waiting (get under way), at least one manoeuvre
  // instruction (the loops, legs, speed changes), then the review.
  std::set<std::string> manoeuvre_codes;
  for (const auto& c : codes)
    if (c != "none" && c != "review_and_accept" && c != "get_under_way" && c.rfind("wait_", 0) != 0) manoeuvre_codes.insert(c);
  EXPECT_GE(manoeuvre_codes.size(), 1u) << "instructions seen: " << ::testing::PrintToString(codes);
  EXPECT_GE(std::set<std::string>(codes.begin(), codes.end()).size(), 3u) << ::testing::PrintToString(codes);
  ASSERT_FALSE(first_plots.empty());
  // The right half of the 160x48 pane is the convergence panel: its plots moved on.
  EXPECT_TRUE(has_braille(columns_from(first_plots, 80)));
  EXPECT_NE(columns_from(first_plots, 80), columns_from(last_plots, 80));

  // Step 3: converged; the wizard moved there by itself.
  ASSERT_TRUE(small.wait_for("Calibration 3/4 Convergence")) << small.capture();
  screens.add("Step 3, converged", small.capture());
  // The large pane was sent to step 2 by hand: it stays there until the state changes again.
  large.keys("3");
  ASSERT_TRUE(large.wait_for("CONVERGED after")) << large.capture();
  big.add("Step 3, converged", large.capture());

  // Step 4: tick exactly gamma and k, Enter, read the confirmation, y.
  small.keys("4");
  ASSERT_TRUE(small.wait_for("Decision: old vs new")) << small.capture();
  const auto shown = toggles(small.capture());
  ASSERT_TRUE(shown) << small.capture();
  const std::array<bool, 4> want{false, false, true, true};
  const char* key_of[4] = {"a", "b", "g", "k"};
  for (std::size_t i = 0; i < 4; ++i)
    if ((*shown)[i] != want[i]) small.keys(key_of[i]);
  ASSERT_TRUE(small.wait_for("[ ]    α")) << small.capture();
  ASSERT_TRUE(small.wait_for("[x]    k")) << small.capture();
  EXPECT_EQ(toggles(small.capture()), want) << small.capture();
  small.keys("Enter");
  ASSERT_TRUE(small.wait_for("only=gamma,k")) << small.capture();
  s = small.capture();
  EXPECT_TRUE(has(s, "Kept as stored: α +0.000°, β +0.000°")) << s;
  screens.add("Step 4, the confirmation says what will be written", s);
  const json at_confirm = sys.status().value_or(json());
  ASSERT_TRUE(at_confirm.is_object());
  // navtui cancels a pending confirmation when navd's calibration state changes under it (the
  // verdict can flip converged -> collecting -> converged on a loaded machine): the pilot then
  // confirms again, and so does the test, a few times at most.
  bool accepted = false;
  for (int attempt = 0; attempt < 3 && !accepted; ++attempt) {
    small.keys("y");
    const auto until = std::chrono::steady_clock::now() + 30s;
    while (std::chrono::steady_clock::now() < until) {
      const std::string now = small.capture();
      if (has(now, "accepted γ, k; stored now")) {
        accepted = true;
        break;
      }
      if (has(now, "confirm again")) {
        small.keys("Enter");
        ASSERT_TRUE(small.wait_for("only=gamma,k")) << small.capture();
        break;
      }
      std::this_thread::sleep_for(200ms);
    }
  }
  ASSERT_TRUE(accepted) << small.capture();
  EXPECT_TRUE(navd_test::read_file(sys.dir() + "/state/calibration.toml").size() > 0);  // navd saved it
  screens.add("Step 4, after the accept: the stored calibration", small.capture());

  // navd's store: gamma and k are the estimate at the accept, alpha and beta the old values.
  const json after = sys.status().value_or(json());
  ASSERT_TRUE(after.is_object());
  const json& old_stored = before["calibration"]["stored"];
  const json& stored = after["calibration"]["stored"];
  const json& est = at_confirm["calibration"]["estimate"];
  const json& sig = at_confirm["calibration"]["sigma"];
  EXPECT_EQ(parameter(stored, 0), parameter(old_stored, 0));
  EXPECT_EQ(parameter(stored, 1), parameter(old_stored, 1));
  for (std::size_t i : {std::size_t{2}, std::size_t{3}}) {
    // Converged means the estimate is stable: what navd took a moment after the confirmation
    // screen differs from the value on it by less than its sigma.
    EXPECT_NEAR(parameter(stored, i), parameter(est, i), parameter(sig, i)) << "parameter " << i;
    EXPECT_NE(parameter(stored, i), parameter(old_stored, i)) << "parameter " << i;
  }
  const json& store = after["calibration"]["store"];
  EXPECT_EQ(store.value("history", 0), 1);
  ASSERT_TRUE(store.contains("entries") && store["entries"].is_array() && !store["entries"].empty()) << store.dump();
  const json& entry = store["entries"].back();
  EXPECT_EQ(entry.value("source", ""), "accept");
  EXPECT_EQ(entry["parameters"], json::array({"gamma", "k"}));
  EXPECT_EQ(parameter(entry["calibration"], 2), parameter(stored, 2));
  // The history panel: the accepted entry with its date and data window.
  small.keys("4");
  ASSERT_TRUE(small.wait_for("Stored calibration")) << small.capture();
  large.keys("4");
  ASSERT_TRUE(large.wait_for("History")) << large.capture();
  EXPECT_TRUE(large.wait_for(". . γ k")) << large.capture();  // taken: gamma and k
  big.add("Step 4, the stored calibration and its history", large.capture());

  // A second calibration, and navd stopped (SIGTERM) while it collects.
  const auto restart_t0 = std::chrono::steady_clock::now();
  small.keys("s");
  ASSERT_TRUE(small.wait_for("Restart the calibration?")) << small.capture();
  small.keys("y");
  std::optional<json> running;
  ASSERT_TRUE(navd_e2e::poll_until(
      [&] {
        running = navd_history(sys.socket_path());
        return running && running->value("active", false) && (*running)["parameters"].size() >= 5;
      },
      60s))
      << (running ? running->dump().substr(0, 400) : "no history") << sys.logs();
  ASSERT_TRUE(large.wait_for("Calibration 2/4 Manoeuvre")) << large.capture();
  sys.navd().signal(SIGTERM);
  ASSERT_TRUE(sys.navd().wait_exit(30s)) << sys.logs();
  EXPECT_TRUE(WIFEXITED(sys.navd().status()) && WEXITSTATUS(sys.navd().status()) == 0) << sys.navd().status() << sys.logs();
  ASSERT_TRUE(small.wait_for("reconnecting")) << small.capture();
  screens.add("navd stopped during a calibration: reconnecting", small.capture());
  ASSERT_TRUE(large.wait_for("reconnecting")) << large.capture();
  s = large.capture();
  EXPECT_TRUE(has_braille(columns_from(s, 80))) << s;  // navtui keeps what it drew while navd is away
  big.add("navd stopped during a calibration: reconnecting, the plots kept", s);

  // The same navd.toml again: what navd kept is on disk only.
  ASSERT_TRUE(sys.start_navd()) << sys.logs();
  ASSERT_TRUE(small.wait_for("connected ", 30s)) << small.capture();
  const auto lost = navd_history(sys.socket_path());
  ASSERT_TRUE(lost) << sys.logs();
  EXPECT_FALSE(lost->value("active", true)) << lost->dump();
  EXPECT_TRUE((*lost)["parameters"].empty() && (*lost)["track"].empty()) << lost->dump().substr(0, 400);
  const json back = sys.status().value_or(json());
  ASSERT_TRUE(back.is_object());
  EXPECT_EQ(back["calibration"].value("mode", ""), "navigate");
  // The accepted gamma and k, loaded from the file: equal up to the last bit or two of the
  // file's round trip (radians inside, degrees in the status: one ulp was seen, 1.4274238731829079
  // against 1.427423873182908).
  for (std::size_t i = 0; i < 4; ++i)
    EXPECT_NEAR(parameter(back["calibration"]["stored"], i), parameter(stored, i), 1e-12) << "parameter " << i;
  EXPECT_EQ(back["calibration"]["store"].value("history", 0), 1);
  // The wizard went back to the pre-checks by itself, says what happened, and navd aligns again.
  ASSERT_TRUE(small.wait_for("navd restarted: the calibration in progress was lost")) << small.capture();
  ASSERT_TRUE(small.wait_for("[not yet] INS aligned")) << small.capture();
  EXPECT_TRUE(small.wait_for("No calibration running: press s to start one.")) << small.capture();
  screens.add("navd restarted: the calibration in progress is lost, navd aligns again", small.capture());
  ASSERT_TRUE(large.wait_for("navd restarted: the calibration in progress was lost")) << large.capture();
  large.keys("4");
  ASSERT_TRUE(large.wait_for(". . γ k")) << large.capture();  // the history panel from navd's file
  EXPECT_TRUE(large.wait_for("No calibration has run since navd started")) << large.capture();
  big.add("navd restarted: the stored calibration and its history, from navd's file", large.capture());
  std::cout << "second calibration, navd stopped and started again, navtui reconnected: "
            << std::chrono::duration<double>(std::chrono::steady_clock::now() - restart_t0).count() << " s wall\n";
  publish({&screens, &big});
}

}  // namespace
}  // namespace navd::tui
