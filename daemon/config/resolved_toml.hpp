// SPDX-License-Identifier: Apache-2.0
// The resolved configuration as TOML: every key with its value, defaults filled in, in the file's
// units (degrees, deg/h, ug). What `navd --check-config` prints; it loads back to an equal
// configuration.
#pragma once
#include <string>

#include "daemon/config/options.hpp"

namespace navd {

std::string resolved_toml(const DaemonConfig& config);

}  // namespace navd
