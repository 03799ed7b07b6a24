// SPDX-License-Identifier: Apache-2.0
// The Monte Carlo records and their writers: sharding plan, runs.csv round trip, statistics,
// gnuplot columns by name, and the merge's checks (on hand-made rows, no simulation).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>
#include <unistd.h>

#include "sim/montecarlo.hpp"
#include "sim/montecarlo_records.hpp"
#include "sim/montecarlo_report.hpp"
#include "sim/montecarlo_summary.hpp"
#include "sim/report_csv.hpp"
#include "sim/report_gnuplot.hpp"
#include "sim/report_json.hpp"

#include "tests/common/read_file.hpp"
#include "tests/common/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

using test_support::read_file;
struct TempDir : test_support::TempDir {
  TempDir() : test_support::TempDir("navsim_montecarlo_report") {}
};

void write_all(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

sim::MonteCarloDescription description(int runs, sim::MonteCarloShard shard = {}) {
  sim::MonteCarloDescription d;
  d.set = 2;
  d.runs = runs;
  d.seed = 9;
  d.trajectories = {"traj01", "traj03"};
  d.scenario = "test";
  d.duration_s = 60;
  d.shard = shard;
  return d;
}

/// Hand-made rows with awkward doubles (no short decimal form) and both convergence outcomes.
std::vector<sim::MonteCarloRow> rows(const sim::MonteCarloDescription& d) {
  std::vector<sim::MonteCarloRow> out;
  for (const std::string& t : d.trajectories)
    for (int k = 0; k < d.runs; ++k) {
      sim::MonteCarloRow r;
      r.trajectory = t;
      r.run = k;
      r.seed = sim::montecarlo_run_seed(d.seed, t, k);
      const double x = 1.0 / (3.0 + k) + (t == "traj03" ? 1e-9 : 0.0);
      r.misalignment_true_deg = sim::Vec3(x, -2 * x, 3.1);
      r.misalignment_est_deg = sim::Vec3(x + 0.1, -2 * x - 1e-300, 3.1 + std::sqrt(2.0));
      r.misalignment_sigma_deg = sim::Vec3(0.1 * x, 0.2, 5e-324);
      r.misalignment_error_norm_deg = std::hypot(0.1, std::sqrt(2.0));
      r.scale_factor_true = 0.07;
      r.scale_factor_est = 0.07 + x / 1000;
      r.scale_factor_sigma = 1e-3 * x;
      r.scale_factor_error = r.scale_factor_est - r.scale_factor_true;
      r.converged = k % 2 == 0;
      r.ever_converged = k % 3 != 2;
      if (r.ever_converged) r.convergence_time_s = 400.0 / 3.0 + k;
      r.distance_m = 1234.5678901234567;
      r.duration_s = 60.000000000000007;
      r.final_horizontal_error_m = 0.1 + 0.2;
      out.push_back(r);
    }
  return out;
}

void expect_same(const sim::MonteCarloRow& a, const sim::MonteCarloRow& b) {
  EXPECT_EQ(a.trajectory, b.trajectory);
  EXPECT_EQ(a.run, b.run);
  EXPECT_EQ(a.seed, b.seed);
  EXPECT_EQ(a.misalignment_true_deg, b.misalignment_true_deg);  // exact: no rounding in runs.csv
  EXPECT_EQ(a.misalignment_est_deg, b.misalignment_est_deg);
  EXPECT_EQ(a.misalignment_sigma_deg, b.misalignment_sigma_deg);
  EXPECT_EQ(a.misalignment_error_norm_deg, b.misalignment_error_norm_deg);
  EXPECT_EQ(a.scale_factor_true, b.scale_factor_true);
  EXPECT_EQ(a.scale_factor_est, b.scale_factor_est);
  EXPECT_EQ(a.scale_factor_sigma, b.scale_factor_sigma);
  EXPECT_EQ(a.scale_factor_error, b.scale_factor_error);
  EXPECT_EQ(a.converged, b.converged);
  EXPECT_EQ(a.ever_converged, b.ever_converged);
  EXPECT_EQ(a.convergence_time_s, b.convergence_time_s);
  EXPECT_EQ(a.distance_m, b.distance_m);
  EXPECT_EQ(a.duration_s, b.duration_s);
  EXPECT_EQ(a.final_horizontal_error_m, b.final_horizontal_error_m);
}

TEST(MonteCarloShard, ParsesIOfN) {
  EXPECT_EQ(sim::parse_shard("1/1"), (sim::MonteCarloShard{1, 1}));
  EXPECT_EQ(sim::parse_shard("7/64"), (sim::MonteCarloShard{7, 64}));
  for (const char* bad : {"", "3", "0/3", "4/3", "1/0", "-1/3", "1/3x", "a/b", "1//3", " 1/3", "1/99999999999"})
    EXPECT_THROW(sim::parse_shard(bad), std::invalid_argument) << bad;
  EXPECT_EQ(sim::to_string(sim::MonteCarloShard{2, 5}), "2/5");
}

// Any N, including more shards than runs, splits the plan into disjoint parts whose union, in
// global order, is the unsharded plan.
TEST(MonteCarloShard, ShardsPartitionThePlan) {
  sim::MonteCarloConfig whole;
  whole.runs = 4;
  const std::vector<sim::MonteCarloRunId> all = sim::shard_runs(whole);
  ASSERT_EQ(all.size(), 12u);
  EXPECT_EQ(all[5].trajectory, "traj02");
  EXPECT_EQ(all[5].run, 1);
  for (const int n : {1, 2, 3, 5, 12, 13}) {
    std::set<std::pair<std::string, int>> seen;
    for (int i = 1; i <= n; ++i) {
      sim::MonteCarloConfig c = whole;
      c.shard = {i, n};
      for (const sim::MonteCarloRunId& id : sim::shard_runs(c))
        EXPECT_TRUE(seen.insert({id.trajectory, id.run}).second) << id.trajectory << " " << id.run << " twice, N " << n;
    }
    EXPECT_EQ(seen.size(), all.size()) << "N " << n;
  }
}

TEST(RunsCsv, RoundTripsEveryDoubleExactly) {
  TempDir tmp;
  ASSERT_FALSE(tmp.path().empty());
  const std::vector<sim::MonteCarloRow> in = rows(description(3));
  sim::write_runs_csv(tmp.path() + "/runs.csv", in);
  const std::vector<sim::MonteCarloRow> out = sim::read_runs_csv(tmp.path() + "/runs.csv");
  ASSERT_EQ(out.size(), in.size());
  for (std::size_t i = 0; i < in.size(); ++i) expect_same(in[i], out[i]);
}

TEST(RunsCsv, RejectsWhatItDidNotWrite) {
  TempDir tmp;
  ASSERT_FALSE(tmp.path().empty());
  const std::string p = tmp.path() + "/runs.csv";
  sim::write_runs_csv(p, rows(description(1)));
  const std::string good = read_file(p);
  const std::string header = good.substr(0, good.find('\n') + 1);
  const std::string line = good.substr(header.size(), good.find('\n', header.size()) + 1 - header.size());
  auto with = [&](const std::string& text) {
    write_all(p, text);
    return error_of([&] { sim::read_runs_csv(p); });
  };
  EXPECT_NE(with("t,run\n" + line).find(":1: not the runs.csv header"), std::string::npos);
  EXPECT_NE(with(header + "traj01,0,1\n").find(":2: 3 fields"), std::string::npos);
  std::string garbled = line;
  garbled.replace(garbled.find(",0.07,"), 6, ",0.07x,");
  EXPECT_NE(with(header + garbled).find("scale_factor_true '0.07x': not a number"), std::string::npos);
  EXPECT_NE(with("").find("empty"), std::string::npos);
  EXPECT_NE(error_of([&] { sim::read_runs_csv(tmp.path() + "/none.csv"); }).find("cannot read"), std::string::npos);
  std::vector<sim::MonteCarloRow> comma = rows(description(1));
  comma[0].trajectory = "a,b";
  EXPECT_NE(error_of([&] { sim::write_runs_csv(p, comma); }).find("CSV separator"), std::string::npos);
}

TEST(MonteCarloSummary, StatisticsAndConvergenceCounts) {
  const sim::Stats s = sim::stats({1, 2, 3, 4});
  EXPECT_DOUBLE_EQ(s.mean, 2.5);
  EXPECT_DOUBLE_EQ(s.std, std::sqrt(5.0 / 3.0));  // sample std (n - 1)
  EXPECT_DOUBLE_EQ(s.rms, std::sqrt(7.5));
  EXPECT_EQ(s.min, 1);
  EXPECT_EQ(s.max, 4);
  EXPECT_EQ(sim::stats({}).n, 0);

  const sim::MonteCarloDescription d = description(6);
  const std::vector<sim::TrajectorySummary> t = sim::summarize(d, rows(d));
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[1].trajectory, "traj03");
  EXPECT_EQ(t[0].runs, 6);
  EXPECT_EQ(t[0].converged_runs, 3);       // runs 0, 2, 4
  EXPECT_EQ(t[0].ever_converged_runs, 4);  // all but runs 2 and 5
  // First-convergence times of the runs converged at the end (0 and 4; run 2 never converged).
  EXPECT_EQ(t[0].convergence_time_s.n, 2);
  EXPECT_DOUBLE_EQ(t[0].convergence_time_s.mean, 400.0 / 3.0 + 2.0);
  EXPECT_NEAR(t[0].angle_error_deg[0].mean, 0.1, 1e-12);
}

