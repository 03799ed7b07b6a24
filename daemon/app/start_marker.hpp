// SPDX-License-Identifier: Apache-2.0
// The first record of a recording: the DVL calibration navd was running with, so that a replay
// starts its engine exactly as the live daemon did.
#pragma once
#include <optional>
#include <string>
#include <string_view>

#include "nav/config.hpp"

namespace navd {

std::string start_marker(const nav::DvlCalibration& c);
std::optional<nav::DvlCalibration> parse_start_marker(std::string_view text);

}  // namespace navd
