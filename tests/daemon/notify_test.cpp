// SPDX-License-Identifier: Apache-2.0
// sd_notify without systemd: a Unix datagram socket in a private temp dir plays the service
// manager (NOTIFY_SOCKET points at it) and the test reads what navd would have told systemd.
#include <gtest/gtest.h>

#include <poll.h>
#include <sys/socket.h>
#include <sys/un.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

#include "daemon/notify/notifier.hpp"

namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

class FakeServiceManager {
 public:
  FakeServiceManager() {
    char tmpl[] = "/tmp/navd-notify-XXXXXX";
    if (!mkdtemp(tmpl)) throw std::runtime_error("mkdtemp failed");
    dir_ = tmpl;
    path_ = (dir_ / "notify.sock").string();
    fd_ = socket(AF_UNIX, SOCK_DGRAM | SOCK_CLOEXEC, 0);
    sockaddr_un addr{};
    addr.sun_family = AF_UNIX;
    path_.copy(addr.sun_path, sizeof(addr.sun_path) - 1);
    if (fd_ < 0 || bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof(addr)) != 0)
      throw std::runtime_error("bind failed");
    setenv("NOTIFY_SOCKET", path_.c_str(), 1);
  }
  ~FakeServiceManager() {
    unsetenv("NOTIFY_SOCKET");
    close(fd_);
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }

  /// The next datagram, or nullopt if none arrives. The 10 s bound only keeps a broken
  /// sender from hanging the test; sd_notify sends before returning, so it is never waited out.
  std::optional<std::string> receive() {
    pollfd p{fd_, POLLIN, 0};
    if (poll(&p, 1, 10'000) != 1) return std::nullopt;
    char buf[4096];
    const ssize_t n = recv(fd_, buf, sizeof(buf), 0);
    if (n < 0) return std::nullopt;
    return std::string(buf, static_cast<std::size_t>(n));
  }
  /// True if a datagram is already waiting (sd_notify is synchronous, so none means none sent).
  bool pending() {
    pollfd p{fd_, POLLIN, 0};
    return poll(&p, 1, 0) == 1;
  }

 private:
  fs::path dir_;
  std::string path_;
  int fd_ = -1;
};

TEST(Notify, SendsReadyStatusWatchdogStoppingToNotifySocket) {
  FakeServiceManager manager;
  EXPECT_TRUE(navd::notify::ready());
  EXPECT_EQ(manager.receive(), "READY=1");
  EXPECT_TRUE(navd::notify::status("aligning (moored)"));
  EXPECT_EQ(manager.receive(), "STATUS=aligning (moored)");
  EXPECT_TRUE(navd::notify::watchdog());
  EXPECT_EQ(manager.receive(), "WATCHDOG=1");
  EXPECT_TRUE(navd::notify::stopping());
  EXPECT_EQ(manager.receive(), "STOPPING=1");
  EXPECT_FALSE(manager.pending());
}

TEST(Notify, ReloadingCarriesMonotonicTimestamp) {
  FakeServiceManager manager;
  EXPECT_TRUE(navd::notify::reloading());
  const auto msg = manager.receive();
  ASSERT_TRUE(msg);
  EXPECT_EQ(msg->rfind("RELOADING=1\nMONOTONIC_USEC=", 0), 0u) << *msg;
  const std::string usec = msg->substr(msg->find('=', 12) + 1);
  ASSERT_FALSE(usec.empty());
  EXPECT_EQ(usec.find_first_not_of("0123456789"), std::string::npos) << usec;
}

TEST(Notify, StatusIsOneLineEvenWithNewlines) {
  FakeServiceManager manager;
  // A newline would start a new assignment: "READY=1" smuggled in a status must stay text.
  EXPECT_TRUE(navd::notify::status("navigating\nREADY=1\tok"));
  EXPECT_EQ(manager.receive(), "STATUS=navigating READY=1 ok");
}

TEST(Notify, NoOpWithoutNotifySocket) {
  unsetenv("NOTIFY_SOCKET");
  EXPECT_FALSE(navd::notify::ready());
  EXPECT_FALSE(navd::notify::status("x"));
  EXPECT_FALSE(navd::notify::watchdog());
  EXPECT_FALSE(navd::notify::stopping());
  EXPECT_FALSE(navd::notify::reloading());
}

TEST(Notify, WatchdogIntervalFromEnvironment) {
  unsetenv("WATCHDOG_PID");
  unsetenv("WATCHDOG_USEC");
  EXPECT_FALSE(navd::notify::watchdog_interval());
  EXPECT_FALSE(navd::notify::watchdog_ping_period());

  setenv("WATCHDOG_USEC", "5000000", 1);  // WatchdogSec=5
  setenv("WATCHDOG_PID", std::to_string(getpid()).c_str(), 1);
  EXPECT_EQ(navd::notify::watchdog_interval(), std::chrono::microseconds(5'000'000));
  EXPECT_EQ(navd::notify::watchdog_ping_period(), std::chrono::microseconds(2'500'000));

  // Meant for another process (e.g. inherited by a child): not ours to ping.
  setenv("WATCHDOG_PID", std::to_string(getpid() + 1).c_str(), 1);
  EXPECT_FALSE(navd::notify::watchdog_interval());

  setenv("WATCHDOG_PID", std::to_string(getpid()).c_str(), 1);
  setenv("WATCHDOG_USEC", "five seconds", 1);
  EXPECT_FALSE(navd::notify::watchdog_interval());
  setenv("WATCHDOG_USEC", "0", 1);
  EXPECT_FALSE(navd::notify::watchdog_interval());
  unsetenv("WATCHDOG_PID");
  unsetenv("WATCHDOG_USEC");
}

}  // namespace