// The plot expressions name their columns through the header, so a reordered header moves them.
TEST(MonteCarloPlots, ColumnsComeFromTheHeader) {
  const std::string gp = sim::montecarlo_gnuplot_script(description(2));
  const auto col = [](const char* n) { return "$" + std::to_string(sim::runs_csv_column_number(n)); };
  EXPECT_NE(gp.find(col("alpha_est_deg") + "-" + col("alpha_true_deg")), std::string::npos) << gp;
  EXPECT_NE(gp.find(col("gamma_est_deg") + "-" + col("gamma_true_deg")), std::string::npos) << gp;
  EXPECT_NE(gp.find(col("scale_factor_est") + "-" + col("scale_factor_true")), std::string::npos) << gp;
  EXPECT_NE(gp.find("? " + col("misalignment_error_norm_deg") + " :"), std::string::npos) << gp;
  EXPECT_NE(gp.find("strcol(" + std::to_string(sim::runs_csv_column_number("trajectory")) + ") eq 'traj03'"),
            std::string::npos);
  EXPECT_EQ(sim::runs_csv_columns()[sim::runs_csv_column_number("run") - 1], "run");
  EXPECT_THROW(sim::runs_csv_column_number("no_such_column"), std::logic_error);
  EXPECT_NE(gp.find("'runs.csv'"), std::string::npos);  // file names relative to the output directory
  EXPECT_EQ(gp.find("/runs.csv"), std::string::npos);
}

