// SPDX-License-Identifier: Apache-2.0
// `navsim montecarlo`: the paper's test sets (section 3.6) on the three trajectories, in a
// std::thread pool, reproducibly (each run's seed depends only on the master seed, the
// trajectory and the run index, never on scheduling).
//   set 1: misalignment angles U(-5, 5) deg each, scale factor N(0, 7 %), speed 1.5 m/s
//   set 2: misalignment (2.5, 2.5, 2.5) deg, scale factor 7 %, speed U(1.3, 2.0) m/s, every leg
//          length and radius altered by 10 % (1 sigma)
//   both:  each sensor's noise scaled by U(0.5, 1.0) ("varies within its nominal
//          specification"); the filter keeps the nominal spec (an upper bound), except the GNSS
//          sigma, which the receiver reports with each fix.
//   sharding: `--shard I/N` runs the runs whose index (trajectory-major, counted from 0) is
//          I - 1 modulo N; `navsim montecarlo-merge` joins the shards (sim/montecarlo_report.hpp).
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/run.hpp"
#include "sim/scenario.hpp"

namespace sim {

/// Shard I of N (1 <= I <= N); {1, 1} is the whole run.
struct MonteCarloShard {
  int index = 1;
  int count = 1;
  bool operator==(const MonteCarloShard&) const = default;
};
/// "I/N" -> shard; throws std::invalid_argument with the reason.
MonteCarloShard parse_shard(const std::string& text);
std::string to_string(const MonteCarloShard& s);
/// Whether the run with this global index (trajectory index * runs + run) belongs to the shard.
bool in_shard(std::size_t global_index, const MonteCarloShard& s);

struct MonteCarloConfig {
  int set = 1;
  int runs = 100;
  int threads = 2;
  std::uint64_t seed = 1;
  std::vector<std::string> trajectories{"traj01", "traj02", "traj03"};
  std::string out_dir;
  bool progress = true;  ///< one line per finished run on stderr
  MonteCarloShard shard;
};

/// One run of the plan: which trajectory, which run index.
struct MonteCarloRunId {
  std::string trajectory;
  int run = 0;
};
/// The runs of cfg.shard, in global order (trajectory by trajectory, run index ascending).
std::vector<MonteCarloRunId> shard_runs(const MonteCarloConfig& cfg);

/// The scenario of one run (parameters drawn from its own seed).
Scenario montecarlo_scenario(const Scenario& base, int set, const std::string& trajectory, int run,
                             std::uint64_t master_seed);
std::uint64_t montecarlo_run_seed(std::uint64_t master_seed, const std::string& trajectory, int run);

/// Runs the runs of cfg.shard (all of them by default); results in shard_runs(cfg) order.
std::vector<RunResult> run_montecarlo(const Scenario& base, const MonteCarloConfig& cfg);

}  // namespace sim
