// SPDX-License-Identifier: Apache-2.0
// kill -9 of the whole navd process while it calibrates and while it accepts a calibration, on
// the emulated vehicle: after each kill navd is restarted on the same navd.toml, and the stored
// calibration must be exactly the old one (the file byte for byte) or exactly the new one (it
// loads with navd's own loader, is the old history plus one accept, and holds the values the
// accept reply gave when that reply got out), navd must start on it, re-align and navigate.
// tests/daemon/store_kill_test.cpp kills a writer at random instants of the save itself; this is
// the same guarantee through the daemon's command path (control socket -> navigation thread ->
// save on the I/O thread -> reply).
#include <gtest/gtest.h>

#include <iostream>

#include "e2e_calibration_util.hpp"

namespace {

using namespace navd_e2e;
namespace record = navd::record;

// 20x: this test asserts what is stored and that navd comes back, not accuracy (which slips at
// 20x on a loaded machine, e2e_calibration_test.cpp); no IMU overflow or gap measured at 20x.
constexpr double kSpeed = 20.0;
// On TRAJ03 from the start (no mooring): navd aligns in motion from GNSS, at the start and after
// every restart, and navigates at a 1 deg heading sigma (kQuickAlignmentHeadingSigmaDeg, ~60
// simulated s instead of ~280 s): what is tested is that it re-aligns and navigates on the
// stored calibration, not how well it aligns (e2e_alignment_test.cpp).
constexpr double kMooredS = 0.0;
// At rest after TRAJ03 for long enough that the emulator outlives every restart of the test.
const std::vector<std::string> kHoldAfter = {"--hold-after-s", "1200"};
// Alignment after a restart: in motion from GNSS on the trajectory, or moored (300 s of
// gyrocompassing) if the restart falls in the rest after it; 900 simulated s are ample.
constexpr double kAlignS = 900.0;
// Collecting this long before a kill, so the calibration states have moved off the stored values.
constexpr double kCollectS = 40.0;

// The calibration this run starts from, set by command (a stored "old" with known values).
constexpr const char* kOldSet =
    "calibration set --misalignment-deg 0.5,-2.0,1.2 --scale-factor 0.05 --sigma-misalignment-deg 0.3,0.3,0.3 "
    "--sigma-scale-factor 0.003";
const CalValues kOld{{0.5, -2.0, 1.2}, 0.05};

class E2eCrash : public ::testing::Test {
 protected:
  E2eCrash() : sys_({kSpeed, kMooredS, with_hold(), kQuickAlignmentHeadingSigmaDeg}) {}

  static std::vector<std::string> with_hold() {
    auto a = sea_trial_emulator_args();
    a.insert(a.end(), kHoldAfter.begin(), kHoldAfter.end());
    return a;
  }

  std::string file() const { return stored_calibration_path(sys_); }

  void wait_navigating() {
    const auto st = sys_.wait_mode({"navigating"}, wall_for(kAlignS, kSpeed));
    ASSERT_TRUE(st && st->value("mode", "") == "navigating") << (st ? st->dump() : "no status") << sys_.logs();
  }

  /// calibration start, then wait until it has collected kCollectS of manoeuvre.
  void calibrate_for_a_while() {
    const NavctlOutcome started = navctl(sys_, "calibration start");
    ASSERT_EQ(started.exit_code, 0) << started.out;
    std::optional<json> last;
    const bool collected = poll_until(
        [&] {
          last = sys_.status();
          return last && (*last)["calibration"]["manoeuvre"].value("collecting_s", 0.0) >= kCollectS;
        },
        wall_for(kAlignS, kSpeed));
    ASSERT_TRUE(collected) << (last ? (*last)["calibration"].dump() : "no status") << sys_.logs();
  }

  void kill_navd() {
    sys_.navd().signal(SIGKILL);
    ASSERT_TRUE(sys_.navd().wait_exit(10s));
    ASSERT_TRUE(WIFSIGNALED(sys_.navd().status()) && WTERMSIG(sys_.navd().status()) == SIGKILL)
        << "navd ended on its own before the kill: status " << sys_.navd().status() << sys_.logs();
  }

  /// Restarts navd on the same navd.toml; it must come up on `expected` (the file's current
  /// calibration), not calibrating, and navigate again.
  void restart_and_check(const record::StoredCalibration& expected) {
    ASSERT_TRUE(sys_.start_navd()) << "navd did not come back after the kill" << sys_.logs();
    const auto st = sys_.status();
    ASSERT_TRUE(st) << sys_.logs();
    const json& cal = (*st)["calibration"];
    const auto in_use = cal_values(cal.value("stored", json::object()));
    ASSERT_TRUE(in_use) << cal.dump();
    EXPECT_TRUE(same_values(*in_use, cal_values(expected.current.calibration)))
        << "navd started on " << to_string(*in_use) << ", the file holds "
        << to_string(cal_values(expected.current.calibration));
    EXPECT_TRUE(cal["store"].value("loaded", false)) << cal.dump();
    EXPECT_EQ(cal["store"].value("history", -1), static_cast<int>(expected.history.size())) << cal.dump();
    EXPECT_EQ(cal.value("mode", ""), "navigate") << "resume_within_s = 0: an interrupted calibration is not resumed";
    const auto t0 = std::chrono::steady_clock::now();
    wait_navigating();
    std::cout << "re-aligned after the restart in "
              << std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() << " s wall\n";
  }

