// `navsim montecarlo`: the paper's test sets (section 3.6) on the three trajectories, in a
// std::thread pool, reproducibly (each run's seed depends only on the master seed, the
// trajectory and the run index, never on scheduling).
//   set 1: misalignment angles U(-5, 5) deg each, scale factor N(0, 7 %), speed 1.5 m/s
//   set 2: misalignment (2.5, 2.5, 2.5) deg, scale factor 7 %, speed U(1.3, 2.0) m/s, every leg
//          length and radius altered by 10 % (1 sigma)
//   both:  each sensor's noise scaled by U(0.5, 1.0) ("varies within its nominal
//          specification"); the filter keeps the nominal spec (an upper bound), except the GNSS
//          sigma, which the receiver reports with each fix.
#pragma once
#include <string>
#include <vector>

#include "sim/run.hpp"
#include "sim/scenario.hpp"

namespace sim {

struct MonteCarloConfig {
  int set = 1;
  int runs = 100;
  int threads = 2;
  std::uint64_t seed = 1;
  std::vector<std::string> trajectories{"traj01", "traj02", "traj03"};
  std::string out_dir;
  bool progress = true;  ///< one line per finished run on stderr
};

/// The scenario of one run (parameters drawn from its own seed).
Scenario montecarlo_scenario(const Scenario& base, int set, const std::string& trajectory, int run,
                             std::uint64_t master_seed);
std::uint64_t montecarlo_run_seed(std::uint64_t master_seed, const std::string& trajectory, int run);

/// Runs everything; results ordered by trajectory then run index.
std::vector<RunResult> run_montecarlo(const Scenario& base, const MonteCarloConfig& cfg);

/// Writes summary.json, summary.md, runs.csv (and PNG plots when gnuplot is available).
void write_montecarlo_report(const Scenario& base, const MonteCarloConfig& cfg, const std::vector<RunResult>& runs);

}  // namespace sim
