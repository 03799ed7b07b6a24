// SPDX-License-Identifier: Apache-2.0
// KVH 1750/1775 framer/parser: table-driven tests (good frames, splits,
// garbage, CRC, truncation, BIT, sequence, status, plausibility).
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string_view>

#include "drivers/common/crc.hpp"
#include "drivers/kvh/kvh_convert.hpp"
#include "drivers/kvh/kvh_wire.hpp"
#include "kvh_test_util.hpp"

using namespace drivers;
using namespace drivers::kvh;
using kvh_test::append;
using kvh_test::encode;
using kvh_test::make_raw;
using kvh_test::Recorder;

namespace {

KvhConfig cfg_for(KvhFormat f) {
  KvhConfig c;
  c.format = f;
  return c;
}

Recorder parse_all(const KvhConfig& cfg, std::span<const std::uint8_t> bytes, std::size_t chunk = 0,
                        KvhStats* stats = nullptr) {
  KvhParser p(cfg);
  Recorder sink;
  if (chunk == 0) chunk = bytes.size() ? bytes.size() : 1;
  for (std::size_t i = 0; i < bytes.size(); i += chunk)
    p.feed({bytes.subspan(i, std::min(chunk, bytes.size() - i)), static_cast<MonoTimeNs>(i)}, sink);
  if (stats) *stats = p.stats();
  return sink;
}

}  // namespace

TEST(KvhCrc, CheckValue) {
  EXPECT_EQ(Crc32Mpeg2::compute(std::string_view("123456789")), 0x0376E6E7u);
}

TEST(KvhWire, LayoutFormatA) {
  auto raw = make_raw(KvhFormat::A, 5);
  raw.gyro[0] = 1.0f;  // 3F 80 00 00
  raw.temperature = -2;
  const auto b = encode(raw);
  ASSERT_EQ(b.size(), 36u);
  EXPECT_EQ((std::vector<std::uint8_t>(b.begin(), b.begin() + 8)),
            (std::vector<std::uint8_t>{0xFE, 0x81, 0xFF, 0x55, 0x3F, 0x80, 0x00, 0x00}));
  EXPECT_EQ(b[28], 0x77);  // status after 6 floats
  EXPECT_EQ(b[29], 5);     // sequence
  EXPECT_EQ(b[30], 0xFF);  // temperature -2, big-endian
  EXPECT_EQ(b[31], 0xFE);
  const std::uint32_t crc = Crc32Mpeg2::compute(std::span(b).first(32));
  EXPECT_EQ(b[32], crc >> 24);
  EXPECT_EQ(b[35], crc & 0xFF);
}

TEST(KvhWire, LayoutFormatsBC) {
  auto rb = make_raw(KvhFormat::B, 9);
  rb.timestamp_us = 0x01020304;
  const auto b = encode(rb);
  ASSERT_EQ(b.size(), 40u);
  EXPECT_EQ(b[3], 0x56);
  EXPECT_EQ((std::vector<std::uint8_t>(b.begin() + 28, b.begin() + 34)),
            (std::vector<std::uint8_t>{1, 2, 3, 4, 0x77, 9}));
  auto rc = make_raw(KvhFormat::C, 7);
  rc.aux = -1.0f;  // BF 80 00 00
  const auto c = encode(rc);
  ASSERT_EQ(c.size(), 38u);
  EXPECT_EQ(c[3], 0x57);
  EXPECT_EQ((std::vector<std::uint8_t>(c.begin() + 28, c.begin() + 34)),
            (std::vector<std::uint8_t>{0xBF, 0x80, 0, 0, 0x77, 7}));
}

// --- good frames, each format ---
struct FormatCase {
  KvhFormat format;
  std::size_t length;
};
class KvhFormats : public ::testing::TestWithParam<FormatCase> {};

