// SPDX-License-Identifier: Apache-2.0
// The calibration checkpoint file: round trip, atomic replacement, corrupt and stale files, and
// the writer thread.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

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
  other_format.replace(other_format.find("v1"), 2, "v9");
  const Case cases[] = {
      {"", "format"},
      {"garbage ] [", "not valid TOML"},
      {no_end, "[end]"},
      {cut, ""},
      {bad_sigma, "sigma must be positive"},
      {other_format, "format"},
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
    const auto before = std::filesystem::exists(path) ? std::filesystem::last_write_time(path)
                                                      : std::filesystem::file_time_type::min();
    for (int i = 0; i < 100000; ++i) {
      std::error_code ec;
      if (std::filesystem::exists(path, ec) && std::filesystem::last_write_time(path, ec) != before) break;
      ::usleep(100);
    }
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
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
