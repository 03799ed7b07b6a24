// SPDX-License-Identifier: Apache-2.0
// UTC nanoseconds since 1970 as ISO 8601 text ("2024-05-01T12:00:00.000Z").
#pragma once
#include <cstdint>
#include <string>

namespace navd {

std::string iso8601_utc(std::int64_t unix_ns);

}  // namespace navd
