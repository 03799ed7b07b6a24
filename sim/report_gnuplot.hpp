// SPDX-License-Identifier: Apache-2.0
// The Monte Carlo plots (like the paper's figures 8-15: per-run angle and scale-factor errors),
// drawn by gnuplot from runs.csv with its columns found by name in the header.
#pragma once
#include <string>

#include "sim/montecarlo_records.hpp"

namespace sim {

/// The gnuplot script; file names in it are relative to the output directory, so the same run
/// gives the same script wherever it is written.
std::string montecarlo_gnuplot_script(const MonteCarloDescription& d);
/// Writes DIR/plots.gp and, when gnuplot is installed, runs it in DIR (PNGs, errors in plots.log).
/// Returns false if gnuplot is missing or failed (the report itself is complete without plots).
bool write_montecarlo_plots(const std::string& dir, const MonteCarloDescription& d);

}  // namespace sim
