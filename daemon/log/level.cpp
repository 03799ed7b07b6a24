// SPDX-License-Identifier: Apache-2.0
#include "daemon/log/level.hpp"

namespace navd::log {

std::optional<Level> parse_level(std::string_view text) noexcept {
  if (text == "error") return Level::error;
  if (text == "warning" || text == "warn") return Level::warning;
  if (text == "info") return Level::info;
  if (text == "debug") return Level::debug;
  return std::nullopt;
}

std::string_view level_name(Level level) noexcept {
  switch (level) {
    case Level::error: return "error";
    case Level::warning: return "warning";
    case Level::info: return "info";
    case Level::debug: return "debug";
  }
  return "unknown";
}

}  // namespace navd::log
