// SPDX-License-Identifier: Apache-2.0
// The four DVL calibration parameters by their protocol names, in the core's order
// (nav::CalParam: alpha roll, beta pitch, gamma heading misalignment, k scale-factor error).
#pragma once
#include <array>
#include <optional>
#include <string_view>

namespace navd::protocol {

inline constexpr std::array<const char*, 4> kParameterNames{"alpha", "beta", "gamma", "k"};

inline std::optional<int> parameter_index(std::string_view name) {
  for (int i = 0; i < 4; ++i)
    if (name == kParameterNames[static_cast<std::size_t>(i)]) return i;
  return std::nullopt;
}

}  // namespace navd::protocol