  System sys_;
};

/// The file must load as one complete version: navd's loader rejects a partial or corrupt file.
record::StoredCalibration load_intact(const std::string& path) {
  const record::LoadResult r = record::load_calibration(path);
  EXPECT_TRUE(r.stored) << "stored calibration broken after kill -9: " << r.message << "\n"
                        << navd_test::read_file(path);
  return r.stored.value_or(record::StoredCalibration{});
}

TEST_F(E2eCrash, KillNineWhileCalibratingAndWhileAcceptingKeepsTheOldOrTheNewCalibration) {
  // What is checked here is the stored file; continuing the interrupted calibration after a
  // restart is e2e_resume_test.cpp's, so it is off: every restart comes up in navigate mode.
  ASSERT_TRUE(sys_.start_emulator()) << sys_.logs();
  sys_.append_to_config("[calibration]\nresume_within_s = 0.0\n");
  ASSERT_TRUE(sys_.start_navd()) << sys_.logs();
  wait_navigating();
  ASSERT_FALSE(HasFatalFailure());

  // The old calibration: a stored file with known values.
  const NavctlOutcome set = navctl(sys_, kOldSet);
  ASSERT_EQ(set.exit_code, 0) << set.out;
  ASSERT_TRUE(set.result && set.result->value("saved", false)) << set.out;
  std::string bytes = navd_test::read_file(file());
  record::StoredCalibration stored = load_intact(file());
  ASSERT_TRUE(same_values(cal_values(stored.current.calibration), kOld)) << bytes;

  // kill -9 while calibrating: a calibration in progress is never written, the old file stays.
  calibrate_for_a_while();
  ASSERT_FALSE(HasFatalFailure());
  kill_navd();
  ASSERT_FALSE(HasFatalFailure());
  EXPECT_EQ(navd_test::read_file(file()), bytes) << "the file changed although nothing was accepted";
  restart_and_check(load_intact(file()));
  ASSERT_FALSE(HasFatalFailure());

  // kill -9 at each step of the accept's path: control socket -> command queue -> navigation
  // thread -> save on the I/O thread (temp file written, fsync, closed, renamed over the old
  // file, directory fsync) -> reply. The kills are aimed at the save's steps, caught with inotify
  // on the state directory; the test reacts within tens of microseconds, so a kill lands at the
  // step named or, where navd is quicker (close -> rename), a step later. Every outcome must be
  // the old or the new file; the outcome of each kill is printed.
  struct Moment {
    const char* name;
    std::uint32_t mask;   // 0: right after sending; IN_*: on that event; ~0u: once the reply is read
    const char* prefix;
  };
  const std::string temp_prefix = std::string(record::kCalibrationFileName) + ".tmp-";
  const std::vector<Moment> moments = {
      {"at once, before navd has handled the accept", 0, ""},
      {"temp file created (writing, fsync)", IN_CREATE, temp_prefix.c_str()},
      {"temp file written and closed, not yet renamed", IN_CLOSE_WRITE, temp_prefix.c_str()},
      {"renamed into place, directory not yet synced, no reply yet", IN_MOVED_TO, "calibration.toml"},
      {"after the reply", ~0u, ""},
  };
  int id = 100;
  std::string outcomes;
  for (const Moment& m : moments) {
    SCOPED_TRACE(std::string("kill -9 ") + m.name);
    calibrate_for_a_while();
    ASSERT_FALSE(HasFatalFailure());
    DirWatch watch(sys_.dir() + "/state");
    ASSERT_TRUE(watch.ok());
    ControlConnection c(sys_.socket_path());
    ASSERT_TRUE(c.connected());
    ++id;
    ASSERT_TRUE(c.send_line(R"({"protocol":"navd.v1","id":)" + std::to_string(id) +
                            R"(,"cmd":"calibration.accept","force":true})"));
    std::string received;
    if (m.mask == ~0u) {
      ASSERT_TRUE(poll_until(
          [&] {
            received += c.read_all(10ms);
            return reply_with_id(received, id).has_value();
          },
          60s))
          << "no reply to the accept: " << received << sys_.logs();
    } else if (m.mask != 0) {
      ASSERT_TRUE(watch.wait_for(m.mask, m.prefix, 60s)) << "navd never reached that step" << sys_.logs();
    }
    kill_navd();
    ASSERT_FALSE(HasFatalFailure());
    // What navd wrote before it died is still in our socket's receive buffer.
    received += c.read_until_closed(30s);
    const auto reply = reply_with_id(received, id);

    const std::string after_bytes = navd_test::read_file(file());
    const record::StoredCalibration after = load_intact(file());
    ASSERT_FALSE(HasFailure());
    if (after_bytes == bytes) {
      outcomes += " old";
      EXPECT_FALSE(reply && reply->value("ok", false) && (*reply)["result"].value("saved", false))
          << "navd replied saved but the file is the old one: " << reply->dump();
    } else {
      outcomes += " new";
      EXPECT_EQ(after.current.source, "accept");
      ASSERT_EQ(after.history.size(), stored.history.size() + 1) << after_bytes;
      for (std::size_t i = 0; i < stored.history.size(); ++i)
        EXPECT_TRUE(same_values(cal_values(after.history[i].calibration), cal_values(stored.history[i].calibration)))
            << "history entry " << i << " changed";
      if (reply && reply->value("ok", false)) {
        outcomes += "(reply)";
        const auto new_values = cal_values((*reply)["result"].value("new", json::object()));
        ASSERT_TRUE(new_values) << reply->dump();
        EXPECT_TRUE(same_values(cal_values(after.current.calibration), *new_values))
            << "stored " << to_string(cal_values(after.current.calibration)) << ", reply " << to_string(*new_values);
      }
    }
    std::cout << "kill -9 " << m.name << ": " << (after_bytes == bytes ? "old" : "new")
              << " calibration stored, reply " << (reply ? reply->dump() : "none") << "\n";
    bytes = after_bytes;
    stored = after;
    restart_and_check(stored);
    ASSERT_FALSE(HasFatalFailure());
  }
  std::cout << "outcomes by moment:" << outcomes << "\n";
}

}  // namespace
