// SPDX-License-Identifier: Apache-2.0
#include "daemon/log/logger.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <optional>
#include <string>

namespace navd::log {

void write_stderr(std::string_view buffer) noexcept {
  const char* p = buffer.data();
  std::size_t left = buffer.size();
  while (left > 0) {
    const ssize_t n = ::write(2, p, left);
    if (n < 0) {
      if (errno == EINTR) continue;
      return;
    }
    p += n;
    left -= static_cast<std::size_t>(n);
  }
}

Logger::Logger(Level level, LineFormat format, LineSink sink, SteadyClockFn steady, WallClockFn wall)
    : level_(level), format_(format), sink_(std::move(sink)), steady_(std::move(steady)), wall_(std::move(wall)) {}

void Logger::emit(Level level, std::string_view text) noexcept {
  try {
    const std::string line = format() == LineFormat::journal ? format_journal_line(level, text)
                                                             : format_terminal_line(level, wall_(), text);
    if (sink_) sink_(line);
  } catch (...) {  // allocation failure or a throwing sink: a lost log line, never a crash
  }
}

void Logger::write(Level level, std::string_view text) noexcept {
  if (enabled(level)) emit(level, text);
}

void Logger::write_limited(Level level, std::string_view key, std::chrono::steady_clock::duration interval,
                           std::string_view text) noexcept {
  if (!enabled(level)) return;
  try {
    std::optional<std::uint64_t> held_back;
    {
      const std::lock_guard lock(limiter_mutex_);
      held_back = limiter_.admit(key, steady_(), interval);
    }
    if (!held_back) return;
    if (*held_back == 0) {
      emit(level, text);
    } else {
      emit(level, fmt::format("{} ({} repeats suppressed)", text, *held_back));
    }
  } catch (...) {  // allocation failure: drop the line
  }
}

std::uint64_t Logger::suppressed_total() const {
  const std::lock_guard lock(limiter_mutex_);
  return limiter_.suppressed_total();
}

}  // namespace navd::log
