// SPDX-License-Identifier: Apache-2.0
// `navsim emulate`: the simulated vehicle played in real time (or --speed N times faster) on
// real transports.
//   1. builds the scenario, the truth (moored_truth.hpp) and every sensor stream
//      (sim::generate_streams), and the send schedule (playlist.hpp);
//   2. opens the sensors: ptys DIR/imu, DIR/gnss, DIR/depth (pty_port.hpp), the DVL's TCP
//      server (dvl_tcp_server.hpp), the PPS datagrams (pps_sender.hpp);
//   3. writes DIR/truth.json, DIR/navd.toml (navd_config_writer.hpp), starts DIR/truth.csv and
//      prints "navsim emulate: ready, run dir DIR" on stdout;
//   4. plays: simulated time 0 is that instant; each message leaves at start + t_tx / N on
//      CLOCK_MONOTONIC (absolute clock_nanosleep), UTC = sim::kDefaultWireUtcStartNs + t.
//      Writes never block (a full pty drops bytes, counted; a slow DVL client is dropped);
//      readers may come and go. Progress goes to stderr every 10 wall-clock seconds.
//   5. ends at the end of the schedule or on SIGINT/SIGTERM: the pty links are removed, the
//      truth files and navd.toml stay.
#pragma once
#include "sim/emulate/emulate_options.hpp"

namespace sim::emulate {

/// Runs the emulation; returns the exit status (0). Throws std::exception for bad options or
/// a sensor that cannot be opened (before anything is played).
int run_emulator(const EmulateOptions& opt);

}  // namespace sim::emulate
