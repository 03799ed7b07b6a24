// navtui end to end against the real system (label e2e): `navsim emulate` at 10x real time and
// navd on the navd.toml it writes (tests/daemon/e2e_system.hpp: private directory, free ports,
// process groups killed), navtui in tmux panes of 80x24 and 160x48 driven only with keys. The
// pilot waits for the pre-checks, starts the calibration with `s y`, watches the instruction
// change through the figure-eight and the plots grow, and at convergence accepts only gamma and
// k with `4`, the toggles, Enter and `y`; navd's stored calibration must then hold exactly that:
// the estimates of gamma and k, the old alpha and beta. Screens go to SCREENS_DIR/screens_system_*.txt.
#include <gtest/gtest.h>

#include <array>
#include <regex>
#include <set>
#include <vector>

#include "e2e_system.hpp"
#include "tmux_pane.hpp"

namespace navd::tui {
namespace {

using namespace std::chrono_literals;
using navd_e2e::json;
using test::has;
using test::has_braille;
using test::quote;
using test::Screens;
using test::Tmux;

/// The instruction code the "Now" panel shows ("> text  [code]"), "" when none is on screen.
std::string instruction_code(const std::string& screen) {
  static const std::regex re(R"(> .*\[([a-z_]+)\])");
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

double parameter(const json& values, std::size_t i) {
  return i < 3 ? values["misalignment_deg"][i].get<double>() : values["scale_factor"].get<double>();
}

TEST(TuiSystem, PilotCalibratesWithKeysAndTheStoreHoldsWhatWasAccepted) {
  // The sea-trial mounting of scripts/run.sh, so the accepted values are clearly not the stored zero.
  // 10x as scripts/run.sh: at 20x a loaded 2-core machine starves navd and the solution suffers.
  navd_e2e::System sys({10.0, 300.0, {"--seed", "7", "--misalignment-deg", "0.69,-2.19,1.36", "--scale-factor", "0.054",
                                      "--hold-after-s", "600"}});
  ASSERT_TRUE(sys.start()) << sys.logs();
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
  // (No altitude on this line: the simulator sends none, sim/wire_export.hpp; the view model test
  // shows it from telemetry that has one.)
  std::string s = small.capture();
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
    }
    std::this_thread::sleep_for(250ms);
  }
  ASSERT_TRUE(converged) << small.capture() << sys.logs();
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
  small.keys("y");
  ASSERT_TRUE(small.wait_for("accepted γ, k; stored now", 30s)) << small.capture();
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
}

}  // namespace
}  // namespace navd::tui
