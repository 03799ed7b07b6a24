// SPDX-License-Identifier: Apache-2.0
// PPS sources: the Asio reader with the pipe test double (dedup by sequence,
// explicit clock, error recovery, fd ownership), and the error handling of the
// libgpiod and kernel-PPS paths (no GPIO or PPS hardware on our machines).
#include <gtest/gtest.h>

#include <fcntl.h>

#include <boost/asio/io_context.hpp>
#include <chrono>
#include <thread>

#include "drivers/pps/gpiod_pulse_source.hpp"
#include "drivers/pps/kernel_pps_source.hpp"
#include "drivers/pps/pulse_reader.hpp"
#include "drivers/pps/test_pulse_source.hpp"
#include "io_test_util.hpp"

using namespace drivers;
using namespace std::chrono_literals;

namespace {

using io_test::run_until;

bool fd_is_open(int fd) { return fcntl(fd, F_GETFD) != -1; }

}  // namespace

TEST(PulseReader, DeliversNewEdgesAndDropsDuplicates) {
  boost::asio::io_context io;
  auto src = std::make_unique<TestPulseSource>(PulseClock::realtime);
  TestPulseSource* raw = src.get();
  std::vector<PulseEdge> got;
  auto reader = std::make_shared<PulseReader>(io, std::move(src), [&](const PulseEdge& e) { got.push_back(e); });
  reader->start();
  for (std::uint64_t s : {1, 2, 2, 3, 1, 4}) raw->inject(static_cast<std::int64_t>(s) * 1'000'000'000, s);
  ASSERT_TRUE(run_until(io, [&] { return got.size() >= 4; }, 30s));
  io.run_for(20ms);
  ASSERT_EQ(got.size(), 4u);
  for (std::size_t i = 0; i < got.size(); ++i) {
    EXPECT_EQ(got[i].sequence, i + 1);
    EXPECT_EQ(got[i].time_ns, static_cast<std::int64_t>(i + 1) * 1'000'000'000);
    EXPECT_EQ(got[i].clock, PulseClock::realtime);  // the clock travels with every edge
  }
  EXPECT_EQ(reader->stats().duplicates, 2u);
  EXPECT_EQ(reader->clock(), PulseClock::realtime);
  reader->stop();
}

TEST(PulseReader, EdgesFromAnotherThreadArrive) {
  boost::asio::io_context io;
  auto src = std::make_unique<TestPulseSource>();
  TestPulseSource* raw = src.get();
  std::vector<PulseEdge> got;
  auto reader = std::make_shared<PulseReader>(io, std::move(src), [&](const PulseEdge& e) { got.push_back(e); });
  reader->start();
  std::thread pulser([&] {
    for (std::uint64_t s = 1; s <= 10; ++s) {
      raw->inject(static_cast<std::int64_t>(s), s);
      std::this_thread::sleep_for(2ms);
    }
  });
  const bool ok = run_until(io, [&] { return got.size() >= 10; }, 30s);
  pulser.join();
  reader->stop();
  EXPECT_TRUE(ok);
  EXPECT_EQ(got.back().clock, PulseClock::monotonic);
}

TEST(PulseReader, RecoversAfterReadErrorAndLogs) {
  boost::asio::io_context io;
  auto src = std::make_unique<TestPulseSource>();
  TestPulseSource* raw = src.get();
  std::vector<PulseEdge> got;
  std::vector<std::string> logs;
  auto reader = std::make_shared<PulseReader>(
      io, std::move(src), [&](const PulseEdge& e) { got.push_back(e); },
      [&](std::string_view m) { logs.emplace_back(m); }, 10ms);
  reader->start();
  raw->fail_next_read(EIO);
  raw->inject(1, 1);
  ASSERT_TRUE(run_until(io, [&] { return reader->stats().errors >= 1; }, 30s));
  raw->inject(2, 2);
  ASSERT_TRUE(run_until(io, [&] { return got.size() >= 2; }, 30s));
  ASSERT_FALSE(logs.empty());
  EXPECT_NE(logs.front().find("read"), std::string::npos);
  reader->stop();
}

TEST(PulseReader, StopReleasesButDoesNotCloseTheSourcesFd) {
  boost::asio::io_context io;
  auto src = std::make_unique<TestPulseSource>();
  const int fd = src->fd();
  auto reader = std::make_shared<PulseReader>(io, std::move(src), [](const PulseEdge&) {});
  reader->start();
  io.run_for(5ms);
  reader->stop();
  io.restart();
  io.run_for(5ms);
  EXPECT_TRUE(fd_is_open(fd));  // still owned by the source (libgpiod needs this)
  reader.reset();
  io.restart();
  io.run_for(5ms);
  EXPECT_FALSE(fd_is_open(fd));  // closed once, by the source's destructor
}

TEST(GpiodPulseSource, MissingChipByNameIsAClearError) {
  const auto r = open_gpiod_pulse_source({"gpiochip99", 4, "navd-test", PulseClock::monotonic});
  EXPECT_EQ(r.source, nullptr);
  EXPECT_NE(r.error.find("gpiochip99"), std::string::npos) << r.error;
  EXPECT_NE(r.error.find("No such file"), std::string::npos) << r.error;
}

TEST(GpiodPulseSource, MissingChipByPathIsAClearError) {
  const auto r = open_gpiod_pulse_source({"/dev/gpiochip99", 0, "navd-test", PulseClock::monotonic});
  EXPECT_EQ(r.source, nullptr);
  EXPECT_NE(r.error.find("/dev/gpiochip99"), std::string::npos) << r.error;
}

TEST(GpiodPulseSource, NonGpioDeviceIsRefused) {
  const auto r = open_gpiod_pulse_source({"/dev/null", 0, "navd-test", PulseClock::monotonic});
  EXPECT_EQ(r.source, nullptr);
  EXPECT_FALSE(r.error.empty());
}

TEST(KernelPpsSource, MissingDeviceIsAClearError) {
  const auto r = open_kernel_pps_source({"/dev/pps99", 20ms});
  EXPECT_EQ(r.source, nullptr);
  EXPECT_NE(r.error.find("/dev/pps99"), std::string::npos) << r.error;
}

TEST(KernelPpsSource, NonPpsDeviceIsRefused) {
  const auto r = open_kernel_pps_source({"/dev/null", 20ms});
  EXPECT_EQ(r.source, nullptr);
  EXPECT_NE(r.error.find("not a PPS device"), std::string::npos) << r.error;
}
