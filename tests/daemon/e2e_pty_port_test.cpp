// SPDX-License-Identifier: Apache-2.0
// The emulator's serial port (sim/emulate/pty_port.hpp) behaves like a buffered serial driver:
// a reader that pauses 500 ms loses nothing (bytes wait in the port's queue and follow in
// order), bytes written while nobody has the port open are discarded (counted) instead of
// reaching a later reader as stale data, and a reader gone for good costs a bounded queue.
#include <fcntl.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <thread>

#include "process_util.hpp"
#include "sim/emulate/pty_port.hpp"

namespace {

using sim::emulate::PtyPort;
using namespace std::chrono_literals;

std::string pattern(std::size_t n, std::size_t offset = 0) {
  std::string s(n, '\0');
  for (std::size_t i = 0; i < n; ++i) s[i] = static_cast<char>((i + offset) * 7 % 251);
  return s;
}

std::string read_available(int fd) {
  std::string out;
  char buf[8192];
  for (;;) {
    const ssize_t n = ::read(fd, buf, sizeof buf);
    if (n <= 0) break;
    out.append(buf, static_cast<std::size_t>(n));
  }
  return out;
}

TEST(E2ePtyPort, ReaderPausing500msLosesNothing) {
  navd_test::TempDir dir;
  PtyPort port(dir / "imu");
  const int fd = ::open((dir / "imu").c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(fd, 0);
  port.service();  // sees the reader open
  ASSERT_EQ(port.readers(), 1);
  // 1 s of a 36-byte frame at 1 kHz written during the reader's 500 ms pause: ~9x the kernel's
  // 4 KiB pty queue.
  const std::string sent = pattern(36'000);
  const auto pause_end = std::chrono::steady_clock::now() + 500ms;
  for (std::size_t off = 0; off < sent.size(); off += 36) {
    port.write(std::string_view(sent).substr(off, 36));
    port.service();
  }
  std::this_thread::sleep_until(pause_end);
  std::string got;
  navd_test::wait_until(
      [&] {
        port.service();
        got += read_available(fd);
        return got.size() >= sent.size();
      },
      10s);
  ::close(fd);
  EXPECT_EQ(port.bytes_dropped(), 0u);
  EXPECT_EQ(got.size(), sent.size());
  EXPECT_TRUE(got == sent) << "bytes reordered or corrupted";
}

TEST(E2ePtyPort, NobodyReadingDiscardsAndALaterReaderGetsCurrentBytes) {
  navd_test::TempDir dir;
  PtyPort port(dir / "gnss");
  port.write(pattern(10'000));
  port.service();
  EXPECT_EQ(port.bytes_discarded_unread(), 10'000u);
  EXPECT_EQ(port.bytes_queued(), 0u);
  const int fd = ::open((dir / "gnss").c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(fd, 0);
  port.service();
  const std::string fresh = pattern(100, 3);
  port.write(fresh);
  std::string got;
  navd_test::wait_until(
      [&] {
        port.service();
        got += read_available(fd);
        return got.size() >= fresh.size();
      },
      5s);
  EXPECT_EQ(got, fresh);
  ::close(fd);
  port.service();
  EXPECT_EQ(port.readers(), 0);
}

TEST(E2ePtyPort, AReaderThatNeverReadsCostsABoundedQueue) {
  navd_test::TempDir dir;
  PtyPort port(dir / "depth");
  const int fd = ::open((dir / "depth").c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK);
  ASSERT_GE(fd, 0);
  port.service();
  const std::string chunk = pattern(64 * 1024);
  for (int i = 0; i < 80; ++i) port.write(chunk);  // 5 MiB, more than the queue holds
  EXPECT_LE(port.bytes_queued(), PtyPort::kQueueBytes);
  EXPECT_GT(port.bytes_dropped(), 0u);
  EXPECT_EQ(port.bytes_sent() + port.bytes_queued() + port.bytes_dropped(), 80u * chunk.size());
  ::close(fd);
}

}  // namespace
