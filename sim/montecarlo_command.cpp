// SPDX-License-Identifier: Apache-2.0
#include "sim/montecarlo_command.hpp"

#include <chrono>
#include <cstdio>
#include <memory>

#include "sim/cli_options.hpp"
#include "sim/montecarlo.hpp"
#include "sim/montecarlo_records.hpp"
#include "sim/montecarlo_report.hpp"

namespace sim {

void register_montecarlo_commands(CLI::App& app) {
  struct McArgs {
    CliOverrides o;
    MonteCarloConfig cfg;
    std::vector<std::string> trajectories;
    std::string shard = "1/1";
  };
  auto ma = std::make_shared<McArgs>();
  CLI::App* mc = app.add_subcommand("montecarlo", "the paper's Monte Carlo test sets 1 and 2");
  mc->add_option("--set", ma->cfg.set, "test set (paper section 3.6)")->required()->check(CLI::IsMember({1, 2}));
  mc->add_option("--runs", ma->cfg.runs, "runs per trajectory")->check(CLI::PositiveNumber);
  mc->add_option("--threads", ma->cfg.threads, "worker threads")->check(CLI::PositiveNumber);
  mc->add_option("--out", ma->cfg.out_dir, "output directory")->required();
  mc->add_option("--trajectories", ma->trajectories, "subset (default traj01,traj02,traj03)")->delimiter(',');
  mc->add_option("--shard", ma->shard,
                 "run only shard I of N (runs whose index, trajectory-major from 0, is I-1 mod N); join the shards "
                 "with `navsim montecarlo-merge`")
      ->check([](const std::string& s) {
        try {
          parse_shard(s);
          return std::string();
        } catch (const std::invalid_argument& e) {
          return std::string(e.what());
        }
      });
  mc->add_flag("--quiet", [ma](std::int64_t) { ma->cfg.progress = false; }, "no per-run progress lines");
  mc->add_option("--scenario", ma->o.scenario_file, "base scenario TOML (e.g. config/sim/realistic-gnss.toml)");
  mc->add_option("--seed", ma->o.seed, "master seed");
  mc->add_option("--gnss-velocity", ma->o.gnss_velocity, "GNSS Doppler velocity aiding on|off")->check(CLI::IsMember({"on", "off"}));
  mc->add_option("--duration-s", ma->o.duration_s, "simulated duration per run");
  mc->callback([ma] {
    const Scenario base = build_scenario(ma->o);
    ma->cfg.seed = base.seed;
    ma->cfg.shard = parse_shard(ma->shard);
    if (!ma->trajectories.empty()) ma->cfg.trajectories = ma->trajectories;
    const auto t0 = std::chrono::steady_clock::now();
    const std::vector<MonteCarloRunId> plan = shard_runs(ma->cfg);
    const std::vector<RunResult> results = run_montecarlo(base, ma->cfg);
    std::vector<MonteCarloRow> rows;
    for (std::size_t i = 0; i < results.size(); ++i) rows.push_back(montecarlo_row(plan[i], results[i]));
    write_montecarlo_report(ma->cfg.out_dir, describe_montecarlo(base, ma->cfg), rows);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (ma->cfg.shard.count > 1)
      std::fprintf(stderr, "navsim montecarlo: shard %s, %zu runs in %.1f s -> %s/runs.csv, partial_summary.json\n",
                   to_string(ma->cfg.shard).c_str(), rows.size(), wall, ma->cfg.out_dir.c_str());
    else
      std::fprintf(stderr, "navsim montecarlo: %zu runs in %.1f s -> %s/summary.{json,md}, runs.csv\n", rows.size(),
                   wall, ma->cfg.out_dir.c_str());
  });

  struct MergeArgs {
    std::vector<std::string> shard_dirs;
    std::string out_dir;
  };
  auto ga = std::make_shared<MergeArgs>();
  CLI::App* merge = app.add_subcommand(
      "montecarlo-merge", "join the shards of `navsim montecarlo --shard I/N` into the report one unsharded run writes");
  merge->add_option("shards", ga->shard_dirs, "the shards' output directories (all N)")->required();
  merge->add_option("--out", ga->out_dir, "output directory")->required();
  merge->callback([ga] {
    const std::size_t n = merge_montecarlo_shards(ga->shard_dirs, ga->out_dir);
    std::fprintf(stderr, "navsim montecarlo-merge: %zu shards, %zu runs -> %s/summary.{json,md}, runs.csv\n",
                 ga->shard_dirs.size(), n, ga->out_dir.c_str());
  });
}

}  // namespace sim
