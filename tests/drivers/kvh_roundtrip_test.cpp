// SPDX-License-Identifier: Apache-2.0
// KVH encoder/decoder property tests: random valid messages (fixed seeds),
// random chunking, random garbage between frames; plus "no allocation per message".
#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <random>

#include "tests/common/counting_new.hpp"
#include "drivers/kvh/kvh_convert.hpp"
#include "kvh_test_util.hpp"

using namespace drivers;
using namespace drivers::kvh;
using kvh_test::append;
using kvh_test::encode;
using kvh_test::Recorder;


namespace {

KvhRawFrame random_raw(std::mt19937& rng, KvhFormat f, std::uint8_t seq) {
  std::uniform_real_distribution<float> gyro(-0.008f, 0.008f);  // delta rad at 1 kHz
  std::uniform_real_distribution<float> acc(-10.0f, 10.0f);     // g
  KvhRawFrame r;
  r.format = f;
  for (auto& g : r.gyro) g = gyro(rng);
  for (auto& a : r.accel) a = acc(rng);
  r.status = static_cast<std::uint8_t>(rng() & 0x77);
  r.seq = seq;
  r.temperature = static_cast<std::int16_t>(static_cast<int>(rng() % 200) - 50);
  r.timestamp_us = static_cast<std::uint32_t>(rng());
  r.aux = acc(rng);
  return r;
}

class KvhRoundTrip : public ::testing::TestWithParam<std::tuple<KvhFormat, unsigned>> {};

}  // namespace

TEST_P(KvhRoundTrip, RandomFramesRandomChunksRandomGarbage) {
  const auto [f, seed] = GetParam();
  std::mt19937 rng(seed);
  KvhConfig cfg;
  cfg.format = f;
  std::vector<KvhRawFrame> sent;
  std::vector<std::uint8_t> stream;
  std::uint8_t seq = static_cast<std::uint8_t>(rng() % 128);
  for (int i = 0; i < 500; ++i) {
    if (rng() % 8 == 0) {  // garbage without 0xFE cannot hide or fake a frame
      const int n = static_cast<int>(rng() % 50);
      for (int k = 0; k < n; ++k) stream.push_back(static_cast<std::uint8_t>(rng() % 0xFE));
    }
    sent.push_back(random_raw(rng, f, seq));
    append(stream, encode(sent.back()));
    seq = static_cast<std::uint8_t>((seq + 1 + (rng() % 16 == 0 ? rng() % 5 : 0)) & 0x7F);
  }
  KvhParser p(cfg);
  Recorder sink;
  sink.samples.reserve(sent.size());
  for (std::size_t i = 0; i < stream.size();) {
    const std::size_t n = std::min<std::size_t>(1 + rng() % 97, stream.size() - i);
    p.feed({std::span(stream).subspan(i, n), static_cast<MonoTimeNs>(i)}, sink);
    i += n;
  }
  ASSERT_EQ(sink.samples.size(), sent.size());
  std::uint64_t lost = 0;
  for (std::size_t i = 0; i < sent.size(); ++i) {
    const auto& got = sink.samples[i].raw;
    EXPECT_EQ(got.gyro, sent[i].gyro);
    EXPECT_EQ(got.accel, sent[i].accel);
    EXPECT_EQ(got.status, sent[i].status);
    EXPECT_EQ(got.seq, sent[i].seq);
    if (f != KvhFormat::C) { EXPECT_EQ(got.temperature, sent[i].temperature); }
    if (f == KvhFormat::B) { EXPECT_EQ(got.timestamp_us, sent[i].timestamp_us); }
    if (f == KvhFormat::C) { EXPECT_EQ(got.aux, sent[i].aux); }
    if (i) lost += (sent[i].seq - sent[i - 1].seq - 1) & 0x7F;
  }
  EXPECT_EQ(p.stats().lost_samples, lost);
  EXPECT_EQ(p.stats().rejects.count(RejectReason::bad_checksum), 0u);
}

INSTANTIATE_TEST_SUITE_P(Seeds, KvhRoundTrip,
                         ::testing::Combine(::testing::Values(KvhFormat::A, KvhFormat::B, KvhFormat::C),
                                            ::testing::Values(1u, 42u, 2026u)),
                         [](const auto& info) {
                           return std::string(1, "ABC"[static_cast<int>(std::get<0>(info.param))]) + "_seed" +
                                  std::to_string(std::get<1>(info.param));
                         });

TEST(KvhRoundTripSi, FromSiToSiWithinFloatPrecision) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto gm : {KvhGyroMode::delta, KvhGyroMode::rate})
    for (auto au : {KvhAngleUnit::rad, KvhAngleUnit::deg})
      for (auto am : {KvhAccelMode::g, KvhAccelMode::delta_velocity_mps}) {
        KvhConfig c;
        c.gyro_mode = gm;
        c.angle_unit = au;
        c.accel_mode = am;
        c.data_rate_hz = 200.0;
        for (int i = 0; i < 200; ++i) {
          const std::array<double, 3> dth{u(rng) * 0.05, u(rng) * 0.05, u(rng) * 0.05};
          const std::array<double, 3> dv{u(rng) * 0.4, u(rng) * 0.4, u(rng) * 0.4};
          auto raw = kvh_from_si(dth, dv, c);
          raw.status = kKvhStatusAllGood;
          KvhSample s;
          ASSERT_EQ(kvh_to_si(raw, c, s), RejectReason::none);
          for (int k = 0; k < 3; ++k) {
            EXPECT_NEAR(s.dtheta_rad[k], dth[k], 1e-7 * std::fabs(dth[k]) + 1e-12);
            EXPECT_NEAR(s.dv_mps[k], dv[k], 1e-7 * std::fabs(dv[k]) + 1e-12);
          }
        }
      }
}

TEST(KvhAllocation, NoHeapAllocationWhileParsing) {
  std::mt19937 rng(3);
  std::vector<std::uint8_t> stream;
  for (int i = 0; i < 300; ++i) {
    append(stream, encode(random_raw(rng, KvhFormat::A, static_cast<std::uint8_t>(i & 0x7F))));
    stream.push_back(0xFE);  // a little garbage
  }
  long n = 0;
  KvhParser p;
  const std::uint64_t before = test_support::heap_allocations();
  for (std::size_t i = 0; i < stream.size(); i += 13)
    p.feed({std::span(stream).subspan(i, std::min<std::size_t>(13, stream.size() - i)), 0},
           [&](const KvhMessage& m) { n += std::holds_alternative<KvhSample>(m); });
  const std::uint64_t allocations = test_support::heap_allocations() - before;
  EXPECT_EQ(n, 300);
  EXPECT_EQ(allocations, 0u);
}
