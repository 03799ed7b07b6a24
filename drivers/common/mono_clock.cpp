// SPDX-License-Identifier: Apache-2.0
#include "drivers/common/mono_clock.hpp"

#include <ctime>

namespace drivers {

MonoTimeNs mono_now_ns() noexcept {
  timespec ts{};
  ::clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<MonoTimeNs>(ts.tv_sec) * 1'000'000'000 + ts.tv_nsec;
}

}  // namespace drivers
