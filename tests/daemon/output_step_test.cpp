// SPDX-License-Identifier: Apache-2.0
// The NMEA composed per navigation step and its passage between the threads: chunks never split
// a sentence, lose no byte, and carry the refusals; StepOutputs composes each output on its own.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "daemon/core/nmea_chunk.hpp"
#include "daemon/output/step_outputs.hpp"

namespace navd {
namespace {

std::string sentences(int n, char fill) {
  std::string s;
  for (int i = 0; i < n; ++i) s += "$GP" + std::string(70, fill) + "*00\r\n";  // 77 bytes each
  return s;
}

TEST(NmeaChunk, SmallBatchIsOneChunk) {
  std::vector<NmeaChunk> got;
  const std::string text = sentences(3, 'a');
  split_into_chunks(text, 2, 1, 42, [&](const NmeaChunk& c) { got.push_back(c); });
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].view(), text);
  EXPECT_EQ(got[0].output, 2);
  EXPECT_EQ(got[0].refused, 1u);
  EXPECT_EQ(got[0].imu_t_rx_ns, 42);
}

TEST(NmeaChunk, LargeBatchSplitsAtSentenceBoundariesAndLosesNothing) {
  std::vector<NmeaChunk> got;
  const std::string text = sentences(30, 'b');  // 2310 bytes: three chunks
  split_into_chunks(text, 0, 3, 7, [&](const NmeaChunk& c) { got.push_back(c); });
  ASSERT_GE(got.size(), 3u);
  std::string joined;
  std::uint32_t refused = 0;
  for (const NmeaChunk& c : got) {
    ASSERT_GT(c.length, 0);
    EXPECT_EQ(c.view().back(), '\n');  // each chunk ends a sentence
    EXPECT_EQ(c.view().front(), '$');
    joined += c.view();
    refused += c.refused;
  }
  EXPECT_EQ(joined, text);
  EXPECT_EQ(refused, 3u);  // counted once, not per chunk
}

TEST(NmeaChunk, RefusalsWithoutTextStillCross) {
  std::vector<NmeaChunk> got;
  split_into_chunks("", 1, 2, 0, [&](const NmeaChunk& c) { got.push_back(c); });
  ASSERT_EQ(got.size(), 1u);
  EXPECT_EQ(got[0].length, 0);
  EXPECT_EQ(got[0].refused, 2u);
  std::vector<NmeaChunk> none;
  split_into_chunks("", 1, 0, 0, [&](const NmeaChunk& c) { none.push_back(c); });
  EXPECT_TRUE(none.empty());
}

NavSnapshot navigating_at(std::int64_t t_ns) {
  NavSnapshot s;
  s.mode = NavMode::dead_reckoning;
  s.solution.phase = nav::AlignPhase::Navigating;
  s.solution.rpy_rad = nav::Vec3(0, 0, M_PI / 2);
  s.solution.t.ns = t_ns;
  return s;
}

TEST(StepOutputs, EachOutputKeepsItsOwnScheduleAndARefusedOneComposesNothing) {
  NmeaOutputOptions fast, slow, broken;
  fast.sentences = {{"HDT", 10.0, "HE"}};
  slow.sentences = {{"HDT", 1.0, "IN"}};
  broken.sentences = {{"XYZ", 1.0, "IN"}};
  StepOutputs steps({fast, broken, slow});
  ASSERT_EQ(steps.size(), 3u);
  std::vector<int> count(3, 0);
  std::string first_fast;
  for (int k = 0; k <= 200; ++k) {  // 2 s at 100 Hz
    const NavSnapshot s = navigating_at(1'000'000'000LL + k * 10'000'000LL);
    steps.compose(s, std::nullopt, s.solution.t.ns, [&](std::size_t i, const NmeaBatch& b) {
      ++count[i];
      if (i == 0 && first_fast.empty()) first_fast = b.text;
    });
  }
  // First call only sets the slots; then 10 Hz for 2 s and 1 Hz for 2 s.
  EXPECT_EQ(count[0], 20);
  EXPECT_EQ(count[1], 0);
  EXPECT_EQ(count[2], 2);
  EXPECT_EQ(first_fast.substr(0, 13), "$HEHDT,090.00");
}

TEST(StepOutputs, SameSnapshotsGiveTheSameBytes) {
  NmeaOutputOptions o;  // the default sentence set
  auto run = [&] {
    StepOutputs steps({o});
    std::string out;
    for (int k = 0; k <= 300; ++k) {
      NavSnapshot s = navigating_at(5'000'000'000LL + k * 10'000'000LL);
      s.solution.position.lat_rad = 0.7 + 1e-7 * k;
      s.solution.position.lon_rad = 0.1;
      s.solution.sigma_position_ned_m = nav::Vec3(1.0, 1.0, 2.0);
      steps.compose(s, 1'790'000'000'000'000'000LL + k * 10'000'000LL, s.solution.t.ns + 2'000'000,
                    [&](std::size_t, const NmeaBatch& b) { out += b.text; });
    }
    return out;
  };
  const std::string a = run();
  EXPECT_GT(a.size(), 1000u);
  EXPECT_EQ(a, run());
}

}  // namespace
}  // namespace navd
