// SPDX-License-Identifier: Apache-2.0
// KvhParser's step() interface (drivers/common/README.md "The parser
// interface"): what each step returns, what message() holds, and how it is
// counted -- the same contract as the NMEA, DVL and Keller parsers.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <variant>
#include <vector>

#include "kvh_test_util.hpp"

using namespace drivers;
using namespace drivers::kvh;
using kvh_test::append;
using kvh_test::encode;
using kvh_test::make_raw;

namespace {

struct Step {
  FrameResult r;
  KvhMessage m;  // message() after a good step
};

// Steps over the whole stream by hand; every step must consume 1..rest bytes.
std::vector<Step> step_all(KvhParser& p, std::span<const std::uint8_t> in, MonoTimeNs t) {
  std::vector<Step> out;
  while (!in.empty()) {
    const FrameResult r = p.step(in, t);
    EXPECT_GT(r.consumed, 0u);
    EXPECT_LE(r.consumed, in.size());
    if (r.consumed == 0 || r.consumed > in.size()) break;
    out.push_back({r, r.status == FrameStatus::good ? p.message() : KvhMessage{}});
    in = in.subspan(r.consumed);
  }
  return out;
}

std::vector<Step> goods(const std::vector<Step>& steps) {
  std::vector<Step> g;
  for (const Step& s : steps)
    if (s.r.status == FrameStatus::good) g.push_back(s);
  return g;
}

}  // namespace

TEST(KvhParserStep, MessagesAndRejectsOfAMixedStream) {
  std::vector<std::uint8_t> s{0x01, 0x02};  // bytes without a header
  std::uint8_t bit[16];
  append(s, std::span(bit, kvh_encode_bit(KvhBitKind::aa, {}, bit)));
  append(s, encode(make_raw(KvhFormat::A, 1)));
  auto corrupt = encode(make_raw(KvhFormat::A, 2));
  corrupt[12] ^= 0x01;  // a gyro bit: the CRC fails
  append(s, corrupt);
  append(s, encode(make_raw(KvhFormat::A, 3)));

  KvhParser p;
  const auto steps = step_all(p, s, 77);
  const auto g = goods(steps);
  ASSERT_EQ(g.size(), 3u);
  ASSERT_TRUE(std::holds_alternative<KvhBitMessage>(g[0].m));
  EXPECT_EQ(std::get<KvhBitMessage>(g[0].m).length, kKvhLenBitAA);
  EXPECT_EQ(std::get<KvhBitMessage>(g[0].m).t_rx_ns, 77);
  ASSERT_TRUE(std::holds_alternative<KvhSample>(g[1].m));
  EXPECT_EQ(g[1].r.consumed, kKvhLenA);  // the frame was whole in the span: exactly its bytes
  EXPECT_EQ(std::get<KvhSample>(g[1].m).raw.seq, 1);
  EXPECT_EQ(std::get<KvhSample>(g[1].m).t_rx_ns, 77);
  ASSERT_TRUE(std::holds_alternative<KvhSample>(g[2].m));
  EXPECT_EQ(std::get<KvhSample>(g[2].m).raw.seq, 3);
  EXPECT_EQ(std::get<KvhSample>(g[2].m).lost_before, 1u);

  EXPECT_EQ(steps.front().r.status, FrameStatus::bad);
  EXPECT_EQ(steps.front().r.reason, RejectReason::garbage);
  std::size_t checksum_steps = 0;
  for (const Step& st : steps) checksum_steps += st.r.reason == RejectReason::bad_checksum;
  EXPECT_EQ(checksum_steps, 1u);

  const RejectCounters& c = p.counters();
  EXPECT_EQ(&c, &p.stats().rejects);
  EXPECT_EQ(c.good(), 2u);  // samples only
  EXPECT_EQ(c.count(RejectReason::unsupported), 1u);  // the BIT message
  EXPECT_EQ(c.count(RejectReason::bad_checksum), 1u);
  // The bytes skipped after the bad CRC belong to the same event: garbage only once, for the lead-in.
  EXPECT_EQ(c.count(RejectReason::garbage), 1u);
  EXPECT_EQ(p.stats().bytes_in, s.size());
  EXPECT_EQ(p.stats().bytes_skipped, 2u + kKvhLenA);
}

TEST(KvhParserStep, RejectedContentIsABadStepOverTheWholeFrame) {
  auto raw = make_raw(KvhFormat::B, 4);
  raw.accel[2] = std::numeric_limits<float>::infinity();
  const auto frame = encode(raw);
  KvhConfig cfg;
  cfg.format = KvhFormat::B;
  KvhParser p(cfg);
  const FrameResult r = p.step(frame, 5);
  EXPECT_EQ(r.status, FrameStatus::bad);
  EXPECT_EQ(r.reason, RejectReason::implausible_value);
  EXPECT_EQ(r.consumed, kKvhLenB);
  EXPECT_TRUE(std::holds_alternative<std::monostate>(p.message()));
  EXPECT_EQ(p.counters().count(RejectReason::implausible_value), 1u);
  EXPECT_EQ(p.counters().good(), 0u);
}

TEST(KvhParserStep, FeedPassesWhatStepFinds) {
  std::vector<std::uint8_t> s;
  for (std::uint8_t q = 0; q < 5; ++q) append(s, encode(make_raw(KvhFormat::C, q)));
  std::uint8_t bit[16];
  append(s, std::span(bit, kvh_encode_bit(KvhBitKind::ab, {}, bit)));
  KvhConfig cfg;
  cfg.format = KvhFormat::C;
  KvhParser by_step(cfg), by_feed(cfg);
  const auto g = goods(step_all(by_step, s, 9));
  std::vector<KvhMessage> fed;
  by_feed.feed({s, 9}, [&](const KvhMessage& m) { fed.push_back(m); });
  ASSERT_EQ(fed.size(), g.size());
  ASSERT_EQ(fed.size(), 6u);
  for (std::size_t i = 0; i < fed.size(); ++i) EXPECT_EQ(fed[i].index(), g[i].m.index()) << i;
  EXPECT_EQ(by_feed.counters().good(), by_step.counters().good());
}

TEST(KvhParserStep, ResetForgetsTheSequenceFinishDoesNot) {
  KvhParser p;
  p.feed({encode(make_raw(KvhFormat::A, 10)), 0}, [](const KvhMessage&) {});
  p.finish();
  std::uint32_t lost = 99;
  p.feed({encode(make_raw(KvhFormat::A, 12)), 0},
         [&](const KvhMessage& m) { lost = std::get<KvhSample>(m).lost_before; });
  EXPECT_EQ(lost, 1u);  // finish() kept the history
  p.reset();
  EXPECT_TRUE(std::holds_alternative<std::monostate>(p.message()));
  p.feed({encode(make_raw(KvhFormat::A, 20)), 0},
         [&](const KvhMessage& m) { lost = std::get<KvhSample>(m).lost_before; });
  EXPECT_EQ(lost, 0u);  // reset() started over
}
