// SPDX-License-Identifier: Apache-2.0
#include "daemon/app/position_wait_warning.hpp"

#include <algorithm>

#include "daemon/log/log.hpp"

namespace navd {

void PositionWaitWarning::update(bool has_position, double waited_s, std::vector<std::string>& warnings) {
  static constexpr const char* kNoPosition =
      "no position to align at: no GNSS fix received and no [start] lat_deg/lon_deg configured; navd cannot align";
  switch (wait_.update(has_position, waited_s)) {
    case PositionWait::Event::none: break;
    case PositionWait::Event::warn:
      log::warn("{} (waited {:.0f} s, [start] wait_for_position_s)", kNoPosition, waited_s);
      warnings.push_back(kNoPosition);
      break;
    case PositionWait::Event::resolved:
      log::info("position to align at received after {:.0f} s", waited_s);
      std::erase(warnings, std::string(kNoPosition));
      break;
  }
}

}  // namespace navd
