// SPDX-License-Identifier: Apache-2.0
// navd's version, from the project version in CMake.
#pragma once

namespace navd {
inline constexpr const char* kNavdVersion = NAVD_VERSION;
}  // namespace navd
