// SPDX-License-Identifier: Apache-2.0
// The watchdog on the real navigation thread: navd's NavWatchdog samples a running NavThread's
// heartbeat and sends WATCHDOG=1 to a fake NOTIFY_SOCKET (a datagram socket in a private
// directory, as systemd's). The thread is then held (a signal to it alone, see
// nav_thread_stall.hpp): the pings stop, and they resume when it is let go.
#include <gtest/gtest.h>

#include <stdlib.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstring>
#include <functional>
#include <string>
#include <thread>

#include <boost/asio/io_context.hpp>
#include <boost/asio/post.hpp>

#include "daemon/core/nav_thread.hpp"
#include "daemon/notify/nav_watchdog.hpp"
#include "tests/common/temp_dir.hpp"
#include "tests/daemon/nav_thread_stall.hpp"

#include "tests/daemon/process_util.hpp"

namespace {

using namespace std::chrono_literals;

using navd_test::wait_until;

/// What systemd would receive: a datagram socket at NOTIFY_SOCKET, counting WATCHDOG=1.
class FakeNotifySocket {
 public:
  explicit FakeNotifySocket(const std::string& path) {
    fd_ = ::socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC | SOCK_NONBLOCK, 0);
    sockaddr_un a{};
    a.sun_family = AF_UNIX;
    std::strncpy(a.sun_path, path.c_str(), sizeof a.sun_path - 1);
    if (fd_ >= 0 && ::bind(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) != 0) {
      ::close(fd_);
      fd_ = -1;
    }
  }
  ~FakeNotifySocket() {
    if (fd_ >= 0) ::close(fd_);
  }
  bool ok() const { return fd_ >= 0; }
  /// Reads what has arrived; the number of WATCHDOG=1 pings so far.
  std::uint64_t pings() {
    char buf[4096];
    for (;;) {
      const ssize_t n = ::recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) break;
      if (std::string(buf, static_cast<std::size_t>(n)).find("WATCHDOG=1") != std::string::npos) ++pings_;
    }
    return pings_;
  }

 private:
  int fd_ = -1;
  std::uint64_t pings_ = 0;
};

TEST(NavWatchdog, PingsStopWhileTheNavigationThreadIsStalledAndResumeAfter) {
  test_support::TempDir dir("nav_watchdog_test");
  ASSERT_FALSE(dir.path().empty());
  const std::string sock = dir.path() + "/notify";
  FakeNotifySocket systemd(sock);
  ASSERT_TRUE(systemd.ok()) << std::strerror(errno);
  // WatchdogSec=0.4 s: a ping every 0.2 s, while the idle navigation thread turns every 50 ms.
  ::setenv("NOTIFY_SOCKET", sock.c_str(), 1);
  ::setenv("WATCHDOG_USEC", "400000", 1);
  ::setenv("WATCHDOG_PID", std::to_string(::getpid()).c_str(), 1);

  navd::DaemonConfig cfg;
  nav_thread_stall::Staller::prepare(cfg);
  nav_thread_stall::Staller staller;
  navd::NavThread nav(cfg, nav::DvlCalibration{}, staller.warn());
  nav.start();
  ASSERT_TRUE(wait_until([&] { return staller.known(); }));

  boost::asio::io_context io;
  std::atomic<int> stalls{0};
  navd::notify::NavWatchdog watchdog(io, [&] { return nav.heartbeat(); }, [&] { ++stalls; });
  ASSERT_TRUE(watchdog.start()) << "WATCHDOG_USEC not taken";
  std::thread io_thread([&] { io.run(); });

  // Alive: pings arrive.
  EXPECT_TRUE(wait_until([&] { return systemd.pings() >= 3; })) << systemd.pings();

  // Stalled: at most the one ping of a tick that saw the last turns before the stall, then none
  // for five ticks in a row; the stall is reported once.
  const int stalls_before = stalls.load();
  ASSERT_TRUE(staller.stall());
  const std::uint64_t at_stall = systemd.pings();
  ASSERT_TRUE(wait_until([&] { return watchdog.stalled_ticks() >= 5; })) << watchdog.stalled_ticks();
  EXPECT_LE(systemd.pings(), at_stall + 1) << "WATCHDOG=1 sent while the navigation thread was stalled";
  EXPECT_EQ(stalls.load() - stalls_before, 1);

  // Let go: the pings resume.
  ASSERT_TRUE(staller.release());
  const std::uint64_t at_release = systemd.pings();
  EXPECT_TRUE(wait_until([&] { return systemd.pings() >= at_release + 3; })) << systemd.pings();
  EXPECT_TRUE(wait_until([&] { return watchdog.stalled_ticks() == 0; }));

  boost::asio::post(io, [&] { watchdog.stop(); });
  io_thread.join();
  nav.stop();
  ::unsetenv("NOTIFY_SOCKET");
  ::unsetenv("WATCHDOG_USEC");
  ::unsetenv("WATCHDOG_PID");
}

}  // namespace
