// SPDX-License-Identifier: Apache-2.0
// calibration.toml text <-> StoredCalibration (layout in calibration_store.hpp). Degrees and
// ISO 8601 UTC in the text, radians and ns inside. Parsing checks every field: type, presence,
// finiteness and the StoreLimits; the first problem is reported with its key and line.
#pragma once
#include <cstdint>
#include <string>

#include "daemon/record/calibration_store.hpp"

namespace navd::record {

std::string to_toml(const StoredCalibration& stored, std::size_t max_history = kDefaultMaxHistory);
/// Nothing + a message naming the problem; `source_name` prefixes it (usually the path).
LoadResult from_toml(const std::string& text, const std::string& source_name, const StoreLimits& limits = {});

/// "2024-05-01T12:00:00.123456789Z" (fraction only when not zero).
std::string format_utc_iso8601(std::int64_t utc_ns);

}  // namespace navd::record
