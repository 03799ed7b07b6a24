// SPDX-License-Identifier: Apache-2.0
#include "sim/montecarlo_report.hpp"

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <stdexcept>

#include "sim/montecarlo_summary.hpp"
#include "sim/report_csv.hpp"
#include "sim/report_gnuplot.hpp"
#include "sim/report_json.hpp"
#include "sim/report_markdown.hpp"

namespace sim {

namespace fs = std::filesystem;

void write_montecarlo_report(const std::string& dir, const MonteCarloDescription& d, std::vector<MonteCarloRow> rows) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create the directory: " + ec.message());
  sort_rows(d, rows);
  write_description_json(dir + "/montecarlo.json", d);
  write_runs_csv(dir + "/runs.csv", rows);
  const std::vector<TrajectorySummary> summaries = summarize(d, rows);
  if (d.shard.count > 1) {
    write_summary_json(dir + "/partial_summary.json", summaries);
    return;
  }
  write_summary_json(dir + "/summary.json", summaries);
  write_summary_markdown(dir + "/summary.md", d, summaries);
  write_montecarlo_plots(dir, d);
}

namespace {

/// The description with the shard left out: what every shard of one run shares.
MonteCarloDescription whole(MonteCarloDescription d) {
  d.shard = {};
  return d;
}

std::string describe_difference(const MonteCarloDescription& a, const MonteCarloDescription& b) {
  if (a.set != b.set) return "test set " + std::to_string(a.set) + " vs " + std::to_string(b.set);
  if (a.runs != b.runs) return "runs per trajectory " + std::to_string(a.runs) + " vs " + std::to_string(b.runs);
  if (a.seed != b.seed) return "master seed " + std::to_string(a.seed) + " vs " + std::to_string(b.seed);
  if (a.trajectories != b.trajectories) return "trajectories differ";
  if (a.scenario != b.scenario) return "scenario '" + a.scenario + "' vs '" + b.scenario + "'";
  if (a.duration_s != b.duration_s) return "duration per run differs";
  return "GNSS options differ";
}

/// Checks one shard's rows against the run; adds the global index of each to `seen`.
void check_rows(const std::string& where, const MonteCarloDescription& d, const std::vector<MonteCarloRow>& rows,
                std::set<std::size_t>& seen) {
  for (const MonteCarloRow& r : rows) {
    const auto t = std::find(d.trajectories.begin(), d.trajectories.end(), r.trajectory);
    if (t == d.trajectories.end()) throw std::runtime_error(where + ": trajectory '" + r.trajectory + "' is not in the run");
    const std::string id = r.trajectory + " run " + std::to_string(r.run);
    if (r.run >= d.runs)
      throw std::runtime_error(where + ": " + id + " is beyond the " + std::to_string(d.runs) + " runs per trajectory");
    const std::size_t global = static_cast<std::size_t>(t - d.trajectories.begin()) * static_cast<std::size_t>(d.runs) +
                               static_cast<std::size_t>(r.run);
    if (!in_shard(global, d.shard)) throw std::runtime_error(where + ": " + id + " does not belong to shard " + to_string(d.shard));
    if (r.seed != montecarlo_run_seed(d.seed, r.trajectory, r.run))
      throw std::runtime_error(where + ": " + id + " has seed " + std::to_string(r.seed) + ", not the one of master seed " +
                               std::to_string(d.seed));
    if (!seen.insert(global).second) throw std::runtime_error(where + ": " + id + " appears twice");
  }
}

}  // namespace

std::size_t merge_montecarlo_shards(const std::vector<std::string>& shard_dirs, const std::string& out_dir) {
  if (shard_dirs.empty()) throw std::runtime_error("no shard directories given");
  std::error_code out_ec;
  const fs::path out = fs::weakly_canonical(out_dir, out_ec);
  std::map<int, std::string> dir_of_shard;
  std::optional<MonteCarloDescription> run;
  std::vector<MonteCarloRow> rows;
  std::set<std::size_t> seen;
  for (const std::string& dir : shard_dirs) {
    std::error_code ec;
    if (!out_ec && fs::weakly_canonical(dir, ec) == out && !ec)
      throw std::runtime_error(dir + ": --out must not be one of the shard directories (it would overwrite its runs.csv)");
    const MonteCarloDescription d = read_description_json(dir + "/montecarlo.json");
    if (!run) run = d;
    if (whole(d) != whole(*run))
      throw std::runtime_error(dir + ": not a shard of the same run as " + shard_dirs.front() + " (" +
                               describe_difference(d, *run) + ")");
    if (d.shard.count != run->shard.count)
      throw std::runtime_error(dir + ": shard " + to_string(d.shard) + " but " + shard_dirs.front() + " is shard " +
                               to_string(run->shard));
    if (const auto [it, fresh] = dir_of_shard.emplace(d.shard.index, dir); !fresh)
      throw std::runtime_error(dir + ": shard " + to_string(d.shard) + " again (also in " + it->second + ")");
    const std::string csv = dir + "/runs.csv";
    std::vector<MonteCarloRow> shard_rows = read_runs_csv(csv);
    check_rows(csv, d, shard_rows, seen);
    rows.insert(rows.end(), std::make_move_iterator(shard_rows.begin()), std::make_move_iterator(shard_rows.end()));
  }
  std::string missing;
  for (int i = 1; i <= run->shard.count; ++i)
    if (!dir_of_shard.count(i)) missing += (missing.empty() ? "" : ", ") + std::to_string(i);
  if (!missing.empty())
    throw std::runtime_error("shard(s) " + missing + " of " + std::to_string(run->shard.count) + " missing");
  const std::size_t expected = static_cast<std::size_t>(run->runs) * run->trajectories.size();
  if (rows.size() != expected)
    throw std::runtime_error("the shards hold " + std::to_string(rows.size()) + " runs, the run has " +
                             std::to_string(expected) + " (a shard's runs.csv is incomplete)");
  write_montecarlo_report(out_dir, whole(*run), std::move(rows));
  return expected;
}

}  // namespace sim
