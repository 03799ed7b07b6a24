// SPDX-License-Identifier: Apache-2.0
// Tests of drivers/common: CRC presets, line accumulator framing, frame buffer.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "drivers/common/crc.hpp"
#include "drivers/common/frame_buffer.hpp"
#include "drivers/common/line_accumulator.hpp"
#include "drivers/common/reject_counters.hpp"

namespace {

std::span<const std::uint8_t> bytes(std::string_view s) {
  return {reinterpret_cast<const std::uint8_t*>(s.data()), s.size()};
}

TEST(Crc, CatalogueCheckValues) {
  EXPECT_EQ(drivers::Crc8_07::compute("123456789"), 0xF4);
  EXPECT_EQ(drivers::Crc16Modbus::compute("123456789"), 0x4B37);
  EXPECT_EQ(drivers::Crc32Mpeg2::compute("123456789"), 0x0376E6E7u);
}

TEST(Crc, IncrementalEqualsOneShot) {
  const std::string_view s = "123456789";
  drivers::Crc32Mpeg2::engine c;
  c.process_bytes(s.data(), 4);
  c.process_bytes(s.data() + 4, s.size() - 4);
  EXPECT_EQ(c.checksum(), 0x0376E6E7u);
  EXPECT_EQ(drivers::Crc32Mpeg2::compute(bytes(s)), 0x0376E6E7u);
}

struct Collected {
  std::vector<std::string> lines;
  drivers::RejectCounters counters;
};

template <std::size_t N>
void feed(drivers::LineAccumulator<N>& acc, std::string_view chunk, Collected& out) {
  auto in = bytes(chunk);
  while (!in.empty()) {
    const auto r = acc.step(in);
    ASSERT_GT(r.consumed, 0u);
    ASSERT_LE(r.consumed, in.size());
    in = in.subspan(r.consumed);
    if (r.status == drivers::FrameStatus::good) out.lines.emplace_back(acc.line());
    if (r.status == drivers::FrameStatus::bad) out.counters.add(r.reason);
  }
}

TEST(LineAccumulator, SplitsAtEveryBoundary) {
  const std::string text = "xx$AB,1*00\r\n\r\n$CD,2\n$E";
  for (std::size_t cut = 0; cut <= text.size(); ++cut) {
    drivers::LineAccumulator<32> acc({"$", true});
    Collected c;
    feed(acc, std::string_view(text).substr(0, cut), c);
    feed(acc, std::string_view(text).substr(cut), c);
    ASSERT_EQ(c.lines.size(), 2u) << cut;
    EXPECT_EQ(c.lines[0], "$AB,1*00");
    EXPECT_EQ(c.lines[1], "$CD,2");
    EXPECT_EQ(c.counters.count(drivers::RejectReason::garbage), 1u);
    EXPECT_EQ(acc.pending(), 2u);
  }
}

TEST(LineAccumulator, RestartOnStartCharAbandonsPartialLine) {
  drivers::LineAccumulator<64> acc({"$", true});
  Collected c;
  feed(acc, "$GPGGA,12$GPRMC,1*00\r\n", c);
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_EQ(c.lines[0], "$GPRMC,1*00");
  EXPECT_EQ(c.counters.count(drivers::RejectReason::garbage), 1u);
}

TEST(LineAccumulator, OverflowReportsBadLengthOnceAndResyncs) {
  drivers::LineAccumulator<8> acc({"$", false});
  Collected c;
  feed(acc, "$0123456789ABCDEF\r\n$OK\r\n", c);
  ASSERT_EQ(c.lines.size(), 1u);
  EXPECT_EQ(c.lines[0], "$OK");
  EXPECT_EQ(c.counters.count(drivers::RejectReason::bad_length), 1u);
  EXPECT_EQ(c.counters.total_rejected(), 1u);
}

TEST(LineAccumulator, OverflowExactlyAtChunkEnd) {  // found by fuzz_nmea
  for (std::size_t cut = 1; cut < 20; ++cut) {
    drivers::LineAccumulator<8> acc({"$", true});
    Collected c;
    const std::string text = "$0123456789ABC\n$OK\n";
    feed(acc, std::string_view(text).substr(0, cut), c);
    feed(acc, std::string_view(text).substr(cut), c);
    ASSERT_EQ(c.lines.size(), 1u) << cut;
    EXPECT_EQ(c.counters.count(drivers::RejectReason::bad_length), 1u) << cut;
  }
}

TEST(LineAccumulator, AnyStartWhenNoStartChars) {
  drivers::LineAccumulator<16> acc;
  Collected c;
  feed(acc, "a\nbc\r\n\n", c);
  ASSERT_EQ(c.lines.size(), 2u);
  EXPECT_EQ(c.lines[1], "bc");
  EXPECT_EQ(c.counters.total_rejected(), 0u);
}

TEST(FrameBuffer, AppendDiscard) {
  drivers::FrameBuffer<4> fb;
  EXPECT_EQ(fb.append(bytes("abcdef")), 4u);
  EXPECT_EQ(fb.free_space(), 0u);
  fb.discard(1);
  ASSERT_EQ(fb.size(), 3u);
  EXPECT_EQ(fb.view()[0], 'b');
  fb.discard(99);
  EXPECT_TRUE(fb.empty());
}

TEST(RejectCounters, NamesAndMerge) {
  drivers::RejectCounters a, b;
  a.add(drivers::RejectReason::bad_checksum);
  b.add(drivers::RejectReason::bad_checksum, 2);
  b.add_good();
  a.merge(b);
  EXPECT_EQ(a.count(drivers::RejectReason::bad_checksum), 3u);
  EXPECT_EQ(a.good(), 1u);
  EXPECT_EQ(drivers::reject_reason_name(drivers::RejectReason::implausible_value),
            "implausible_value");
  std::size_t n = 0;
  a.for_each([&](std::string_view name, std::uint64_t) { EXPECT_NE(name, "invalid"); ++n; });
  EXPECT_EQ(n, drivers::kRejectReasonCount - 1);
}

}  // namespace

namespace {
TEST(LineAccumulator, EndOfStreamReportsLeftovers) {
  drivers::LineAccumulator<16> acc({"$", true});
  Collected c;
  feed(acc, "$AB", c);
  EXPECT_EQ(acc.end_of_stream(), drivers::RejectReason::bad_length);
  feed(acc, "zz", c);
  EXPECT_EQ(acc.end_of_stream(), drivers::RejectReason::garbage);
  EXPECT_EQ(acc.end_of_stream(), drivers::RejectReason::none);
}
}  // namespace
