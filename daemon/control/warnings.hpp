// SPDX-License-Identifier: Apache-2.0
// The crew's warnings in plain words, derived from the snapshot and the I/O thread's health
// (stale or reconnecting sensors, GNSS lost, a DVL the filter keeps rejecting, no time sync,
// no stored calibration, queue overflows).
#pragma once
#include <string>
#include <vector>

#include "daemon/state/health.hpp"
#include "daemon/state/snapshot.hpp"

namespace navd {

/// A measurement kind rejected for longer than this is worth telling the crew about.
inline constexpr double kRejectedWarningAfter_s = 5.0;

std::vector<std::string> derive_warnings(const NavSnapshot& snap, const DaemonHealth& health);

}  // namespace navd
