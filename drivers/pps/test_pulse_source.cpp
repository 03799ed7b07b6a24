// SPDX-License-Identifier: Apache-2.0
#include "drivers/pps/test_pulse_source.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>

namespace drivers {
namespace {
struct Wire {
  std::int64_t time_ns;
  std::uint64_t sequence;
};
}  // namespace

TestPulseSource::TestPulseSource(PulseClock clock) : clock_(clock) {
  int p[2];
  if (::pipe2(p, O_NONBLOCK | O_CLOEXEC) == 0) {
    rd_ = p[0];
    wr_ = p[1];
  }
}

TestPulseSource::~TestPulseSource() {
  if (rd_ >= 0) ::close(rd_);
  if (wr_ >= 0) ::close(wr_);
}

bool TestPulseSource::inject(std::int64_t time_ns, std::uint64_t sequence) {
  const Wire w{time_ns, sequence};
  return ::write(wr_, &w, sizeof w) == static_cast<ssize_t>(sizeof w);  // atomic: < PIPE_BUF
}

std::optional<PulseEdge> TestPulseSource::read(std::error_code& ec) {
  ec.clear();
  if (fail_errno_) {
    ec.assign(fail_errno_, std::generic_category());
    fail_errno_ = 0;
    return std::nullopt;
  }
  Wire w{};
  const ssize_t n = ::read(rd_, &w, sizeof w);
  if (n == static_cast<ssize_t>(sizeof w)) return PulseEdge{w.time_ns, clock_, w.sequence};
  if (n < 0 && errno != EAGAIN) ec.assign(errno, std::generic_category());
  return std::nullopt;
}

}  // namespace drivers
