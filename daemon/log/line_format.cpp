// SPDX-License-Identifier: Apache-2.0
#include "daemon/log/line_format.hpp"

#include <fmt/chrono.h>
#include <fmt/format.h>

#include <ctime>
#include <iterator>

namespace navd::log {
namespace {

char level_letter(Level level) noexcept {
  switch (level) {
    case Level::error: return 'E';
    case Level::warning: return 'W';
    case Level::info: return 'I';
    case Level::debug: return 'D';
  }
  return '?';
}

// Calls line(part) for every '\n'-separated part of text (a trailing newline adds no part).
template <typename F>
void for_each_line(std::string_view text, F&& line) {
  do {
    const auto nl = text.find('\n');
    line(text.substr(0, nl));
    text = nl == std::string_view::npos ? std::string_view{} : text.substr(nl + 1);
  } while (!text.empty());
}

}  // namespace

std::string format_journal_line(Level level, std::string_view text) {
  std::string out;
  out.reserve(text.size() + 5);
  for_each_line(text, [&](std::string_view part) {
    fmt::format_to(std::back_inserter(out), "<{}>{}\n", priority(level), part);
  });
  return out;
}

std::string format_terminal_line(Level level, std::chrono::system_clock::time_point when, std::string_view text) {
  const auto ms = std::chrono::time_point_cast<std::chrono::milliseconds>(when);
  const auto secs = std::chrono::floor<std::chrono::seconds>(ms);
  const auto frac_ms = (ms - secs).count();
  // fmt 9 formats a system_clock time_point in local time; UTC needs an explicit gmtime.
  const std::tm utc = fmt::gmtime(std::chrono::system_clock::to_time_t(secs));
  std::string out = fmt::format("{:%Y-%m-%dT%H:%M:%S}.{:03d}Z {} ", utc, frac_ms, level_letter(level));
  const std::size_t indent = out.size();
  bool first = true;
  for_each_line(text, [&](std::string_view part) {
    if (!first) out.append(indent, ' ');
    first = false;
    out.append(part);
    out.push_back('\n');
  });
  return out;
}

}  // namespace navd::log
