// SPDX-License-Identifier: Apache-2.0
// [realtime] on the real NavThread: as root, SCHED_FIFO at the configured priority (read back
// from the thread) and mlockall (VmLck in /proc/self/status); without the privilege, or with a
// priority the kernel refuses, a warning and normal scheduling, and navigation runs on.
// The privileged cases run in a forked child that drops its privilege or locks its memory, so
// the test process itself is left as it was.
#include <grp.h>
#include <pthread.h>
#include <sched.h>
#include <sys/mman.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "daemon/core/memory_lock.hpp"
#include "daemon/core/nav_thread.hpp"

#include "tests/daemon/process_util.hpp"

namespace {

using namespace std::chrono_literals;

using navd_test::wait_until;

struct Observed {
  int policy = -1;
  int priority = -1;
  std::vector<std::string> warnings;
};

/// Starts a NavThread with `priority`, waits until it runs its loop (its real-time setup is
/// done by then) and reads its scheduling back.
Observed run_nav_thread(int priority) {
  navd::DaemonConfig cfg;
  cfg.realtime.priority = priority;
  Observed o;
  navd::NavThread t(cfg, nav::DvlCalibration{}, [&o](const std::string& w) { o.warnings.push_back(w); });
  t.start();
  if (wait_until([&] { return t.heartbeat() > 0; })) {
    sched_param sp{};
    if (pthread_getschedparam(t.native_handle(), &o.policy, &sp) == 0) o.priority = sp.sched_priority;
  }
  t.stop();
  return o;
}

/// Runs `body` in a forked child; the child's exit code is its result (0 = passed), its stderr
/// says why otherwise.
int in_child(const std::function<int()>& body) {
  const pid_t pid = fork();
  if (pid == 0) _exit(body());
  int status = 0;
  if (pid < 0 || waitpid(pid, &status, 0) != pid) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

/// Gives up root the way the shipped unit does not have it: no real-time budget, nobody's uid.
bool drop_privilege() {
  const rlimit none{0, 0};
  return setrlimit(RLIMIT_RTPRIO, &none) == 0 && setrlimit(RLIMIT_MEMLOCK, &none) == 0 && setgroups(0, nullptr) == 0 &&
         setgid(65534) == 0 && setuid(65534) == 0;
}

TEST(NavThreadRealtime, AsRootRunsSchedFifoAtTheConfiguredPriority) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root (CI runs as root)";
  const Observed o = run_nav_thread(37);
  EXPECT_EQ(o.policy, SCHED_FIFO);
  EXPECT_EQ(o.priority, 37);
  EXPECT_TRUE(o.warnings.empty()) << o.warnings.front();
}

TEST(NavThreadRealtime, PriorityTheKernelRefusesWarnsAndRunsNormally) {
  const int too_high = sched_get_priority_max(SCHED_FIFO) + 1;
  const Observed o = run_nav_thread(too_high);
  EXPECT_EQ(o.policy, SCHED_OTHER);
  ASSERT_EQ(o.warnings.size(), 1u);
  EXPECT_NE(o.warnings[0].find("not permitted"), std::string::npos) << o.warnings[0];
  EXPECT_NE(o.warnings[0].find("normal scheduling"), std::string::npos) << o.warnings[0];
}

TEST(NavThreadRealtime, WithoutPrivilegeWarnsAndRunsNormally) {
  const int rc = in_child([] {
    if (geteuid() == 0 && !drop_privilege()) return 10;
    const Observed o = run_nav_thread(20);
    if (o.policy != SCHED_OTHER) return 11;
    if (o.warnings.size() != 1 || o.warnings[0].find("not permitted") == std::string::npos) return 12;
    return 0;
  });
  EXPECT_EQ(rc, 0) << "10: could not drop privilege, 11: not normal scheduling, 12: no warning";
}

TEST(MemoryLock, AsRootLocksEverythingVmLckShowsIt) {
  if (geteuid() != 0) GTEST_SKIP() << "needs root (CI runs as root)";
  const int rc = in_child([] {
    const auto before = navd::locked_memory_bytes();
    if (!before) return 10;
    if (*before != 0) return 11;
    if (!navd::lock_memory().empty()) return 12;
    // MCL_FUTURE: what is mapped afterwards is locked too.
    std::vector<char> later(8u << 20, 1);
    const auto after = navd::locked_memory_bytes();
    if (!after || *after < later.size()) return 13;
    return 0;
  });
  EXPECT_EQ(rc, 0) << "10: no VmLck, 11: locked already, 12: mlockall refused, 13: VmLck too small";
}

TEST(MemoryLock, WithoutPrivilegeWarnsAndNothingIsLocked) {
  const int rc = in_child([] {
    if (geteuid() == 0 && !drop_privilege()) return 10;
    const std::string w = navd::lock_memory();
    if (w.find("mlockall not permitted") == std::string::npos) return 11;
    const auto locked = navd::locked_memory_bytes();
    if (!locked || *locked != 0) return 12;
    return 0;
  });
  EXPECT_EQ(rc, 0) << "10: could not drop privilege, 11: no warning, 12: memory locked";
}

}  // namespace
