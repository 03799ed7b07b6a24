// SPDX-License-Identifier: Apache-2.0
// Kernel PPS (/dev/ppsN, RFC 2783 semantics) through the raw PPS_GETCAP /
// PPS_SETPARAMS / PPS_FETCH ioctls of <linux/pps.h> (what pps-tools'
// time_pps_* wrappers call). Stamps are CLOCK_REALTIME. A PPS device is not
// usefully pollable (Linux 6.1 reports it always readable), so fd() is a
// timerfd and each tick does a zero-timeout PPS_FETCH; the kernel's
// assert_sequence deduplicates. Polling adds latency, not error: the edge
// time is the kernel's capture time.
#pragma once
#include <chrono>
#include <string>

#include "drivers/pps/pulse_source.hpp"

namespace drivers {

struct KernelPpsOptions {
  std::string device = "/dev/pps0";
  std::chrono::milliseconds poll_period{20};
};

PulseSourceOpen open_kernel_pps_source(const KernelPpsOptions& opt);

}  // namespace drivers
