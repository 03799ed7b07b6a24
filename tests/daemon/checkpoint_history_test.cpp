// SPDX-License-Identifier: Apache-2.0
// The plots' history in the calibration checkpoint, handed to the writer thread as the rows
// sampled since the checkpoint before (daemon/record/history_update.hpp): the file still holds
// the whole history, exactly as CalibrationHistory::history() gives it, through the ring's
// wrapping, a new calibration and a restored one; and at 4 h of history a checkpoint copies on
// the calling (I/O) thread only the rows of its own 2 s.
#include <gtest/gtest.h>

#include <cmath>

#include "daemon/app/calibration_resume.hpp"
#include "daemon/control/calibration_history.hpp"
#include "daemon/record/calibration_checkpoint.hpp"
#include "daemon/record/history_update.hpp"
#include "nav/earth.hpp"
#include "tests/common/temp_dir.hpp"

namespace navd {
namespace {

constexpr double kDeg = M_PI / 180.0;
const nav::Geodetic kOrigin{43.5 * kDeg, 10.25 * kDeg, 0.0};

NavSnapshot calibrating(double t_s, double started_s, std::uint32_t generation, bool resumed = false) {
  NavSnapshot s;
  s.mode = NavMode::navigating;
  s.solution.phase = nav::AlignPhase::Navigating;
  s.solution.t = nav::Time::from_s(t_s);
  s.solution.position = nav::Earth::wgs84().geodetic_from_ned(kOrigin, nav::Vec3(0.5 * t_s, 0.1 * t_s, 0.0));
  s.calibration.mode = nav::CalibrationMode::Calibrate;
  s.calibration.state = nav::CalibrationState::Collecting;
  s.calibration.generation = generation;
  s.calibration.started = nav::Time::from_s(started_s);
  s.calibration.resumed = resumed;
  for (std::size_t i = 0; i < 4; ++i) {
    s.calibration.params[i].estimate = 1e-4 * t_s * static_cast<double>(i + 1);
    s.calibration.params[i].sigma = 1.0 / (1.0 + t_s);
  }
  return s;
}

DaemonConfig config_in(const test_support::TempDir& dir) {
  DaemonConfig cfg;
  cfg.state_directory = dir.path();
  cfg.calibration_resume_within_s = 1e9;  // the test's checkpoints are never too old
  return cfg;
}

/// The history in the checkpoint file (after the resumer that wrote it is gone: its writer
/// thread writes the last offered checkpoint before it ends).
std::optional<protocol::History> history_in_file(const DaemonConfig& cfg) {
  const record::CheckpointLoadResult r =
      record::load_checkpoint(record::checkpoint_path(cfg.state_directory), record::unix_now_ns(), 1e9);
  EXPECT_EQ(r.status, record::CheckpointLoad::loaded) << r.message;
  if (!r.checkpoint) return std::nullopt;
  return r.checkpoint->history;
}

TEST(CheckpointHistory, TheFileHoldsTheWholeHistoryThroughWrapsAndANewCalibration) {
  test_support::TempDir dir("navd-ckpt-history");
  const DaemonConfig cfg = config_in(dir);
  CalibrationHistory hist(1.0, 60);  // a small ring: it wraps after 60 s
  protocol::History expected;
  {
    CalibrationResumer resumer(cfg);
    // A row every second, a checkpoint every other (each one written: kPeriod_s apart).
    auto second = [&](double t_s, const NavSnapshot& s) {
      hist.observe(s);
      if (static_cast<int>(t_s) % 2 == 0) resumer.tick(s, t_s, hist);
    };
    double t_s = 10.0;
    for (; t_s < 200.0; t_s += 1.0) second(t_s, calibrating(t_s, 10.0, 1));
    // A new calibration: its rows are new ones, the earlier calibration's are not extended.
    for (; t_s <= 300.0; t_s += 1.0) second(t_s, calibrating(t_s, 200.0, 2));
    expected = hist.history();
  }
  ASSERT_EQ(expected.samples.size(), 60u);
  ASSERT_TRUE(expected.truncated);
  const std::optional<protocol::History> got = history_in_file(cfg);
  ASSERT_TRUE(got);
  ASSERT_EQ(got->samples.size(), expected.samples.size());
  EXPECT_EQ(got->samples.front().t_s, expected.samples.front().t_s);
  EXPECT_EQ(*got, expected);
}

TEST(CheckpointHistory, ARestoredHistoryShiftedInTimeIsWrittenAsItIsNow) {
  test_support::TempDir dir("navd-ckpt-history");
  const DaemonConfig cfg = config_in(dir);
  CalibrationHistory before(1.0);
  for (int i = 0; i < 50; ++i) before.observe(calibrating(100.0 + i, 10.0, 1));
  CalibrationHistory hist(1.0);
  hist.restore(before.history());
  protocol::History expected;
  {
    CalibrationResumer resumer(cfg);
    // Resumed at 3 s; a step later the manager dates the start back (every restored row's time moves).
    NavSnapshot s = calibrating(3.0, 3.0, 5, true);
    hist.observe(s);
    resumer.tick(s, 3.0, hist);
    s = calibrating(3.01, 3.0 - 140.0, 5, true);
    hist.observe(s);
    for (double t_s = 5.0; t_s < 20.0; t_s += CalibrationResumer::kPeriod_s) {
      s = calibrating(t_s, 3.0 - 140.0, 5, true);
      hist.observe(s);
      resumer.tick(s, t_s, hist);
    }
    expected = hist.history();
  }
  ASSERT_TRUE(expected.resumed_t_s);
  const std::optional<protocol::History> got = history_in_file(cfg);
  ASSERT_TRUE(got);
  EXPECT_EQ(*got, expected);
}

TEST(CheckpointHistory, AtFourHoursACheckpointCopiesOnlyItsOwnRowsOnTheCallingThread) {
  test_support::TempDir dir("navd-ckpt-history");
  const DaemonConfig cfg = config_in(dir);
  CalibrationHistory hist(1.0);
  constexpr std::uint64_t kFourHours = 4 * 3600;
  double t_s = 1.0;
  for (std::uint64_t i = 0; i < kFourHours; ++i, t_s += 1.0) hist.observe(calibrating(t_s, 0.0, 1));
  ASSERT_EQ(hist.size(), kFourHours);
  protocol::History expected;
  {
    CalibrationResumer resumer(cfg);
    resumer.tick(calibrating(t_s, 0.0, 1), t_s, hist);
    EXPECT_EQ(resumer.history_rows_copied(), kFourHours) << "the first checkpoint of a calibration takes it whole";
    for (int checkpoint = 1; checkpoint <= 10; ++checkpoint) {
      for (int row = 0; row < 2; ++row, t_s += 1.0) hist.observe(calibrating(t_s, 0.0, 1));
      resumer.tick(calibrating(t_s, 0.0, 1), t_s, hist);
      EXPECT_EQ(resumer.history_rows_copied(), kFourHours + 2u * static_cast<std::uint64_t>(checkpoint))
          << "checkpoint " << checkpoint << ": only the 2 rows sampled since the one before";
    }
    expected = hist.history();
  }
  const std::optional<protocol::History> got = history_in_file(cfg);
  ASSERT_TRUE(got);
  EXPECT_EQ(got->samples.size(), kFourHours);  // the ring's capacity: the oldest rows left
  EXPECT_EQ(*got, expected);
}

record::HistoryUpdate rows(std::uint64_t first, std::size_t n, bool replace, std::uint64_t oldest) {
  record::HistoryUpdate u;
  u.replace = replace;
  u.first_row = first;
  u.oldest_row = oldest;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = static_cast<double>(first + i);
    u.history.samples.push_back({t, {}});
    u.history.track.push_back({t, t, 0.0, 0.0});
  }
  return u;
}

TEST(HistoryUpdate, ExtendsFollowingRowsDropsTheOldOnesAndStartsOverOnAGap) {
  record::HistoryUpdate h;
  record::extend(h, rows(0, 5, true, 0));
  record::extend(h, rows(5, 3, false, 2));  // rows 0 and 1 left the ring
  ASSERT_EQ(h.history.samples.size(), 6u);
  EXPECT_EQ(h.first_row, 2u);
  EXPECT_DOUBLE_EQ(h.history.samples.front().t_s, 2.0);
  EXPECT_DOUBLE_EQ(h.history.track.back().t_s, 7.0);
  // Rows that do not follow the last (none of 8..9 seen): what it has is no prefix of them.
  record::extend(h, rows(10, 2, false, 2));
  ASSERT_EQ(h.history.samples.size(), 2u);
  EXPECT_EQ(h.first_row, 10u);
  // A replace takes over, header fields included.
  record::HistoryUpdate r = rows(40, 1, true, 40);
  r.history.generation = 9;
  record::extend(h, std::move(r));
  EXPECT_EQ(h.history.generation, 9u);
  ASSERT_EQ(h.history.samples.size(), 1u);
  EXPECT_DOUBLE_EQ(h.history.samples.front().t_s, 40.0);
}

}  // namespace
}  // namespace navd
