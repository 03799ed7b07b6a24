// SPDX-License-Identifier: Apache-2.0
#include "daemon/log/log.hpp"

#include "daemon/log/journal_stream.hpp"

namespace navd::log {

Logger& logger() {
  // Function-local static: constructed on first use, safe from any thread.
  static Logger instance(Level::info, LineFormat::terminal, write_stderr);
  return instance;
}

void init(Level level, bool force_journal_prefix) {
  Logger& l = logger();
  l.set_level(level);
  l.set_format(force_journal_prefix || stderr_is_journal() ? LineFormat::journal : LineFormat::terminal);
}

drivers::LogFn source_logger(Logger& logger, std::string source, Level level) {
  return [&logger, source = std::move(source), level](std::string_view line) {
    if (!logger.enabled(level)) return;
    try {
      std::string text;
      text.reserve(source.size() + 2 + line.size());
      text.append(source).append(": ").append(line);
      logger.write(level, text);
    } catch (...) {  // no memory: drop the line
    }
  };
}

drivers::LogFn source_logger(std::string source, Level level) { return source_logger(logger(), std::move(source), level); }

}  // namespace navd::log
