// SPDX-License-Identifier: Apache-2.0
// The calibration navd starts with: the stored one from the state directory, or, when there is
// none (or it is unreadable), the zero calibration with the uncalibrated-mounting prior sigma.
#pragma once
#include <string>

#include "daemon/config/options.hpp"
#include "daemon/record/calibration_store.hpp"

namespace navd {

struct StartCalibration {
  record::StoredCalibration stored;  ///< what is on disk (current + history), or a fresh one
  bool loaded = false;
  std::string message;               ///< said loudly when !loaded
  std::string path;
};

StartCalibration load_start_calibration(const DaemonConfig& cfg);

}  // namespace navd
