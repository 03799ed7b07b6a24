// SPDX-License-Identifier: Apache-2.0
// navd's logging: stderr only, which journald captures under systemd; no log files of our own
// (so SIGHUP has no log file to reopen). With the journal (JOURNAL_STREAM names stderr, or
// forced), each line carries its "<N>" priority prefix (sd-daemon(3)) so `journalctl -p warning`
// works; on a terminal, a UTC-timestamped readable line.
//
//   navd::log::init(navd::log::Level::info, false);
//   navd::log::warn("sensor {}: no data for {:.1f} s", name, age_s);
//   navd::log::warn_limited("imu-queue-full", 5s, "IMU queue full: {} samples dropped", n);
//   transport_hooks.log = navd::log::source_logger("dvl");
//
// Messages are formatted with fmt (compile-time checked format strings). Nothing throws.
// Any thread may log; see logger.hpp for the locking.
#pragma once
#include <chrono>
#include <string>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include "daemon/log/level.hpp"
#include "daemon/log/logger.hpp"
#include "drivers/transport/transport.hpp"

namespace navd::log {

/// Sets the level and the format of the global logger: journal prefixes when
/// force_journal_prefix or stderr_is_journal(), the terminal format otherwise. May be called
/// again (e.g. once with defaults, again after the configuration is loaded).
void init(Level level, bool force_journal_prefix);

/// The global logger (level info, terminal format until init()).
Logger& logger();

namespace detail {
template <typename... Args>
void format_and_write(Level level, fmt::format_string<Args...> f, Args&&... args) noexcept {
  if (!logger().enabled(level)) return;
  try {
    logger().write(level, fmt::format(f, std::forward<Args>(args)...));
  } catch (...) {  // a throwing formatter of a user type, or no memory: drop the line
  }
}
}  // namespace detail

template <typename... Args>
void error(fmt::format_string<Args...> f, Args&&... args) noexcept {
  detail::format_and_write(Level::error, f, std::forward<Args>(args)...);
}
template <typename... Args>
void warn(fmt::format_string<Args...> f, Args&&... args) noexcept {
  detail::format_and_write(Level::warning, f, std::forward<Args>(args)...);
}
template <typename... Args>
void info(fmt::format_string<Args...> f, Args&&... args) noexcept {
  detail::format_and_write(Level::info, f, std::forward<Args>(args)...);
}
template <typename... Args>
void debug(fmt::format_string<Args...> f, Args&&... args) noexcept {
  detail::format_and_write(Level::debug, f, std::forward<Args>(args)...);
}

/// A warning emitted at most once per interval for key; the next one after a quiet interval
/// says how many were suppressed. The key, not the text, identifies repeats, so a message
/// whose numbers change ("queue full: 12 dropped") is still limited.
template <typename... Args>
void warn_limited(std::string_view key, std::chrono::steady_clock::duration interval, fmt::format_string<Args...> f,
                  Args&&... args) noexcept {
  if (!logger().enabled(Level::warning)) return;
  try {
    logger().write_limited(Level::warning, key, interval, fmt::format(f, std::forward<Args>(args)...));
  } catch (...) {
  }
}

/// A drivers::LogFn that logs each line as "<source>: <line>" at level (the transports and
/// PPS readers already rate-limit what they pass; their messages are I/O trouble, hence
/// warning by default).
drivers::LogFn source_logger(std::string source, Level level = Level::warning);
/// The same on a given logger (for tests and for a non-global logger).
drivers::LogFn source_logger(Logger& logger, std::string source, Level level = Level::warning);

}  // namespace navd::log