// Shards written from hand-made rows merge into the report of the rows written at once.
TEST(MonteCarloMerge, JoinsShardsAndChecksThem) {
  TempDir tmp;
  ASSERT_FALSE(tmp.path().empty());
  const std::string d = tmp.path();
  const std::vector<sim::MonteCarloRow> all = rows(description(5));
  auto write_shards = [&](const std::string& prefix, int n) {
    std::vector<std::string> dirs;
    for (int i = 1; i <= n; ++i) {
      const sim::MonteCarloDescription sd = description(5, {i, n});
      std::vector<sim::MonteCarloRow> part;
      for (std::size_t g = 0; g < all.size(); ++g)
        if (sim::in_shard(g, sd.shard)) part.push_back(all[g]);
      dirs.push_back(d + "/" + prefix + std::to_string(i));
      sim::write_montecarlo_report(dirs.back(), sd, part);
    }
    return dirs;
  };
  const sim::MonteCarloDescription whole = description(5);
  std::vector<sim::MonteCarloRow> reversed(all.rbegin(), all.rend());  // the writer sorts
  sim::write_montecarlo_report(d + "/whole", whole, reversed);
  const std::vector<std::string> shards = write_shards("s", 4);
  EXPECT_EQ(sim::merge_montecarlo_shards(shards, d + "/merged"), all.size());
  for (const char* f : {"montecarlo.json", "runs.csv", "summary.json", "summary.md", "plots.gp"})
    EXPECT_TRUE(read_file(d + "/whole/" + std::string(f)) == read_file(d + "/merged/" + std::string(f))) << f;
  EXPECT_EQ(sim::read_description_json(d + "/merged/montecarlo.json"), whole);

  // A shard of another run (other master seed).
  const std::string other = d + "/other";
  sim::MonteCarloDescription od = description(5, {2, 4});
  od.seed = 10;
  sim::write_montecarlo_report(other, od, {});
  EXPECT_NE(error_of([&] { sim::merge_montecarlo_shards({shards[0], other, shards[2], shards[3]}, d + "/m"); })
                .find("not a shard of the same run"),
            std::string::npos);
  // A different shard count.
  const std::vector<std::string> thirds = write_shards("t", 3);
  EXPECT_NE(error_of([&] { sim::merge_montecarlo_shards({shards[0], thirds[1]}, d + "/m"); }).find("but"),
            std::string::npos);
  // A run whose seed is not the one of its index.
  std::string csv = read_file(shards[1] + "/runs.csv");
  const std::string seed = std::to_string(sim::montecarlo_run_seed(9, "traj01", 1));
  csv.replace(csv.find(seed), seed.size(), "12345");
  write_all(shards[1] + "/runs.csv", csv);
  EXPECT_NE(error_of([&] { sim::merge_montecarlo_shards(shards, d + "/m"); }).find("traj01 run 1 has seed 12345"),
            std::string::npos);
  // A run in the wrong shard, a missing run.
  write_all(shards[1] + "/runs.csv", read_file(shards[0] + "/runs.csv"));
  EXPECT_NE(error_of([&] { sim::merge_montecarlo_shards(shards, d + "/m"); }).find("does not belong to shard 2/4"),
            std::string::npos);
  const std::string header = csv.substr(0, csv.find('\n') + 1);
  write_all(shards[1] + "/runs.csv", header);
  EXPECT_NE(error_of([&] { sim::merge_montecarlo_shards(shards, d + "/m"); }).find("incomplete"), std::string::npos);
  EXPECT_FALSE(fs::exists(d + "/m"));
}

}  // namespace
