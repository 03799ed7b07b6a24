// SPDX-License-Identifier: Apache-2.0
// Rate-limited logging for I/O errors: a device that keeps failing must not
// flood the journal. The same message text is emitted at most once per
// interval; the number of suppressed repeats is appended when it next appears.
#pragma once
#include <chrono>
#include <cstdint>
#include <string>
#include <string_view>

#include "drivers/transport/transport.hpp"

namespace drivers {

class RateLimitedLog {
 public:
  RateLimitedLog(LogFn log, MonoClockFn clock, std::chrono::milliseconds interval)
      : log_(std::move(log)), clock_(std::move(clock)), interval_ns_(interval.count() * 1'000'000) {}

  void operator()(std::string_view msg);
  std::uint64_t suppressed() const noexcept { return suppressed_total_; }

 private:
  LogFn log_;
  MonoClockFn clock_;
  std::int64_t interval_ns_;
  std::string last_;
  MonoTimeNs last_t_ = 0;
  bool have_last_ = false;
  std::uint64_t suppressed_ = 0;
  std::uint64_t suppressed_total_ = 0;
};

}  // namespace drivers
