// SPDX-License-Identifier: Apache-2.0
// Options of `navsim emulate` (docs in sim/README.md): the scenario flags of `navsim run` plus the
// emulator's own. Every time below is simulated time; --speed N divides the wall-clock time of
// each by N.
#pragma once
#include <cstdint>
#include <string>

#include <CLI/CLI.hpp>

#include "sim/cli_options.hpp"

namespace sim::emulate {

struct EmulateOptions {
  CliOverrides scenario;             ///< --scenario, --trajectory, --seed and every `navsim run` flag
  double speed = 1.0;                ///< simulated seconds per wall-clock second, (0, 1000]
  std::string run_dir;               ///< empty: a new /tmp/navsim-emulate.XXXXXX
  std::uint16_t nmea_port = 10110;   ///< navd's NMEA TCP server port written into navd.toml (0 = a free one)
  std::uint16_t dvl_port = 16171;    ///< the emulated DVL's TCP server (0 = a free one)
  std::uint16_t pps_port = 0;        ///< UDP port navd listens on for the simulated PPS (0 = a free one)
  double moored_s = 300.0;           ///< at rest in the waves before the trajectory
  double hold_after_s = 300.0;       ///< at rest in the waves after it (time to accept a calibration)
  double truth_rate_hz = 10.0;       ///< rows of DIR/truth.csv per simulated second
};

/// Registers the flags on the `emulate` subcommand.
void add_emulate_options(CLI::App& app, EmulateOptions& o);
/// Throws std::invalid_argument naming the flag for an out-of-range value.
void validate(const EmulateOptions& o);

}  // namespace sim::emulate
