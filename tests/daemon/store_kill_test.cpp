// SPDX-License-Identifier: Apache-2.0
// kill -9 at any instant of a save leaves the old or the new calibration, never a broken file:
// a helper (store_writer_main.cpp) saves versions 1, 2, 3, ... as fast as it can and is killed
// with SIGKILL at random instants (0-20 ms) after its first save of the run; after every kill
// the file must load and be one complete version, newer than the last one seen.
#include <gtest/gtest.h>
#include <signal.h>
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <random>
#include <thread>

#include "daemon/record/calibration_store.hpp"
#include "tests/daemon/record_test_util.hpp"

namespace navd::record {
namespace {

/// Starts the writer and waits (up to 60 s) until it has saved once in this run.
pid_t start_writer(const std::string& file) {
  int fds[2];
  if (::pipe(fds) != 0) return -1;
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::dup2(fds[1], STDOUT_FILENO);
    ::close(fds[0]);
    ::close(fds[1]);
    ::execl(NAVD_STORE_WRITER, NAVD_STORE_WRITER, file.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(fds[1]);
  pollfd p{fds[0], POLLIN, 0};
  char line[16] = {};
  const bool saved = ::poll(&p, 1, 60'000) == 1 && ::read(fds[0], line, sizeof line - 1) > 0;
  ::close(fds[0]);
  EXPECT_TRUE(saved) << "writer did not report its first save";
  EXPECT_STREQ(line, "saved\n");
  return pid;
}

/// Checks one loaded file is a complete version; returns its N.
long check_version(const StoredCalibration& s) {
  const long n = std::lround(s.current.calibration.scale_factor * 1e6);
  EXPECT_EQ(s.current.navd_version, "writer-" + std::to_string(n));
  EXPECT_EQ(s.current.accepted_utc_ns, std::int64_t{1714564800} * 1'000'000'000 + n);
  EXPECT_EQ(s.history.size(), static_cast<std::size_t>(std::min<long>(n, 100)));
  for (std::size_t i = 0; i < s.history.size(); ++i)
    EXPECT_EQ(s.history[i].navd_version, "writer-" + std::to_string(n - static_cast<long>(s.history.size() - 1 - i)));
  return n;
}

TEST(StoreKill, KillNineNeverLeavesABrokenFile) {
  test::TempDir dir;
  const std::string file = CalibrationStore::path_in(dir.str());
  // First run: from then on the file must always load.
  pid_t pid = start_writer(file);
  ASSERT_GT(pid, 0);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ASSERT_TRUE(std::filesystem::exists(file)) << "writer never saved";

  std::mt19937 rng(20240501);
  std::uniform_int_distribution<int> delay_us(0, 20'000);
  long last = 0;
  for (int round = 0; round < 50; ++round) {
    pid = start_writer(file);
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::microseconds(delay_us(rng)));
    ::kill(pid, SIGKILL);
    ASSERT_EQ(::waitpid(pid, &status, 0), pid);
    // Exit codes 2/3 mean the writer found a save error or a broken file: fail loudly.
    ASSERT_TRUE(WIFSIGNALED(status)) << "writer exited with " << WEXITSTATUS(status);
    const LoadResult r = load_calibration(file);
    ASSERT_TRUE(r.stored.has_value()) << "round " << round << ": " << r.message;
    const long n = check_version(*r.stored);
    // Each run saved at least once before the kill: the version moved on.
    ASSERT_GT(n, last) << "round " << round << ": not a newer version";
    last = n;
  }
  EXPECT_GT(last, 50);

  // Temp files a kill left behind are ignored by load and removed by the next save.
  const LoadResult r = load_calibration(file);
  ASSERT_TRUE(r.stored);
  ASSERT_TRUE(save_calibration(file, *r.stored).ok);
  for (const auto& e : std::filesystem::directory_iterator(dir.path()))
    EXPECT_EQ(e.path().filename(), "calibration.toml") << "left over: " << e.path();
}

}  // namespace
}  // namespace navd::record
