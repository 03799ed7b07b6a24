// SPDX-License-Identifier: Apache-2.0
// Log levels, numbered as the syslog priorities journald understands (sd-daemon(3):
// SD_ERR "<3>", SD_WARNING "<4>", SD_INFO "<6>", SD_DEBUG "<7>"). A message is emitted when
// its priority number is <= the configured level's.
#pragma once
#include <optional>
#include <string_view>

namespace navd::log {

enum class Level : int { error = 3, warning = 4, info = 6, debug = 7 };

/// The syslog priority of level (3, 4, 6, 7).
constexpr int priority(Level level) noexcept { return static_cast<int>(level); }

/// "error", "warning" (also "warn"), "info", "debug"; nullopt for anything else.
std::optional<Level> parse_level(std::string_view text) noexcept;
/// The canonical name, as parse_level accepts it.
std::string_view level_name(Level level) noexcept;

}  // namespace navd::log
