// SPDX-License-Identifier: Apache-2.0
// runs.csv: one line per Monte Carlo run. Numbers are written in the shortest form that reads
// back to the same double (std::to_chars), so shards merged from their runs.csv compute exactly
// the statistics of one unsharded run.
#pragma once
#include <string>
#include <vector>

#include "sim/montecarlo_records.hpp"

namespace sim {

/// The header, in column order (gnuplot looks its columns up here by name).
const std::vector<std::string>& runs_csv_columns();
/// 1-based column number of `name` (gnuplot's `$N`); throws std::logic_error if there is none.
int runs_csv_column_number(const std::string& name);

/// Writes the header and the rows; throws std::runtime_error if the file cannot be written or a
/// trajectory name would break the CSV.
void write_runs_csv(const std::string& path, const std::vector<MonteCarloRow>& rows);
/// Reads what write_runs_csv wrote; throws std::runtime_error "PATH:LINE: reason" on anything else.
std::vector<MonteCarloRow> read_runs_csv(const std::string& path);

}  // namespace sim
