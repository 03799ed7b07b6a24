// SPDX-License-Identifier: Apache-2.0
// `navsim montecarlo --shard I/N` + `navsim montecarlo-merge`: the shards of a run, merged, give
// the bytes one unsharded run writes (the batch engines of docs/results.md rely on it).
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <sstream>
#include <string>
#include <unistd.h>

#include "tests/common/read_file.hpp"
#include "tests/common/temp_dir.hpp"

namespace fs = std::filesystem;

namespace {

using test_support::read_file;
struct TempDir : test_support::TempDir {
  TempDir() : test_support::TempDir("navsim_montecarlo_shard") {}
};

std::set<std::string> file_names(const fs::path& dir) {
  std::set<std::string> names;
  for (const auto& e : fs::directory_iterator(dir)) names.insert(e.path().filename().string());
  return names;
}

/// Runs navsim with the arguments; returns the exit status, stderr into *err.
int navsim(const std::string& args, const std::string& err_file, std::string* err = nullptr) {
  const std::string cmd = std::string(NAVSIM_EXE) + " " + args + " 2> '" + err_file + "'";
  const int rc = std::system(cmd.c_str());
  if (err) *err = read_file(err_file);
  return rc;
}

// 12 runs (4 per trajectory) of 30 s each: short enough for a test, long enough for the filter
// to move every estimate away from its start, so every column carries run-specific digits.
const std::string kRun = "montecarlo --set 1 --runs 4 --duration-s 30 --threads 2 --quiet --seed 5";

TEST(MonteCarloShards, MergeOfThreeShardsIsByteIdenticalToOneRun) {
  TempDir tmp;
  ASSERT_FALSE(tmp.path().empty());
  const std::string d = tmp.path(), log = d + "/stderr.txt";
  ASSERT_EQ(navsim(kRun + " --out '" + d + "/whole'", log), 0) << read_file(log);
  // Shards written in an order other than their index, merged in yet another.
  for (const int i : {3, 1, 2})
    ASSERT_EQ(navsim(kRun + " --shard " + std::to_string(i) + "/3 --out '" + d + "/shard" + std::to_string(i) + "'", log), 0)
        << read_file(log);
  for (const int i : {1, 2, 3}) {
    EXPECT_TRUE(fs::exists(d + "/shard" + std::to_string(i) + "/partial_summary.json"));
    EXPECT_FALSE(fs::exists(d + "/shard" + std::to_string(i) + "/summary.json"));  // a shard is not the run
  }
  ASSERT_EQ(navsim("montecarlo-merge '" + d + "/shard2' '" + d + "/shard3' '" + d + "/shard1' --out '" + d + "/merged'", log),
            0)
      << read_file(log);

  const std::set<std::string> whole = file_names(d + "/whole");
  for (const char* f : {"montecarlo.json", "runs.csv", "summary.json", "summary.md", "plots.gp"})
    EXPECT_TRUE(whole.count(f)) << f;
  EXPECT_EQ(file_names(d + "/merged"), whole);
  for (const std::string& f : whole)  // PNGs too, when gnuplot drew them
    EXPECT_TRUE(read_file(d + "/whole/" + f) == read_file(d + "/merged/" + f)) << f << " differs";

  // 12 runs + header, each run in exactly one shard.
  std::istringstream csv(read_file(d + "/whole/runs.csv"));
  std::size_t lines = 0;
  for (std::string l; std::getline(csv, l);) ++lines;
  EXPECT_EQ(lines, 13u);
  std::size_t shard_lines = 0;
  for (const int i : {1, 2, 3}) {
    std::istringstream s(read_file(d + "/shard" + std::to_string(i) + "/runs.csv"));
    for (std::string l; std::getline(s, l);) ++shard_lines;
  }
  EXPECT_EQ(shard_lines, 12u + 3u);
}

TEST(MonteCarloShards, GnuParallelShardsMergeByteIdenticalToOneRun) {
  // The batch engine docs/results.md names, for real: GNU parallel (Debian's `parallel`,
  // installed by scripts/setup-deps.sh) runs the shards as separate processes in any order,
  // two at a time; their merge is the one run, byte for byte.
  ASSERT_EQ(std::system("command -v parallel >/dev/null 2>&1"), 0)
      << "GNU parallel is not installed (scripts/setup-deps.sh installs Debian's parallel)";
  TempDir tmp;
  ASSERT_FALSE(tmp.path().empty());
  const std::string d = tmp.path(), log = d + "/stderr.txt";
  const std::string single = "montecarlo --set 1 --runs 2 --duration-s 20 --threads 1 --quiet --seed 9";
  ASSERT_EQ(navsim(single + " --out '" + d + "/whole'", log), 0) << read_file(log);
  const std::string cmd = "parallel --will-cite --halt now,fail=1 -j 2 '" + std::string(NAVSIM_EXE) + " " + single +
                          " --shard {}/4 --out " + d + "/shard{}' ::: 4 2 3 1 2> '" + log + "'";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << read_file(log);
  ASSERT_EQ(navsim("montecarlo-merge '" + d + "/shard1' '" + d + "/shard2' '" + d + "/shard3' '" + d + "/shard4' --out '" +
                       d + "/merged'",
                   log),
            0)
      << read_file(log);
  const std::set<std::string> whole = file_names(d + "/whole");
  EXPECT_EQ(file_names(d + "/merged"), whole);
  for (const std::string& f : whole)
    EXPECT_TRUE(read_file(d + "/whole/" + f) == read_file(d + "/merged/" + f)) << f << " differs";
}

TEST(MonteCarloShards, CommandLineRejectsBadShardsAndIncompleteMerges) {
  TempDir tmp;
  ASSERT_FALSE(tmp.path().empty());
  const std::string d = tmp.path(), log = d + "/stderr.txt";
  std::string err;
  EXPECT_NE(navsim(kRun + " --shard 4/3 --out '" + d + "/x'", log, &err), 0);
  EXPECT_NE(err.find("beyond"), std::string::npos) << err;
  EXPECT_NE(navsim(kRun + " --shard 0/3 --out '" + d + "/x'", log, &err), 0);
  EXPECT_NE(navsim(kRun + " --shard 2 --out '" + d + "/x'", log, &err), 0);
  EXPECT_NE(err.find("I/N"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(d + "/x"));

  const std::string two = " --runs 1 --trajectories traj01 --duration-s 10 --quiet";
  ASSERT_EQ(navsim("montecarlo --set 1" + two + " --shard 1/2 --out '" + d + "/a'", log), 0) << read_file(log);
  EXPECT_NE(navsim("montecarlo-merge '" + d + "/a' --out '" + d + "/m'", log, &err), 0);
  EXPECT_NE(err.find("shard(s) 2 of 2 missing"), std::string::npos) << err;
  EXPECT_NE(navsim("montecarlo-merge '" + d + "/a' '" + d + "/a' --out '" + d + "/m'", log, &err), 0);
  EXPECT_NE(err.find("again"), std::string::npos) << err;
  EXPECT_NE(navsim("montecarlo-merge '" + d + "/a' --out '" + d + "/a'", log, &err), 0);
  EXPECT_NE(err.find("must not be one of the shard directories"), std::string::npos) << err;
  EXPECT_NE(navsim("montecarlo-merge '" + d + "/nothing' --out '" + d + "/m'", log, &err), 0);
  EXPECT_NE(err.find("montecarlo.json"), std::string::npos) << err;
  EXPECT_FALSE(fs::exists(d + "/m"));
}

}  // namespace
