// SPDX-License-Identifier: Apache-2.0
// navd's state in one line ("navigating, calibration converging 40%"): given to the service
// manager (STATUS=, what `systemctl status` shows) and logged, each time it changes.
#pragma once
#include <string>

#include "daemon/state/snapshot.hpp"

namespace navd {

std::string one_line_status(const NavSnapshot& s);

class StatusLine {
 public:
  void update(const NavSnapshot& s);

 private:
  std::string last_;
};

}  // namespace navd