TEST_P(KvhFormats, GoodFrameDecodes) {
  const auto [f, len] = GetParam();
  const auto raw = make_raw(f, 4);
  const auto bytes = encode(raw);
  ASSERT_EQ(bytes.size(), len);
  KvhStats st;
  auto sink = parse_all(cfg_for(f), bytes, 0, &st);
  ASSERT_EQ(sink.samples.size(), 1u);
  const auto& s = sink.samples[0];
  EXPECT_EQ(s.raw.seq, 4);
  EXPECT_EQ(s.raw.status, 0x77);
  EXPECT_EQ(s.raw.gyro, raw.gyro);
  EXPECT_EQ(s.raw.accel, raw.accel);
  EXPECT_EQ(s.lost_before, 0u);
  EXPECT_EQ(st.rejects.total_rejected(), 0u);
  if (f == KvhFormat::B) { EXPECT_EQ(s.raw.timestamp_us, 4000u); }
  if (f == KvhFormat::C) {  // seq 4 -> slot 0: temperature
    EXPECT_TRUE(s.has_temperature);
    EXPECT_DOUBLE_EQ(s.temperature, 0.5);
  } else {
    EXPECT_TRUE(s.has_temperature);
    EXPECT_DOUBLE_EQ(s.temperature, 25.0);
  }
}

TEST_P(KvhFormats, EveryTwoWaySplitAndEveryChunkSize) {
  const auto f = GetParam().format;
  std::vector<std::uint8_t> stream;
  for (std::uint8_t q = 0; q < 3; ++q) append(stream, encode(make_raw(f, q)));
  for (std::size_t cut = 0; cut <= stream.size(); ++cut) {
    KvhParser p(cfg_for(f));
    Recorder sink;
    p.feed({std::span(stream).first(cut), 1}, sink);
    p.feed({std::span(stream).subspan(cut), 2}, sink);
    ASSERT_EQ(sink.samples.size(), 3u) << "cut " << cut;
    for (std::uint8_t q = 0; q < 3; ++q) EXPECT_EQ(sink.samples[q].raw.seq, q);
    EXPECT_EQ(p.stats().rejects.total_rejected(), 0u);
  }
  for (std::size_t chunk = 1; chunk <= stream.size(); ++chunk) {
    auto sink = parse_all(cfg_for(f), stream, chunk);
    ASSERT_EQ(sink.samples.size(), 3u) << "chunk " << chunk;
  }
}

TEST_P(KvhFormats, StampIsThatOfTheCompletingChunk) {
  const auto f = GetParam().format;
  const auto b = encode(make_raw(f, 1));
  KvhParser p(cfg_for(f));
  Recorder sink;
  p.feed({std::span(b).first(10), 111}, sink);
  p.feed({std::span(b).subspan(10), 222}, sink);
  ASSERT_EQ(sink.samples.size(), 1u);
  EXPECT_EQ(sink.samples[0].t_rx_ns, 222);
}

TEST_P(KvhFormats, OtherFormatsHeadersAreNotData) {
  const auto f = GetParam().format;
  for (KvhFormat other : {KvhFormat::A, KvhFormat::B, KvhFormat::C}) {
    if (other == f) continue;
    const auto b = encode(make_raw(other, 1));
    auto sink = parse_all(cfg_for(f), b);
    EXPECT_TRUE(sink.samples.empty());
  }
}

INSTANTIATE_TEST_SUITE_P(All, KvhFormats,
                         ::testing::Values(FormatCase{KvhFormat::A, 36}, FormatCase{KvhFormat::B, 40},
                                           FormatCase{KvhFormat::C, 38}),
                         [](const auto& info) { return std::string(1, "ABC"[static_cast<int>(info.param.format)]); });

// --- garbage and resynchronisation ---
TEST(KvhResync, GarbageBeforeBetweenAndAfter) {
  const std::vector<std::uint8_t> garbage{0x00, 0xFE, 0x81, 0x12, 0xFE, 0xFE, 0x81, 0xFF, 0x33, 0x55, 0xAA};
  std::vector<std::uint8_t> s;
  append(s, garbage);
  append(s, encode(make_raw(KvhFormat::A, 1)));
  append(s, garbage);
  append(s, encode(make_raw(KvhFormat::A, 2)));
  append(s, garbage);
  for (std::size_t chunk : {1u, 2u, 3u, 7u, 1000u}) {
    KvhParser p;
    Recorder sink;
    for (std::size_t i = 0; i < s.size(); i += chunk)
      p.feed({std::span(s).subspan(i, std::min(chunk, s.size() - i)), 0}, sink);
    p.finish();
    const KvhStats& st = p.stats();
    EXPECT_EQ(st.bytes_skipped, 3 * garbage.size()) << chunk;  // exact byte accounting
    ASSERT_EQ(sink.samples.size(), 2u) << chunk;
    EXPECT_EQ(sink.samples[1].lost_before, 0u);
    EXPECT_GE(st.rejects.count(RejectReason::garbage), 2u);
    EXPECT_EQ(st.rejects.count(RejectReason::bad_checksum), 0u);
  }
}

