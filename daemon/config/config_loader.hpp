// SPDX-License-Identifier: Apache-2.0
// navd.toml -> DaemonConfig. Every problem in the file is collected with its file, line, column
// and key; a configuration is returned only when there is none. The reference file with every
// key documented is config/navd.toml.
#pragma once
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "daemon/config/config_error.hpp"
#include "daemon/config/options.hpp"
#include "daemon/config/resolved_toml.hpp"

namespace navd {

struct ConfigResult {
  std::optional<DaemonConfig> config;  ///< set exactly when errors is empty
  std::vector<ConfigError> errors;
};

/// Reads and validates a file; a missing or unreadable file is an error naming the path.
ConfigResult load_config(const std::string& path);
/// The same on text already in memory; source_name stands for the file in messages.
ConfigResult parse_config(std::string_view toml_text, const std::string& source_name);

}  // namespace navd
