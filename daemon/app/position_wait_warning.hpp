// SPDX-License-Identifier: Apache-2.0
// The warning that navd has no position to align at ([start] wait_for_position_s after start,
// with no GNSS fix and no configured lat/lon): logged and listed among the crew's warnings, and
// taken back once a position arrives.
#pragma once
#include <string>
#include <vector>

#include "daemon/core/position_wait.hpp"

namespace navd {

class PositionWaitWarning {
 public:
  explicit PositionWaitWarning(double wait_for_position_s) : wait_(wait_for_position_s) {}

  void update(bool has_position, double waited_s, std::vector<std::string>& warnings);

 private:
  PositionWait wait_;
};

}  // namespace navd