TEST(KvhResync, FalseHeaderInsideDataDoesNotLoseNextFrame) {
  // A false header 4..35 bytes before a real frame makes the framer wait for
  // a 36-byte candidate that overlaps the real one; its CRC fails and the
  // real frame behind it must still be found.
  const auto good = encode(make_raw(KvhFormat::A, 3));
  for (std::size_t filler = 0; filler < 40; ++filler) {
    std::vector<std::uint8_t> s{0xFE, 0x81, 0xFF, 0x55};
    s.insert(s.end(), filler, 0x42);
    append(s, good);
    append(s, encode(make_raw(KvhFormat::A, 4)));
    for (std::size_t chunk : {1u, 5u, 36u, 1000u}) {
      KvhStats st;
      auto sink = parse_all({}, s, chunk, &st);
      ASSERT_EQ(sink.samples.size(), 2u) << "filler " << filler << " chunk " << chunk;
      EXPECT_EQ(sink.samples[0].raw.seq, 3);
    }
  }
}

TEST(KvhResync, FrameInsideAFrame) {
  // A real frame's bytes embedded as "data" of a bad candidate: found again.
  auto s = encode(make_raw(KvhFormat::A, 1));
  s.resize(10);  // truncated frame
  append(s, encode(make_raw(KvhFormat::A, 2)));
  KvhStats st;
  auto sink = parse_all({}, s, 0, &st);
  ASSERT_EQ(sink.samples.size(), 1u);
  EXPECT_EQ(sink.samples[0].raw.seq, 2);
  EXPECT_EQ(st.rejects.count(RejectReason::bad_checksum), 1u);
}

TEST(KvhResync, TruncatedAtEndIsHeldNotDelivered) {
  auto s = encode(make_raw(KvhFormat::B, 1));
  s.resize(39);
  KvhStats st;
  auto sink = parse_all(cfg_for(KvhFormat::B), s, 0, &st);
  EXPECT_TRUE(sink.samples.empty());
  EXPECT_EQ(st.rejects.total_rejected(), 0u);
}

TEST(KvhResync, EveryCorruptedByteRejectsOnlyThatFrame) {
  const auto a = encode(make_raw(KvhFormat::A, 1));
  const auto b = encode(make_raw(KvhFormat::A, 2));
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::uint8_t flip : {0x01, 0x80, 0xFF}) {
      auto s = a;
      s[i] ^= flip;
      append(s, b);
      KvhStats st;
      auto sink = parse_all({}, s, 0, &st);
      ASSERT_FALSE(sink.samples.empty()) << "byte " << i;
      EXPECT_EQ(sink.samples.back().raw.seq, 2) << "byte " << i;
      EXPECT_EQ(sink.samples.size(), 1u) << "byte " << i;
      EXPECT_GE(st.rejects.total_rejected(), 1u);
    }
  }
}

// --- built-in-test messages ---
TEST(KvhBit, RecognisedAndNeverData) {
  const std::uint8_t payload[8] = {0xFE, 0x81, 0xFF, 0x55, 1, 2, 3, 4};  // looks like a header inside
  std::vector<std::uint8_t> s;
  std::uint8_t buf[16];
  append(s, std::span(buf, kvh_encode_bit(KvhBitKind::aa, payload, buf)));
  append(s, encode(make_raw(KvhFormat::A, 1)));
  append(s, std::span(buf, kvh_encode_bit(KvhBitKind::ab, payload, buf)));
  append(s, encode(make_raw(KvhFormat::A, 2)));
  for (std::size_t chunk : {1u, 4u, 11u, 1000u}) {
    KvhStats st;
    auto sink = parse_all({}, s, chunk, &st);
    ASSERT_EQ(sink.bits.size(), 2u);
    EXPECT_EQ(sink.bits[0].kind, KvhBitKind::aa);
    EXPECT_EQ(sink.bits[0].length, 11);
    EXPECT_EQ(sink.bits[1].kind, KvhBitKind::ab);
    EXPECT_EQ(sink.bits[1].length, 13);
    ASSERT_EQ(sink.samples.size(), 2u);
    EXPECT_EQ(st.bit_messages, 2u);
    EXPECT_EQ(st.rejects.count(RejectReason::unsupported), 2u);
    EXPECT_EQ(st.rejects.count(RejectReason::bad_checksum), 0u);
  }
}

