// SPDX-License-Identifier: Apache-2.0
// `navsim montecarlo` (one run or one shard of it) and `navsim montecarlo-merge` (the shards
// into the whole run's report).
#pragma once
#include <CLI/CLI.hpp>

namespace sim {

void register_montecarlo_commands(CLI::App& app);

}  // namespace sim
