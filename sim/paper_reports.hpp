// SPDX-License-Identifier: Apache-2.0
// Reproductions of the paper's figures 3-4 (`navsim calibration-effect`) and tables 9-11
// (`navsim outage`) on top of run_simulation.
#pragma once
#include <nlohmann/json.hpp>
#include <string>

#include "sim/run.hpp"

namespace sim {

/// Figures 3-4: the scenario (default config/sim/calibration-effect.toml: TRAJ03, misalignment
/// (-1.6, 1.5, 2.3) deg, no GNSS) navigated with the true calibration and without any.
/// Writes DIR/known/, DIR/none/ (history.csv + plots) when dir is not empty.
nlohmann::json calibration_effect(const Scenario& sc, const std::string& dir);

/// Per-outage statistics from a run's 1 Hz history (paper tables 9-11).
struct OutageStats {
  double start_s = 0, duration_s = 0;
  double max_north_error_m = 0, max_east_error_m = 0;
  double final_horizontal_error_m = 0;
  double distance_m = 0;               ///< travelled during the outage
  double error_percent_of_distance = 0;  ///< final horizontal error / distance travelled
  double velocity_error_norm_std_mps = 0;
};
std::vector<OutageStats> outage_stats(const Scenario& sc, const RunResult& r);

/// Tables 9-11: the outage scenario (default config/sim/outage.toml) with calibration
/// (estimate mode: calibrated on the figure-eight before the first outage) and without
/// (none). Writes DIR/outage.json and DIR/outage.md when dir is not empty.
nlohmann::json outage_report(const Scenario& sc, const std::string& dir);

}  // namespace sim
