// SPDX-License-Identifier: Apache-2.0
// The calibration checkpoint file: round trip, atomic replacement, corrupt and stale files, and
// the writer thread.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <limits>

#include "daemon/record/calibration_checkpoint.hpp"
#include "daemon/record/checkpoint_writer.hpp"
#include "tests/common/temp_dir.hpp"

namespace {

using namespace navd::record;
constexpr std::int64_t kNs = 1'000'000'000;

CalibrationCheckpoint sample(std::int64_t written_ns, double elapsed_s = 1234.5) {
  CalibrationCheckpoint c;
  c.written_unix_ns = written_ns;
  c.resume.estimate.misalignment_rad = nav::Vec3(0.0123456789012345, -0.00987654321, 0.0314159265358979);
  c.resume.estimate.scale_factor = -0.0123456789;
  c.resume.estimate.sigma_misalignment_rad = nav::Vec3(0.004, 0.0005, 0.00031);
  c.resume.estimate.sigma_scale_factor = 0.00077;
  c.resume.convergence_time_s = -1.0;
  nav::ManoeuvreProgress& m = c.resume.manoeuvre;
  m.elapsed_s = elapsed_s;
  m.collecting_s = 1100.25;
  m.distance_m = 1843.75;
  m.heading_turned_rad = 13.1;
  m.port_turned_rad = 7.2;
  m.starboard_turned_rad = 20.3;
  m.loops = 4.375;
  m.straight_legs = 3;
  m.min_speed_mps = 1.1;
  m.max_speed_mps = 2.2;
  m.gaps = 2;
  return c;
}

void write_text(const std::string& path, const std::string& text) { std::ofstream(path, std::ios::binary) << text; }

/// `n` rows of a history as CalibrationHistory::history() gives it (degrees, local metres).
navd::protocol::History sample_history(std::size_t n) {
  navd::protocol::History h;
  h.active = true;
  h.generation = 7;
  h.started_t_s = 9.25;
  h.origin = {43.5123456789, 10.2987654321, -1.5};
  h.period_s = 1.0;
  h.truncated = n > 3;
  h.resumed_t_s = 11.125;
  for (std::size_t i = 0; i < n; ++i) {
    const double t = 10.0 + static_cast<double>(i);
    navd::protocol::HistorySample& x = h.samples.emplace_back();
    x.t_s = t;
    x.params = {{{0.5 + 1e-3 * static_cast<double>(i), 0.25}, {-0.1234567890123, 0.03}, {1.0 / 3.0, 1e-7}, {-0.0123, 7.7e-4}}};
    h.track.push_back({t, 1.5 * static_cast<double>(i), -2.0 / 3.0, 359.999});
  }
  return h;
}

TEST(CalibrationCheckpoint, RoundTripsExactly) {
  test_support::TempDir dir("navd-ckpt");
  const std::string path = checkpoint_path(dir.path());
  const CalibrationCheckpoint c = sample(100 * kNs);
  ASSERT_EQ(save_checkpoint(path, c), "");
  const CheckpointLoadResult r = load_checkpoint(path, 105 * kNs, 600.0);
  ASSERT_EQ(r.status, CheckpointLoad::loaded) << r.message;
  const CalibrationCheckpoint& b = *r.checkpoint;
  EXPECT_EQ(b.written_unix_ns, c.written_unix_ns);
  EXPECT_EQ(b.resume.estimate.misalignment_rad, c.resume.estimate.misalignment_rad);
  EXPECT_EQ(b.resume.estimate.sigma_misalignment_rad, c.resume.estimate.sigma_misalignment_rad);
  EXPECT_EQ(b.resume.estimate.scale_factor, c.resume.estimate.scale_factor);
  EXPECT_EQ(b.resume.estimate.sigma_scale_factor, c.resume.estimate.sigma_scale_factor);
  EXPECT_EQ(b.resume.convergence_time_s, -1.0);
  const nav::ManoeuvreProgress &x = b.resume.manoeuvre, &y = c.resume.manoeuvre;
  EXPECT_EQ(x.elapsed_s, y.elapsed_s);
  EXPECT_EQ(x.collecting_s, y.collecting_s);
  EXPECT_EQ(x.distance_m, y.distance_m);
  EXPECT_EQ(x.heading_turned_rad, y.heading_turned_rad);
  EXPECT_EQ(x.port_turned_rad, y.port_turned_rad);
  EXPECT_EQ(x.starboard_turned_rad, y.starboard_turned_rad);
  EXPECT_EQ(x.loops, y.loops);
  EXPECT_EQ(x.straight_legs, y.straight_legs);
  EXPECT_EQ(x.min_speed_mps, y.min_speed_mps);
  EXPECT_EQ(x.max_speed_mps, y.max_speed_mps);
  EXPECT_EQ(x.gaps, y.gaps);
}

// The stability window and the plots' history come back exactly (v2).
TEST(CalibrationCheckpoint, WindowAndHistoryRoundTripExactly) {
  test_support::TempDir dir("navd-ckpt");
  const std::string path = checkpoint_path(dir.path());
  CalibrationCheckpoint c = sample(100 * kNs);
  for (int i = 0; i < 121; ++i)
    c.resume.window.push_back({1e-3 * i, -0.00987654321 + 1e-17 * i, 0.1 / 3.0, -1e-20 * i});
  c.history = sample_history(5);
  ASSERT_EQ(save_checkpoint(path, c), "");
  const CheckpointLoadResult r = load_checkpoint(path, 105 * kNs, 600.0);
  ASSERT_EQ(r.status, CheckpointLoad::loaded) << r.message;
  EXPECT_EQ(r.checkpoint->resume.window, c.resume.window);
  ASSERT_TRUE(r.checkpoint->history);
  EXPECT_EQ(*r.checkpoint->history, *c.history);
  // Without a history or window: none comes back (not an empty one).
  CalibrationCheckpoint bare = sample(100 * kNs);
  ASSERT_EQ(save_checkpoint(path, bare), "");
  const CheckpointLoadResult b = load_checkpoint(path, 105 * kNs, 600.0);
  ASSERT_EQ(b.status, CheckpointLoad::loaded) << b.message;
  EXPECT_TRUE(b.checkpoint->resume.window.empty());
  EXPECT_FALSE(b.checkpoint->history);
  // NaN and infinity (a sigma not known yet) are plot data, kept as such.
  c.history->samples[1].params[3].sigma = std::nan("");
  c.history->track[2].heading_deg = -std::numeric_limits<double>::infinity();
  ASSERT_EQ(save_checkpoint(path, c), "");
  const CheckpointLoadResult n = load_checkpoint(path, 105 * kNs, 600.0);
  ASSERT_EQ(n.status, CheckpointLoad::loaded) << n.message;
  EXPECT_TRUE(std::isnan(n.checkpoint->history->samples[1].params[3].sigma));
  EXPECT_EQ(n.checkpoint->history->track[2].heading_deg, -std::numeric_limits<double>::infinity());
}

// A checkpoint an older navd wrote (v1: no window, no history) still resumes.
TEST(CalibrationCheckpoint, AVersionOneFileStillLoads) {
  test_support::TempDir dir("navd-ckpt");
  const std::string path = checkpoint_path(dir.path());
  write_text(path, R"(# navd: the DVL calibration in progress, to continue it after a restart.
convergence_time_s = -1.0
format = "navd.calibration-checkpoint.v1"
written_unix_ns = 100000000000

[estimate]
misalignment_rad = [ 0.0123456789012345, -0.00987654321, 0.0314159265358979 ]
scale_factor = -0.0123456789
sigma_misalignment_rad = [ 0.004, 0.0005, 0.00031 ]
sigma_scale_factor = 0.00077

[manoeuvre]
collecting_s = 1100.25
distance_m = 1843.75
elapsed_s = 1234.5
gaps = 2
heading_turned_rad = 13.1
loops = 4.375
max_speed_mps = 2.2
min_speed_mps = 1.1
port_turned_rad = 7.2
starboard_turned_rad = 20.3
straight_legs = 3

# Must stay the last table: a file cut short is detected by its absence.
[end]
complete = true
)");
  const CheckpointLoadResult r = load_checkpoint(path, 105 * kNs, 600.0);
  ASSERT_EQ(r.status, CheckpointLoad::loaded) << r.message;
  const CalibrationCheckpoint want = sample(100 * kNs);
  EXPECT_EQ(r.checkpoint->resume.estimate.misalignment_rad, want.resume.estimate.misalignment_rad);
  EXPECT_EQ(r.checkpoint->resume.manoeuvre.collecting_s, want.resume.manoeuvre.collecting_s);
  EXPECT_TRUE(r.checkpoint->resume.window.empty());
  EXPECT_FALSE(r.checkpoint->history);
}

// The history's own bound (4 h at the default 1 s period) fits the file and is written in a
// fraction of the checkpoint period; the numbers are printed, not asserted (shared machine).
TEST(CalibrationCheckpoint, AFullHistoryFitsAndReadsBack) {
  test_support::TempDir dir("navd-ckpt");
  const std::string path = checkpoint_path(dir.path());
  CalibrationCheckpoint c = sample(100 * kNs);
  c.history = sample_history(4 * 3600);
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(save_checkpoint(path, c), "");
  const auto t1 = std::chrono::steady_clock::now();
  const CheckpointLoadResult r = load_checkpoint(path, 105 * kNs, 600.0);
  const auto t2 = std::chrono::steady_clock::now();
  ASSERT_EQ(r.status, CheckpointLoad::loaded) << r.message;
  EXPECT_EQ(*r.checkpoint->history, *c.history);
  std::cout << "4 h history (" << c.history->samples.size() << " rows): " << std::filesystem::file_size(path)
            << " bytes, saved in " << std::chrono::duration<double, std::milli>(t1 - t0).count() << " ms, loaded in "
            << std::chrono::duration<double, std::milli>(t2 - t1).count() << " ms\n";
}

// A history longer than the file takes (a very short history period): the newest rows, marked
// truncated, and the calibration still resumes.
TEST(CalibrationCheckpoint, AnOverlongHistoryKeepsTheNewestRows) {
  test_support::TempDir dir("navd-ckpt");
  const std::string path = checkpoint_path(dir.path());
  CalibrationCheckpoint c = sample(100 * kNs);
  c.history = sample_history(100'003);
  c.history->truncated = false;
  ASSERT_EQ(save_checkpoint(path, c), "");
  const CheckpointLoadResult r = load_checkpoint(path, 105 * kNs, 600.0);
  ASSERT_EQ(r.status, CheckpointLoad::loaded) << r.message;
  const navd::protocol::History& h = *r.checkpoint->history;
  EXPECT_TRUE(h.truncated);
  ASSERT_EQ(h.samples.size(), 100'000u);
  EXPECT_EQ(h.samples.front(), c.history->samples[3]);
  EXPECT_EQ(h.track.back(), c.history->track.back());
}

TEST(CalibrationCheckpoint, MissingIsNoneNotAnError) {
  test_support::TempDir dir("navd-ckpt");
  const CheckpointLoadResult r = load_checkpoint(checkpoint_path(dir.path()), 0, 600.0);
  EXPECT_EQ(r.status, CheckpointLoad::none);
  EXPECT_FALSE(r.checkpoint);
}

TEST(CalibrationCheckpoint, StaleOrFromTheFutureIsNotResumed) {
  test_support::TempDir dir("navd-ckpt");
  const std::string path = checkpoint_path(dir.path());
  ASSERT_EQ(save_checkpoint(path, sample(1000 * kNs)), "");
  EXPECT_EQ(load_checkpoint(path, 1600 * kNs, 600.0).status, CheckpointLoad::loaded);
  const CheckpointLoadResult old = load_checkpoint(path, 1601 * kNs, 600.0);
  EXPECT_EQ(old.status, CheckpointLoad::stale);
  EXPECT_FALSE(old.checkpoint);
  EXPECT_NE(old.message.find("resume_within_s"), std::string::npos) << old.message;
  EXPECT_EQ(load_checkpoint(path, 1000 * kNs, 0.0).status, CheckpointLoad::loaded);  // age 0 within 0
  EXPECT_EQ(load_checkpoint(path, 500 * kNs, 600.0).status, CheckpointLoad::stale);  // 500 s in the future
}

TEST(CalibrationCheckpoint, CorruptFilesAreRefusedWithTheReason) {
  test_support::TempDir dir("navd-ckpt");
  const std::string path = checkpoint_path(dir.path());
  const std::string good = checkpoint_to_toml(sample(1000 * kNs));
  struct Case {
    std::string text, expect;
  };
  std::string no_end = good.substr(0, good.find("[end]"));
  std::string cut = good.substr(0, good.find("[manoeuvre]") + 20);
  std::string bad_sigma = good;
  bad_sigma.replace(bad_sigma.find("sigma_scale_factor = "), std::string("sigma_scale_factor = 0.00077").size(),
                    "sigma_scale_factor = -1.0");
  std::string other_format = good;
  other_format.replace(other_format.find(kCheckpointFormat), kCheckpointFormat.size(), "navd.calibration-checkpoint.v9");
  CalibrationCheckpoint with_parts = sample(1000 * kNs);
  with_parts.resume.window = {{0.01, 0.0, 0.03, -0.01}};
  with_parts.history = sample_history(2);
  const std::string parts = checkpoint_to_toml(with_parts);
  std::string bad_window = parts;
  bad_window.replace(bad_window.find("[0.01, 0.0, 0.03, -0.01]"), 24, "[0.01, 0.0, nan, -0.01]");
  std::string short_row = parts;
  short_row.replace(short_row.find("[10.0, 0.5, 0.25"), 16, "[10.0, 0.5");
  std::string no_origin = parts;
  no_origin.replace(no_origin.find("origin = "), 9, "origins = ");
  const Case cases[] = {
      {"", "format"},
      {"garbage ] [", "not valid TOML"},
      {no_end, "[end]"},
      {cut, ""},
      {bad_sigma, "sigma must be positive"},
      {other_format, "format"},
      {bad_window, "[window] samples row 0: not a finite number"},
      {short_row, "[history] samples row 0 must be an array of 9 numbers"},
      {no_origin, "[history] origin"},
  };
  for (const Case& c : cases) {
    write_text(path, c.text);
    const CheckpointLoadResult r = load_checkpoint(path, 1001 * kNs, 600.0);
    EXPECT_EQ(r.status, CheckpointLoad::corrupt) << c.text;
    EXPECT_FALSE(r.checkpoint);
    EXPECT_NE(r.message.find(c.expect), std::string::npos) << r.message;
  }
  std::filesystem::remove(path);
  std::filesystem::create_directory(path);
  EXPECT_EQ(load_checkpoint(path, 0, 600.0).status, CheckpointLoad::corrupt);
}

// A writer killed at any instant leaves the previous checkpoint or the new one, complete.
TEST(CalibrationCheckpoint, KillDuringWritesLeavesACompleteFile) {
  test_support::TempDir dir("navd-ckpt");
  const std::string path = checkpoint_path(dir.path());
  for (int round = 0; round < 20; ++round) {
    const pid_t pid = ::fork();
    ASSERT_GE(pid, 0);
    if (pid == 0) {
      for (int i = 1;; ++i)
        if (!save_checkpoint(path, sample(1000 * kNs, i)).empty()) ::_exit(1);
    }
    // Wait until the child has written at least one file this round, then kill it mid-stream.
    // Each save renames a new file into place, so a new inode at the path is a completed write
    // (an mtime can repeat within the kernel's coarse timestamp tick).
    const auto inode = [&]() -> ino_t {
      struct stat st {};
      return ::stat(path.c_str(), &st) == 0 ? st.st_ino : 0;
    };
    const ino_t before = inode();
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
    bool written = false;
    while (!written && std::chrono::steady_clock::now() < deadline) {
      const ino_t now = inode();
      written = now != 0 && now != before;
      if (!written) ::usleep(100);
    }
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    ASSERT_TRUE(written) << "round " << round << ": the writer saved nothing within 60 s";
    const CheckpointLoadResult r = load_checkpoint(path, 1000 * kNs, 600.0);
    ASSERT_EQ(r.status, CheckpointLoad::loaded) << "round " << round << ": " << r.message;
    EXPECT_GE(r.checkpoint->resume.manoeuvre.elapsed_s, 1.0);
  }
}

TEST(CheckpointWriter, WritesTheNewestAndDiscardRemoves) {
  test_support::TempDir dir("navd-ckpt");
  const std::string path = checkpoint_path(dir.path());
  std::string errors;
  {
    CheckpointWriter w(path, [&](const std::string& e) { errors += e; });
    for (int i = 1; i <= 50; ++i) w.offer(sample(1000 * kNs, i));
    w.flush();
    const CheckpointLoadResult r = load_checkpoint(path, 1000 * kNs, 600.0);
    ASSERT_EQ(r.status, CheckpointLoad::loaded) << r.message;
    EXPECT_EQ(r.checkpoint->resume.manoeuvre.elapsed_s, 50.0);  // the newest, whatever was skipped
    EXPECT_GE(w.written(), 1u);
    w.discard();
    w.flush();
    EXPECT_FALSE(std::filesystem::exists(path));
    w.offer(sample(1000 * kNs, 7));  // written before the destructor returns
  }
  EXPECT_EQ(load_checkpoint(path, 1000 * kNs, 600.0).checkpoint->resume.manoeuvre.elapsed_s, 7.0);
  EXPECT_EQ(errors, "");
}

TEST(CheckpointWriter, ReportsAWriteError) {
  test_support::TempDir dir("navd-ckpt");
  write_text(dir / "file", "x");
  std::string errors;
  {
    CheckpointWriter w(dir / "file/sub/calibration-checkpoint.toml", [&](const std::string& e) { errors += e; });
    w.offer(sample(0));
    w.flush();
  }
  EXPECT_NE(errors.find("cannot create"), std::string::npos) << errors;
}

}  // namespace
