// SPDX-License-Identifier: Apache-2.0
// summary.json (per-trajectory statistics) and montecarlo.json (what was run) of a Monte Carlo.
#pragma once
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "sim/montecarlo_records.hpp"
#include "sim/montecarlo_summary.hpp"

namespace sim {

/// {"traj01": {"runs": .., "misalignment_error_norm_deg": {mean, std, rms, min, max, n}, ...}, ...}
nlohmann::json summary_json(const std::vector<TrajectorySummary>& summaries);
void write_summary_json(const std::string& path, const std::vector<TrajectorySummary>& summaries);

nlohmann::json description_json(const MonteCarloDescription& d);
/// Throws std::runtime_error "PATH: reason" on a missing file, bad JSON or a missing/mistyped key.
MonteCarloDescription read_description_json(const std::string& path);
void write_description_json(const std::string& path, const MonteCarloDescription& d);

}  // namespace sim
