// SPDX-License-Identifier: Apache-2.0
// summary.md: the Monte Carlo statistics next to the paper's tables 3-6.
#pragma once
#include <string>
#include <vector>

#include "sim/montecarlo_records.hpp"
#include "sim/montecarlo_summary.hpp"

namespace sim {

std::string summary_markdown(const MonteCarloDescription& d, const std::vector<TrajectorySummary>& summaries);
void write_summary_markdown(const std::string& path, const MonteCarloDescription& d,
                            const std::vector<TrajectorySummary>& summaries);

}  // namespace sim