TEST(KvhBit, BadChecksumRejected) {
  std::uint8_t buf[16];
  const std::size_t n = kvh_encode_bit(KvhBitKind::aa, {}, buf);
  buf[n - 1] ^= 0x01;
  std::vector<std::uint8_t> s(buf, buf + n);
  append(s, encode(make_raw(KvhFormat::A, 1)));
  KvhStats st;
  auto sink = parse_all({}, s, 0, &st);
  EXPECT_TRUE(sink.bits.empty());
  EXPECT_EQ(sink.samples.size(), 1u);
  EXPECT_EQ(st.rejects.count(RejectReason::bad_checksum), 1u);
}

TEST(KvhBit, AbChecksumOnlyWhenConfigured) {
  std::uint8_t buf[16];
  const std::size_t n = kvh_encode_bit(KvhBitKind::ab, {}, buf);
  buf[n - 1] ^= 0x01;
  EXPECT_EQ(parse_all({}, std::span(buf, n)).bits.size(), 1u);
  KvhConfig strict;
  strict.verify_bit_ab_checksum = true;
  EXPECT_EQ(parse_all(strict, std::span(buf, n)).bits.size(), 0u);
}

// --- sequence counter ---
struct SeqCase {
  std::vector<std::uint8_t> seqs;
  std::vector<std::uint32_t> lost;
};
class KvhSequenceGaps : public ::testing::TestWithParam<SeqCase> {};
TEST_P(KvhSequenceGaps, Counted) {
  const auto& c = GetParam();
  std::vector<std::uint8_t> s;
  for (auto q : c.seqs) append(s, encode(make_raw(KvhFormat::A, q)));
  KvhStats st;
  auto sink = parse_all({}, s, 0, &st);
  ASSERT_EQ(sink.samples.size(), c.lost.size());
  std::uint64_t total = 0;
  for (std::size_t i = 0; i < c.lost.size(); ++i) {
    EXPECT_EQ(sink.samples[i].lost_before, c.lost[i]) << i;
    total += c.lost[i];
  }
  EXPECT_EQ(st.lost_samples, total);
}
INSTANTIATE_TEST_SUITE_P(
    Table, KvhSequenceGaps,
    ::testing::Values(SeqCase{{0, 1, 2, 3}, {0, 0, 0, 0}},          // contiguous
                      SeqCase{{125, 126, 127, 0, 1}, {0, 0, 0, 0, 0}},  // wrap is not a gap
                      SeqCase{{10, 13}, {0, 2}},                    // two lost
                      SeqCase{{126, 1}, {0, 2}},                    // gap across the wrap
                      SeqCase{{5, 5}, {0, 127}}));                  // repeat reads as 127 lost

TEST(KvhSequence, ImplausibleFrameShowsAsGap) {
  std::vector<std::uint8_t> s;
  append(s, encode(make_raw(KvhFormat::A, 1)));
  auto bad = make_raw(KvhFormat::A, 2);
  bad.gyro[1] = std::numeric_limits<float>::quiet_NaN();
  append(s, encode(bad));
  append(s, encode(make_raw(KvhFormat::A, 3)));
  KvhStats st;
  auto sink = parse_all({}, s, 0, &st);
  ASSERT_EQ(sink.samples.size(), 2u);
  EXPECT_EQ(sink.samples[1].lost_before, 1u);
  EXPECT_EQ(st.rejects.count(RejectReason::implausible_value), 1u);
}

