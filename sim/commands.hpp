// SPDX-License-Identifier: Apache-2.0
// navsim subcommands that drive the navigation core: run, calibration-effect, outage
// (montecarlo: sim/montecarlo_command.hpp).
#pragma once
#include <CLI/CLI.hpp>

namespace sim {

void register_run_commands(CLI::App& app);

}  // namespace sim
