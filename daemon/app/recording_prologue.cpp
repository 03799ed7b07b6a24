// SPDX-License-Identifier: Apache-2.0
#include "daemon/app/recording_prologue.hpp"

#include "daemon/app/start_marker.hpp"
#include "daemon/app/state_marker.hpp"

namespace navd {

std::vector<std::string> recording_prologue(const nav::DvlCalibration& running, const nav::Solution& now) {
  std::vector<std::string> markers{start_marker(running)};
  if (std::optional<std::string> st = state_marker(now)) markers.push_back(std::move(*st));
  return markers;
}

}  // namespace navd
