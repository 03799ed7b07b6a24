// SPDX-License-Identifier: Apache-2.0
// Test double for PulseSource: edges injected through a pipe, so the fd
// really becomes readable and the Asio path is the same as with hardware.
#pragma once
#include "drivers/pps/pulse_source.hpp"

namespace drivers {

class TestPulseSource final : public PulseSource {
 public:
  explicit TestPulseSource(PulseClock clock = PulseClock::monotonic);
  ~TestPulseSource() override;
  TestPulseSource(const TestPulseSource&) = delete;
  TestPulseSource& operator=(const TestPulseSource&) = delete;

  /// Queues one edge (any thread). Returns false if the pipe is full.
  bool inject(std::int64_t time_ns, std::uint64_t sequence);
  /// Makes the next read() fail with `e` (error-path tests).
  void fail_next_read(int e) { fail_errno_ = e; }

  int fd() const override { return rd_; }
  std::optional<PulseEdge> read(std::error_code& ec) override;
  std::string_view name() const override { return "test-pps"; }
  PulseClock clock() const override { return clock_; }

 private:
  int rd_ = -1;
  int wr_ = -1;
  PulseClock clock_;
  int fail_errno_ = 0;
};

}  // namespace drivers
