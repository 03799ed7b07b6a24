// SPDX-License-Identifier: Apache-2.0
// One logger: a level filter, a line format and a sink for whole lines. navd has one global
// instance writing to stderr (log.hpp); tests build their own with a capturing sink and
// injected clocks.
//
// Threading: any thread may log. The level and format are atomics; the repeat limiter has a
// short mutex that never covers I/O; the sink is called outside any lock with one complete
// buffer, so it must be thread-safe itself (the stderr sink is: one write(2) per message).
#pragma once
#include <atomic>
#include <chrono>
#include <cstdint>
#include <functional>
#include <mutex>
#include <string_view>

#include "daemon/log/level.hpp"
#include "daemon/log/line_format.hpp"
#include "daemon/log/repeat_limiter.hpp"

namespace navd::log {

/// Receives the formatted bytes of one message (one or more '\n'-terminated lines).
using LineSink = std::function<void(std::string_view)>;
using SteadyClockFn = std::function<std::chrono::steady_clock::time_point()>;
using WallClockFn = std::function<std::chrono::system_clock::time_point()>;

/// Writes buffer to fd 2 with write(2), retrying on EINTR and partial writes; errors are
/// dropped (there is nowhere left to report them).
void write_stderr(std::string_view buffer) noexcept;

class Logger {
 public:
  Logger(Level level, LineFormat format, LineSink sink, SteadyClockFn steady = std::chrono::steady_clock::now,
         WallClockFn wall = std::chrono::system_clock::now);

  void set_level(Level level) noexcept { level_.store(level, std::memory_order_relaxed); }
  Level level() const noexcept { return level_.load(std::memory_order_relaxed); }
  void set_format(LineFormat format) noexcept { format_.store(format, std::memory_order_relaxed); }
  LineFormat format() const noexcept { return format_.load(std::memory_order_relaxed); }
  /// Cheap check before formatting a message.
  bool enabled(Level level) const noexcept { return priority(level) <= priority(this->level()); }

  /// Emits text at level (if enabled). Never throws.
  void write(Level level, std::string_view text) noexcept;
  /// Emits text unless key was emitted less than interval ago; the next emission of the key
  /// carries "(N repeats suppressed)".
  void write_limited(Level level, std::string_view key, std::chrono::steady_clock::duration interval,
                     std::string_view text) noexcept;

  std::uint64_t suppressed_total() const;

 private:
  void emit(Level level, std::string_view text) noexcept;

  std::atomic<Level> level_;
  std::atomic<LineFormat> format_;
  LineSink sink_;
  SteadyClockFn steady_;
  WallClockFn wall_;
  mutable std::mutex limiter_mutex_;
  RepeatLimiter limiter_;
};

}  // namespace navd::log
