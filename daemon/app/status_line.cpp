// SPDX-License-Identifier: Apache-2.0
#include "daemon/app/status_line.hpp"

#include "daemon/log/log.hpp"
#include "daemon/notify/notifier.hpp"

namespace navd {

std::string one_line_status(const NavSnapshot& s) {
  std::string line = std::string(to_string(s.mode));
  if (s.calibration.mode == nav::CalibrationMode::Calibrate)
    line += std::string(", calibration ") + nav::to_string(s.calibration.state) + " " +
            std::to_string(static_cast<int>(s.calibration.progress * 100.0)) + "%";
  return line;
}

void StatusLine::update(const NavSnapshot& s) {
  std::string line = one_line_status(s);
  if (line == last_) return;
  notify::status(line);
  log::info("state: {}", line);
  last_ = std::move(line);
}

}  // namespace navd
