// SPDX-License-Identifier: Apache-2.0
// A Monte Carlo output directory. One whole run (shard 1/1) or a merge of all shards writes
//   montecarlo.json (what was run), runs.csv, summary.json, summary.md, plots.gp (+ PNGs with gnuplot);
// a shard writes montecarlo.json (with its "I/N"), its own runs.csv and partial_summary.json
// (the statistics of its runs only, for a look before the merge).
#pragma once
#include <string>
#include <vector>

#include "sim/montecarlo_records.hpp"

namespace sim {

/// Writes the files above into dir (created); rows in any order. Throws std::runtime_error.
void write_montecarlo_report(const std::string& dir, const MonteCarloDescription& d, std::vector<MonteCarloRow> rows);

/// Reads shard directories (each written by `navsim montecarlo --shard I/N`), checks they are the
/// N shards of one run, each once, with every run present exactly once and its seed the one its
/// index gives, and writes the whole run's report into out_dir. Returns the number of runs.
/// Throws std::runtime_error naming the directory or file at fault.
std::size_t merge_montecarlo_shards(const std::vector<std::string>& shard_dirs, const std::string& out_dir);

}  // namespace sim
