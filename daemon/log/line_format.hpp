// SPDX-License-Identifier: Apache-2.0
// How one log message becomes bytes on stderr.
// journal: every line starts with "<N>" (sd-daemon(3)); journald strips it, sets PRIORITY=N
//          and adds its own timestamp, so none is written.
// terminal: "2024-05-01T12:00:00.123Z W message", UTC (the vehicle's time reference is GNSS).
// A message with embedded newlines keeps each line tagged (journal) or indented (terminal),
// so a multi-line message cannot forge a line of another priority.
#pragma once
#include <chrono>
#include <string>
#include <string_view>

#include "daemon/log/level.hpp"

namespace navd::log {

enum class LineFormat { journal, terminal };

/// "<N>text\n", one prefix per line of text.
std::string format_journal_line(Level level, std::string_view text);
/// "YYYY-MM-DDTHH:MM:SS.mmmZ L text\n" with continuation lines indented.
std::string format_terminal_line(Level level, std::chrono::system_clock::time_point when, std::string_view text);

}  // namespace navd::log
