// SPDX-License-Identifier: Apache-2.0
// The logger: level filter, formats, rate-limited repeats (fake clocks), the drivers' LogFn
// adapter, and the global stderr logger.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "daemon/log/log.hpp"

namespace {

using namespace navd::log;
using namespace std::chrono_literals;

struct Capture {
  std::vector<std::string> lines;
  std::chrono::steady_clock::time_point now{};
  Logger make(Level level, LineFormat format) {
    return Logger(
        level, format, [this](std::string_view s) { lines.emplace_back(s); }, [this] { return now; },
        [] { return std::chrono::system_clock::time_point{std::chrono::milliseconds(1'714'566'896'789)}; });
  }
};

TEST(Logger, FiltersByLevel) {
  Capture c;
  Logger log = c.make(Level::warning, LineFormat::journal);
  log.write(Level::debug, "d");
  log.write(Level::info, "i");
  log.write(Level::warning, "w");
  log.write(Level::error, "e");
  EXPECT_EQ(c.lines, (std::vector<std::string>{"<4>w\n", "<3>e\n"}));
  log.set_level(Level::debug);
  log.write(Level::debug, "d");
  EXPECT_EQ(c.lines.back(), "<7>d\n");
  EXPECT_TRUE(log.enabled(Level::debug));
}

TEST(Logger, TerminalFormatUsesWallClock) {
  Capture c;
  Logger log = c.make(Level::info, LineFormat::terminal);
  log.write(Level::info, "navigating");
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_EQ(c.lines[0], "2024-05-01T12:34:56.789Z I navigating\n");
}

TEST(Logger, LimitedRepeatsReportSuppressedCount) {
  Capture c;
  Logger log = c.make(Level::info, LineFormat::journal);
  for (int i = 0; i < 10; ++i) {
    log.write_limited(Level::warning, "imu-queue", 5s, "IMU queue full: " + std::to_string(i) + " dropped");
    c.now += 1s;  // 10 calls over 10 s with a 5 s interval: emitted at t = 0 and t = 5 s
  }
  ASSERT_EQ(c.lines.size(), 2u);
  EXPECT_EQ(c.lines[0], "<4>IMU queue full: 0 dropped\n");
  EXPECT_EQ(c.lines[1], "<4>IMU queue full: 5 dropped (4 repeats suppressed)\n");
  EXPECT_EQ(log.suppressed_total(), 8u);  // t = 1..4 and t = 6..9
}

TEST(Logger, LimitedBelowLevelIsNotCounted) {
  Capture c;
  Logger log = c.make(Level::error, LineFormat::journal);
  log.write_limited(Level::warning, "k", 5s, "w");
  log.write_limited(Level::warning, "k", 5s, "w");
  EXPECT_TRUE(c.lines.empty());
  EXPECT_EQ(log.suppressed_total(), 0u);
}

TEST(Logger, ThrowingSinkDoesNotEscape) {
  Logger log(Level::info, LineFormat::journal, [](std::string_view) { throw std::runtime_error("disk full"); });
  EXPECT_NO_THROW(log.write(Level::error, "x"));
  EXPECT_NO_THROW(log.write_limited(Level::error, "k", 1s, "x"));
}

TEST(Logger, SourceLoggerIsADriversLogFn) {
  Capture c;
  Logger log = c.make(Level::info, LineFormat::journal);
  const drivers::LogFn fn = source_logger(log, "dvl");
  fn("connect 192.168.194.95:16171 failed: Connection refused");
  const drivers::LogFn dbg = source_logger(log, "imu", Level::debug);
  dbg("hidden at info");
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_EQ(c.lines[0], "<4>dvl: connect 192.168.194.95:16171 failed: Connection refused\n");
}

TEST(Logger, ConcurrentWritersLoseNoLine) {
  std::mutex m;
  std::vector<std::string> lines;
  Logger log(Level::info, LineFormat::journal, [&](std::string_view s) {
    const std::lock_guard lock(m);
    lines.emplace_back(s);
  });
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t) {
    threads.emplace_back([&log, t] {
      for (int i = 0; i < 200; ++i) {
        log.write(Level::info, "t" + std::to_string(t));
        log.write_limited(Level::warning, "shared", std::chrono::hours(1), "limited");
      }
    });
  }
  for (auto& th : threads) th.join();
  // 800 plain lines plus exactly one limited line: the hour-long interval admits one.
  EXPECT_EQ(lines.size(), 801u);
  EXPECT_EQ(log.suppressed_total(), 799u);
}

// Redirects fd 2 to a private temp file for the lifetime of the object.
class StderrToFile {
 public:
  StderrToFile() {
    char tmpl[] = "/tmp/navd-log-XXXXXX";
    fd_ = mkstemp(tmpl);
    path_ = tmpl;
    saved_ = dup(2);
    dup2(fd_, 2);
  }
  ~StderrToFile() {
    restore();
    close(fd_);
    unlink(path_.c_str());
  }
  void restore() {
    if (saved_ >= 0) {
      dup2(saved_, 2);
      close(saved_);
      saved_ = -1;
    }
  }
  std::string contents() const {
    std::ifstream in(path_);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  std::string dev_ino() const {
    struct stat st {};
    fstat(fd_, &st);
    return std::to_string(st.st_dev) + ":" + std::to_string(st.st_ino);
  }

 private:
  std::string path_;
  int fd_ = -1;
  int saved_ = -1;
};

TEST(GlobalLog, ForcedJournalPrefixOnStderr) {
  unsetenv("JOURNAL_STREAM");
  StderrToFile err;
  init(Level::info, true);
  info("aligned in {:.1f} s", 92.04);
  warn("GNSS lost");
  error("cannot open {}", "/dev/ttyUSB0");
  debug("hidden");
  warn_limited("k", 1h, "once");
  warn_limited("k", 1h, "twice");
  source_logger("pps")("no edge for 3 s");
  err.restore();
  EXPECT_EQ(err.contents(),
            "<6>aligned in 92.0 s\n<4>GNSS lost\n<3>cannot open /dev/ttyUSB0\n<4>once\n<4>pps: no edge for 3 s\n");
}

TEST(GlobalLog, JournalStreamNamingStderrSelectsPrefixes) {
  StderrToFile err;
  setenv("JOURNAL_STREAM", err.dev_ino().c_str(), 1);
  init(Level::debug, false);
  EXPECT_EQ(logger().format(), LineFormat::journal);
  debug("dbg");
  // Inherited from a parent whose stderr was the journal, but ours is not: terminal format.
  setenv("JOURNAL_STREAM", "1:1", 1);
  init(Level::debug, false);
  EXPECT_EQ(logger().format(), LineFormat::terminal);
  unsetenv("JOURNAL_STREAM");
  init(Level::debug, false);
  EXPECT_EQ(logger().format(), LineFormat::terminal);
  info("term");
  err.restore();
  const std::string out = err.contents();
  EXPECT_EQ(out.substr(0, 9), "<7>dbg\n20") << out;
  ASSERT_GE(out.size(), 9u);
  EXPECT_EQ(out.substr(out.size() - 9), "Z I term\n") << out;
}

}  // namespace
