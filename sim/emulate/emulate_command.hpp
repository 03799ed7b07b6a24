// SPDX-License-Identifier: Apache-2.0
// Registers `navsim emulate` (emulator.hpp) on navsim's command line.
#pragma once
#include <CLI/CLI.hpp>

namespace sim::emulate {

void register_emulate_command(CLI::App& app);

}  // namespace sim::emulate
