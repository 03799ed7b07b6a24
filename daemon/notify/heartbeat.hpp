// SPDX-License-Identifier: Apache-2.0
// The navigation thread's sign of life: a counter it bumps once per loop iteration, read by
// the I/O thread's watchdog timer. Lock-free, so the real-time thread never waits for it.
#pragma once
#include <atomic>
#include <cstdint>

namespace navd::notify {

class Heartbeat {
 public:
  /// Called by the navigation thread once per loop iteration, including iterations that
  /// found no IMU sample: the watchdog watches the thread, not the sensor.
  void beat() noexcept { count_.fetch_add(1, std::memory_order_relaxed); }
  /// Read by the watchdog timer; only "has it changed" matters, so relaxed is enough.
  std::uint64_t value() const noexcept { return count_.load(std::memory_order_relaxed); }

 private:
  std::atomic<std::uint64_t> count_{0};
};

}  // namespace navd::notify
