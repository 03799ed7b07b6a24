// SPDX-License-Identifier: Apache-2.0
// Where a sensor channel sends its measurements: the navigation thread's queues live, the
// engine itself in a replay at full speed.
#pragma once
#include "daemon/core/nav_input.hpp"

namespace navd {

class NavInputSink {
 public:
  virtual ~NavInputSink() = default;
  /// False when refused (queue full): the channel counts the overflow.
  virtual bool push_imu(const ImuInput& in) = 0;
  virtual bool push_aiding(const AidingInput& in) = 0;
};

}  // namespace navd
