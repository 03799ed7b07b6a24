// SPDX-License-Identifier: Apache-2.0
// What the control server counts (reported in telemetry and the log).
#pragma once
#include <cstdint>

namespace navd {

struct ControlCounters {
  std::uint64_t connects = 0;           ///< accepted sockets, including refused ones
  std::uint64_t disconnects = 0;        ///< closed sockets, whatever the reason
  std::uint64_t refused = 0;            ///< over max_clients: told so and closed
  std::uint64_t requests = 0;           ///< well-formed requests
  std::uint64_t malformed = 0;          ///< not JSON
  std::uint64_t invalid = 0;            ///< JSON but not a valid request
  std::uint64_t unknown_commands = 0;
  std::uint64_t oversize = 0;           ///< line over max_line_bytes: error reply and close
  std::uint64_t permission_denied = 0;
  std::uint64_t dropped_subscribers = 0;///< output backlog over the limit: closed
  std::uint64_t accept_errors = 0;
  std::uint64_t telemetry_lines = 0;    ///< telemetry lines queued to subscribers
};

}  // namespace navd
