// SPDX-License-Identifier: Apache-2.0
// The markers a recording file begins with, in order: the DVL calibration navd runs with (so a
// replay starts its engine from the same numbers) and, mid-run, the filter's state (so the replay
// of that file navigates on from it). Written by a recording's start and given to the recorder as
// the prologue of every file it rotates to: both take them from here.
#pragma once
#include <string>
#include <vector>

#include "nav/config.hpp"
#include "nav/solution.hpp"

namespace navd {

std::vector<std::string> recording_prologue(const nav::DvlCalibration& running, const nav::Solution& now);

}  // namespace navd