TEST(KvhSequence, ByteAbove127IsMalformed) {
  KvhStats st;
  auto sink = parse_all({}, encode(make_raw(KvhFormat::A, 200)), 0, &st);
  EXPECT_TRUE(sink.samples.empty());
  EXPECT_EQ(st.rejects.count(RejectReason::malformed), 1u);
}

// --- status bits and plausibility ---
struct StatusCase {
  std::uint8_t status;
  std::array<bool, 3> gyro, accel;
};
class KvhStatus : public ::testing::TestWithParam<StatusCase> {};
TEST_P(KvhStatus, PerAxisValidity) {
  const auto& c = GetParam();
  auto raw = make_raw(KvhFormat::A, 0);
  raw.status = c.status;
  auto sink = parse_all({}, encode(raw));
  ASSERT_EQ(sink.samples.size(), 1u);
  const auto& s = sink.samples[0];
  EXPECT_EQ(s.gyro_valid, c.gyro);
  EXPECT_EQ(s.accel_valid, c.accel);
  for (int i = 0; i < 3; ++i) {
    if (!c.gyro[i]) { EXPECT_EQ(s.dtheta_rad[i], 0.0); }
    if (!c.accel[i]) { EXPECT_EQ(s.dv_mps[i], 0.0); }
  }
}
INSTANTIATE_TEST_SUITE_P(Table, KvhStatus,
                         ::testing::Values(StatusCase{0x77, {true, true, true}, {true, true, true}},
                                           StatusCase{0x00, {false, false, false}, {false, false, false}},
                                           StatusCase{0x05, {true, false, true}, {false, false, false}},
                                           StatusCase{0x20, {false, false, false}, {false, true, false}},
                                           StatusCase{0xFF, {true, true, true}, {true, true, true}}));

struct BadValueCase {
  const char* name;
  int axis;  // 0..2 gyro, 3..5 accel
  float value;
  bool rejected;
};
class KvhPlausibility : public ::testing::TestWithParam<BadValueCase> {};
TEST_P(KvhPlausibility, RejectedWithReason) {
  const auto& c = GetParam();
  auto raw = make_raw(KvhFormat::A, 0);
  (c.axis < 3 ? raw.gyro[c.axis] : raw.accel[c.axis - 3]) = c.value;
  KvhStats st;
  auto sink = parse_all({}, encode(raw), 0, &st);
  EXPECT_EQ(sink.samples.empty(), c.rejected) << c.name;
  EXPECT_EQ(st.rejects.count(RejectReason::implausible_value), c.rejected ? 1u : 0u) << c.name;
}
INSTANTIATE_TEST_SUITE_P(
    Table, KvhPlausibility,
    ::testing::Values(BadValueCase{"nan gyro", 0, std::numeric_limits<float>::quiet_NaN(), true},
                      BadValueCase{"inf gyro", 2, std::numeric_limits<float>::infinity(), true},
                      BadValueCase{"-inf accel", 4, -std::numeric_limits<float>::infinity(), true},
                      BadValueCase{"nan accel", 5, std::numeric_limits<float>::quiet_NaN(), true},
                      // delta mode at 1 kHz: 0.1 rad/sample = 100 rad/s > 30 rad/s
                      BadValueCase{"absurd rate", 1, 0.1f, true},
                      BadValueCase{"fast but real", 1, 0.0085f, false},  // 490 deg/s
                      BadValueCase{"absurd accel", 3, 1000.0f, true},    // 1000 g
                      BadValueCase{"10 g", 3, 10.0f, false}));

TEST(KvhPlausibility, InvalidAxisIsNotChecked) {
  auto raw = make_raw(KvhFormat::A, 0);
  raw.status = 0x76;  // gyro X invalid
  raw.gyro[0] = std::numeric_limits<float>::quiet_NaN();
  auto sink = parse_all({}, encode(raw));
  ASSERT_EQ(sink.samples.size(), 1u);
  EXPECT_FALSE(sink.samples[0].gyro_valid[0]);
  EXPECT_EQ(sink.samples[0].dtheta_rad[0], 0.0);
}

