// SPDX-License-Identifier: Apache-2.0
// Names of navd's log files: navd-YYYYMMDDTHHMMSSZ-NNN.navlog when UTC is known, otherwise
// navd-mono-SSSSSSSSSS-NNN.navlog (CLOCK_MONOTONIC seconds). NNN counts the files of one
// recording. Only files named like this are ever deleted by the disk bound.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

namespace navd::record {

inline constexpr std::string_view kLogPrefix = "navd-";
inline constexpr std::string_view kLogSuffix = ".navlog";

/// utc_ns > 0: the UTC form; otherwise the monotonic form from mono_ns.
std::string log_file_name(std::int64_t utc_ns, std::int64_t mono_ns, unsigned sequence);
bool is_log_file_name(std::string_view name);

}  // namespace navd::record
