// SPDX-License-Identifier: Apache-2.0
// navd live: one Asio io_context thread (transports, PPS, timers, signals, NMEA outputs, control
// socket, recorder) and the navigation thread (NavThread). This object wires them together; each
// part does its own job in its own module.
#pragma once
#include <string>

#include "daemon/config/options.hpp"

namespace navd {

/// Runs until SIGTERM/SIGINT. Returns the process exit code (0 on a clean stop).
int run_daemon(const DaemonConfig& cfg);

}  // namespace navd