// --- units as configured ---
TEST(KvhUnits, DeltaRadAndG) {
  KvhConfig c;  // defaults: delta, rad, g, 1000 Hz
  auto raw = make_raw(KvhFormat::A, 0);
  raw.gyro = {0.001f, 0, 0};
  raw.accel = {0, 0, 1.0f};
  KvhSample s;
  ASSERT_EQ(kvh_to_si(raw, c, s), RejectReason::none);
  EXPECT_DOUBLE_EQ(s.dtheta_rad[0], static_cast<double>(0.001f));
  EXPECT_NEAR(s.dv_mps[2], 9.80665e-3, 1e-12);  // 1 g for 1 ms
  EXPECT_DOUBLE_EQ(s.dt_nominal_s, 1e-3);
}

TEST(KvhUnits, RateDegAndDeltaVelocity) {
  KvhConfig c;
  c.gyro_mode = KvhGyroMode::rate;
  c.angle_unit = KvhAngleUnit::deg;
  c.accel_mode = KvhAccelMode::delta_velocity_mps;
  c.data_rate_hz = 100.0;
  auto raw = make_raw(KvhFormat::A, 0);
  raw.gyro = {90.0f, -180.0f, 0.0f};
  raw.accel = {0.05f, 0, 0};
  KvhSample s;
  ASSERT_EQ(kvh_to_si(raw, c, s), RejectReason::none);
  EXPECT_NEAR(s.dtheta_rad[0], M_PI / 2 * 0.01, 1e-12);
  EXPECT_NEAR(s.dtheta_rad[1], -M_PI * 0.01, 1e-12);
  EXPECT_DOUBLE_EQ(s.dv_mps[0], static_cast<double>(0.05f));
}

TEST(KvhFormatC, AuxRotatesWithSequence) {
  std::vector<std::uint8_t> s;
  for (std::uint8_t q = 0; q < 4; ++q) {
    auto r = make_raw(KvhFormat::C, q);
    r.aux = 10.0f + q;
    append(s, encode(r));
  }
  auto sink = parse_all(cfg_for(KvhFormat::C), s);
  ASSERT_EQ(sink.samples.size(), 4u);
  EXPECT_TRUE(sink.samples[0].has_temperature);
  EXPECT_EQ(sink.samples[0].mag_axis, -1);
  for (int k = 1; k < 4; ++k) {
    EXPECT_FALSE(sink.samples[k].has_temperature);
    EXPECT_EQ(sink.samples[k].mag_axis, k - 1);
    EXPECT_DOUBLE_EQ(sink.samples[k].mag_gauss, 10.0 + k);
  }
}

// --- framer contract ---
TEST(KvhFramerContract, ConsumesWithinSpanAndAlwaysProgresses) {
  std::vector<std::uint8_t> s{0xFE, 0x81, 0xFF};
  append(s, encode(make_raw(KvhFormat::A, 1)));
  s.push_back(0xFE);
  KvhFramer f;
  for (std::size_t chunk : {1u, 2u, 17u, 100u}) {
    f.reset();
    for (std::size_t i = 0; i < s.size(); i += chunk) {
      auto in = std::span(s).subspan(i, std::min(chunk, s.size() - i));
      while (!in.empty()) {
        const auto r = f.step(in);
        ASSERT_GT(r.consumed, 0u);
        ASSERT_LE(r.consumed, in.size());
        in = in.subspan(r.consumed);
      }
    }
  }
}

TEST(KvhParserFinish, TruncatedTailIsBadLength) {
  auto s = encode(make_raw(KvhFormat::A, 1));
  const auto second = encode(make_raw(KvhFormat::A, 2));
  kvh_test::append(s, std::span(second).first(20));
  KvhParser p;
  Recorder sink;
  p.feed({s, 0}, sink);
  p.finish();
  EXPECT_EQ(sink.samples.size(), 1u);
  EXPECT_EQ(p.stats().rejects.count(RejectReason::bad_length), 1u);
  p.finish();  // nothing left: not counted twice
  EXPECT_EQ(p.stats().rejects.count(RejectReason::bad_length), 1u);
}

TEST(KvhConfigCheck, RejectsUnusableSettings) {
  KvhConfig c;
  EXPECT_EQ(kvh_config_error(c), nullptr);
  c.data_rate_hz = 0.0;
  EXPECT_NE(kvh_config_error(c), nullptr);
  c = {};
  c.max_rate_radps = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(kvh_config_error(c), nullptr);
}
