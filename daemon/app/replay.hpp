// SPDX-License-Identifier: Apache-2.0
// `navd --replay FILE... [--speed N|max]`: a recording through the very same sensor channels
// (parsers, clock model, bridges) and navigation engine as the live daemon, on one thread. At
// max speed it is deterministic: two replays give byte-identical NMEA output and identical final
// solutions. A truncated or corrupted log replays up to the damage and says where.
#pragma once
#include <string>
#include <vector>

namespace navd {

struct ReplayOptions {
  std::vector<std::string> files;   ///< recording files (or directories of them), in order
  double speed = 0.0;               ///< 0 = as fast as possible
  std::string nmea_out;             ///< write the first output's NMEA stream here ("" = none)
  std::string json_out;             ///< the final summary as JSON here ("" = stdout)
};

/// Returns the exit code: 0 replayed (damage is reported but not fatal), 1 nothing readable,
/// 78 the recorded configuration is unusable.
int run_replay(const ReplayOptions& opt);

}  // namespace navd
