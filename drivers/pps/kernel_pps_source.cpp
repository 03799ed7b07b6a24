// SPDX-License-Identifier: Apache-2.0
#include "drivers/pps/kernel_pps_source.hpp"

#include <fcntl.h>
#include <linux/pps.h>
#include <sys/ioctl.h>
#include <sys/timerfd.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "drivers/common/errno_text.hpp"

namespace drivers {
namespace {

class KernelPpsSource final : public PulseSource {
 public:
  KernelPpsSource(int dev, int timer, std::string device, std::uint32_t seq0)
      : dev_(dev), timer_(timer), name_("pps:" + std::move(device)), last_seq_(seq0) {}
  ~KernelPpsSource() override {
    ::close(timer_);
    ::close(dev_);
  }
  int fd() const override { return timer_; }
  std::string_view name() const override { return name_; }
  PulseClock clock() const override { return PulseClock::realtime; }

  std::optional<PulseEdge> read(std::error_code& ec) override {
    ec.clear();
    std::uint64_t ticks = 0;
    if (::read(timer_, &ticks, sizeof ticks) < 0 && errno != EAGAIN) {
      ec.assign(errno, std::generic_category());
      return std::nullopt;
    }
    pps_fdata f{};
    f.timeout.sec = 0;
    f.timeout.nsec = 0;  // zero timeout and no PPS_TIME_INVALID: return at once
    if (::ioctl(dev_, PPS_FETCH, &f) != 0) {
      ec.assign(errno, std::generic_category());
      return std::nullopt;
    }
    if (f.info.assert_sequence == last_seq_) return std::nullopt;  // no new edge
    last_seq_ = f.info.assert_sequence;
    const auto& t = f.info.assert_tu;
    return PulseEdge{t.sec * 1'000'000'000 + t.nsec, PulseClock::realtime, f.info.assert_sequence};
  }

 private:
  int dev_;
  int timer_;
  std::string name_;
  std::uint32_t last_seq_;
};

}  // namespace

PulseSourceOpen open_kernel_pps_source(const KernelPpsOptions& opt) {
  int fd = ::open(opt.device.c_str(), O_RDWR | O_CLOEXEC);  // rw for PPS_SETPARAMS
  if (fd < 0 && errno == EACCES) fd = ::open(opt.device.c_str(), O_RDONLY | O_CLOEXEC);  // fetch only
  if (fd < 0) return {nullptr, "pps " + opt.device + ": " + errno_text(errno)};
  int caps = 0;
  if (::ioctl(fd, PPS_GETCAP, &caps) != 0) {
    const int e = errno;  // ENOTTY: not a PPS device
    ::close(fd);
    return {nullptr, "pps " + opt.device + ": not a PPS device (" + errno_text(e) + ")"};
  }
  if (!(caps & PPS_CAPTUREASSERT)) {
    ::close(fd);
    return {nullptr, "pps " + opt.device + ": cannot capture assert edges"};
  }
  pps_kparams params{};
  if (::ioctl(fd, PPS_GETPARAMS, &params) == 0 && !(params.mode & PPS_CAPTUREASSERT)) {
    params.mode |= PPS_CAPTUREASSERT;
    ::ioctl(fd, PPS_SETPARAMS, &params);  // best effort: many drivers capture assert by default
  }
  pps_fdata f{};
  if (::ioctl(fd, PPS_FETCH, &f) != 0) {
    const int e = errno;
    ::close(fd);
    return {nullptr, "pps " + opt.device + ": fetch: " + errno_text(e)};
  }
  const int timer = ::timerfd_create(CLOCK_MONOTONIC, TFD_NONBLOCK | TFD_CLOEXEC);
  if (timer < 0) {
    const int e = errno;
    ::close(fd);
    return {nullptr, "pps " + opt.device + ": timerfd: " + errno_text(e)};
  }
  const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(opt.poll_period).count();
  itimerspec its{};
  its.it_interval.tv_sec = its.it_value.tv_sec = ns / 1'000'000'000;
  its.it_interval.tv_nsec = its.it_value.tv_nsec = ns % 1'000'000'000;
  ::timerfd_settime(timer, 0, &its, nullptr);
  // Start from the current sequence: an edge captured before we opened is old news.
  return {std::make_unique<KernelPpsSource>(fd, timer, opt.device, f.info.assert_sequence), {}};
}

}  // namespace drivers
