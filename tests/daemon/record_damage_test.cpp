// SPDX-License-Identifier: Apache-2.0
// LogReader on damaged logs: a truncated record, a flipped byte, a bad header, garbage and random
// truncations. Everything before the damage is yielded intact, the place is reported, later
// files are still read, and nothing crashes or hangs.
#include <gtest/gtest.h>

#include <random>

#include "daemon/record/log_reader.hpp"
#include "tests/daemon/record_test_util.hpp"

namespace navd::record {
namespace {

using test::TempDir;

struct Built {
  std::vector<std::uint8_t> bytes;
  std::vector<LogRecord> records;
  std::vector<std::size_t> offsets;  ///< of each record in bytes
  std::size_t header_bytes = 0;
};

Built build_log(std::uint32_t seed, int n) {
  Built b;
  LogHeader h;
  h.navd_version = "test";
  h.config_text = "state_directory = \"/tmp\"\n";
  h.sources = {{0, "imu", "imu", "kvh1750"}, {1, "gnss", "gnss", "nmea"}};
  append_header(b.bytes, h);
  b.header_bytes = b.bytes.size();
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> byte(0, 255), len(0, 80);
  for (int i = 0; i < n; ++i) {
    LogRecord r;
    r.type = RecordType::raw_chunk;
    r.source = static_cast<std::uint16_t>(i % 2);
    r.t_mono_ns = 1000 + i;
    r.payload.resize(static_cast<std::size_t>(len(rng)));
    for (auto& x : r.payload) x = static_cast<std::uint8_t>(byte(rng));
    b.offsets.push_back(b.bytes.size());
    append_record(b.bytes, r.type, r.source, r.t_mono_ns, r.payload);
    b.records.push_back(std::move(r));
  }
  return b;
}

std::vector<LogRecord> read_all(LogReader& reader) {
  std::vector<LogRecord> out;
  while (auto e = reader.next()) out.push_back(std::move(e->record));
  return out;
}

std::vector<LogRecord> prefix(const std::vector<LogRecord>& v, std::size_t n) {
  return {v.begin(), v.begin() + static_cast<std::ptrdiff_t>(n)};
}

TEST(RecordDamage, TruncatedLastRecord) {
  TempDir dir;
  Built b = build_log(1, 50);
  b.bytes.resize(b.bytes.size() - 3);
  const auto file = dir.path() / "a.navlog";
  test::write_bytes(file, b.bytes);
  LogReader reader({file.string()});
  EXPECT_EQ(read_all(reader), prefix(b.records, 49));
  ASSERT_EQ(reader.damage().size(), 1u);
  EXPECT_EQ(reader.damage()[0].kind, DamageKind::truncated_record);
  EXPECT_EQ(reader.damage()[0].offset, b.offsets[49]);
  EXPECT_EQ(reader.damage()[0].file, file.string());
  EXPECT_NE(describe(reader.damage()[0]).find("truncated record"), std::string::npos);
}

TEST(RecordDamage, TruncatedInsideARecordHeader) {
  TempDir dir;
  Built b = build_log(2, 10);
  b.bytes.resize(b.offsets[9] + 5);
  const auto file = dir.path() / "a.navlog";
  test::write_bytes(file, b.bytes);
  LogReader reader({file.string()});
  EXPECT_EQ(read_all(reader), prefix(b.records, 9));
  ASSERT_EQ(reader.damage().size(), 1u);
  EXPECT_EQ(reader.damage()[0].kind, DamageKind::truncated_record);
  EXPECT_EQ(reader.damage()[0].offset, b.offsets[9]);
}

TEST(RecordDamage, FlippedByteIsABadCrcAtItsRecordAndLaterFilesAreRead) {
  TempDir dir;
  Built first = build_log(3, 40);
  const Built second = build_log(4, 30);
  first.bytes[first.offsets[17] + kRecordHeaderBytes] ^= 0x5A;  // first payload byte of record 17
  ASSERT_FALSE(first.records[17].payload.empty());
  // Names sort first before second whatever order they are given in.
  test::write_bytes(dir.path() / "navd-20240501T120000Z-000.navlog", first.bytes);
  test::write_bytes(dir.path() / "navd-20240501T120100Z-001.navlog", second.bytes);
  LogReader reader({(dir.path() / "navd-20240501T120100Z-001.navlog").string(),
                    (dir.path() / "navd-20240501T120000Z-000.navlog").string()});
  auto expected = prefix(first.records, 17);
  expected.insert(expected.end(), second.records.begin(), second.records.end());
  EXPECT_EQ(read_all(reader), expected);
  ASSERT_EQ(reader.damage().size(), 1u);
  EXPECT_EQ(reader.damage()[0].kind, DamageKind::bad_crc);
  EXPECT_EQ(reader.damage()[0].offset, first.offsets[17]);
  EXPECT_NE(reader.damage()[0].file.find("-000.navlog"), std::string::npos);
}

TEST(RecordDamage, StopAtDamageStops) {
  TempDir dir;
  Built first = build_log(5, 20);
  const Built second = build_log(6, 20);
  first.bytes[first.offsets[5] + 1] ^= 0x01;  // source id of record 5
  test::write_bytes(dir.path() / "a.navlog", first.bytes);
  test::write_bytes(dir.path() / "b.navlog", second.bytes);
  LogReader reader({(dir.path() / "a.navlog").string(), (dir.path() / "b.navlog").string()},
                   LogReaderOptions{.stop_at_damage = true});
  EXPECT_EQ(read_all(reader), prefix(first.records, 5));
  ASSERT_EQ(reader.damage().size(), 1u);
  EXPECT_EQ(reader.damage()[0].kind, DamageKind::bad_crc);
  EXPECT_FALSE(reader.next().has_value());
}

TEST(RecordDamage, AbsurdLengthIsReportedWithoutReadingIt) {
  TempDir dir;
  Built b = build_log(7, 10);
  b.bytes[b.offsets[3] + 14] = 0xFF;  // top byte of payload_length: > 4 GiB / 256
  test::write_bytes(dir.path() / "a.navlog", b.bytes);
  LogReader reader({(dir.path() / "a.navlog").string()});
  EXPECT_EQ(read_all(reader), prefix(b.records, 3));
  ASSERT_EQ(reader.damage().size(), 1u);
  EXPECT_EQ(reader.damage()[0].kind, DamageKind::bad_length);
  EXPECT_EQ(reader.damage()[0].offset, b.offsets[3]);
}

TEST(RecordDamage, BadHeaderSkipsTheFile) {
  TempDir dir;
  Built first = build_log(8, 10);
  const Built second = build_log(9, 10);
  first.bytes[first.header_bytes - 10] ^= 0x20;  // inside the source table
  test::write_bytes(dir.path() / "a.navlog", first.bytes);
  test::write_bytes(dir.path() / "b.navlog", second.bytes);
  test::write_bytes(dir.path() / "c.navlog", {});
  LogReader reader({(dir.path() / "a.navlog").string(), (dir.path() / "b.navlog").string(),
                    (dir.path() / "c.navlog").string(), (dir.path() / "d-missing.navlog").string()});
  EXPECT_EQ(read_all(reader), second.records);
  ASSERT_EQ(reader.damage().size(), 3u);
  EXPECT_EQ(reader.damage()[0].kind, DamageKind::bad_header);
  EXPECT_NE(reader.damage()[0].reason.find("CRC"), std::string::npos);
  EXPECT_EQ(reader.damage()[1].kind, DamageKind::bad_header);  // empty file
  EXPECT_EQ(reader.damage()[2].kind, DamageKind::unreadable_file);
}

TEST(RecordDamage, RandomTruncationsYieldExactlyTheCompleteRecords) {
  TempDir dir;
  const Built b = build_log(10, 60);
  std::mt19937 rng(11);
  std::uniform_int_distribution<std::size_t> cut(0, b.bytes.size());
  const auto file = dir.path() / "t.navlog";
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = trial == 0 ? b.bytes.size() : cut(rng);
    test::write_bytes(file, std::vector<std::uint8_t>(b.bytes.begin(), b.bytes.begin() + static_cast<std::ptrdiff_t>(n)));
    LogReader reader({file.string()});
    const auto got = read_all(reader);
    std::size_t complete = 0;
    while (complete < b.records.size() &&
           b.offsets[complete] + encoded_record_bytes(b.records[complete].payload.size()) <= n)
      ++complete;
    ASSERT_EQ(got, prefix(b.records, complete)) << "cut at " << n;
    const bool at_boundary = n == b.bytes.size() || (complete < b.offsets.size() && n == b.offsets[complete]);
    if (n < b.header_bytes) {
      ASSERT_EQ(reader.damage().size(), 1u);
      EXPECT_EQ(reader.damage()[0].kind, DamageKind::bad_header);
    } else if (at_boundary) {
      EXPECT_TRUE(reader.damage().empty()) << "cut at " << n;
    } else {
      ASSERT_EQ(reader.damage().size(), 1u) << "cut at " << n;
      EXPECT_EQ(reader.damage()[0].kind, DamageKind::truncated_record);
      EXPECT_EQ(reader.damage()[0].offset, b.offsets[complete]);
    }
  }
}

TEST(RecordDamage, RandomByteFlipsNeverYieldAlteredRecords) {
  TempDir dir;
  const Built b = build_log(12, 40);
  std::mt19937 rng(13);
  std::uniform_int_distribution<std::size_t> where(0, b.bytes.size() - 1);
  std::uniform_int_distribution<int> mask(1, 255);
  const auto file = dir.path() / "f.navlog";
  for (int trial = 0; trial < 300; ++trial) {
    auto bytes = b.bytes;
    const std::size_t at = where(rng);
    bytes[at] ^= static_cast<std::uint8_t>(mask(rng));
    test::write_bytes(file, bytes);
    LogReader reader({file.string()});
    const auto got = read_all(reader);
    // CRC-32 detects every error burst of up to 32 bits, so a one-byte change is always caught:
    // what comes out is exactly the records before the damaged one.
    std::size_t intact = 0;
    while (intact < b.records.size() && b.offsets[intact] + encoded_record_bytes(b.records[intact].payload.size()) <= at)
      ++intact;
    ASSERT_EQ(got, prefix(b.records, at < b.header_bytes ? 0 : intact)) << "flip at " << at;
    ASSERT_EQ(reader.damage().size(), 1u) << "flip at " << at;
  }
}

TEST(RecordDamage, GarbageFilesNeverCrash) {
  TempDir dir;
  std::mt19937 rng(14);
  std::uniform_int_distribution<int> byte(0, 255);
  std::uniform_int_distribution<std::size_t> len(0, 5000);
  const Built valid = build_log(15, 5);
  const auto file = dir.path() / "g.navlog";
  for (int trial = 0; trial < 200; ++trial) {
    std::vector<std::uint8_t> bytes;
    // Half of them behind a valid header, so the record parser sees the garbage too.
    if (trial % 2) bytes.assign(valid.bytes.begin(), valid.bytes.begin() + static_cast<std::ptrdiff_t>(valid.header_bytes));
    const std::size_t n = len(rng);
    for (std::size_t i = 0; i < n; ++i) bytes.push_back(static_cast<std::uint8_t>(byte(rng)));
    test::write_bytes(file, bytes);
    LogReader reader({file.string()});
    std::size_t count = 0;
    while (reader.next()) ++count;
    EXPECT_LE(count, 1u) << "random bytes passed a CRC more than once";
    if (trial % 2 == 0) {
      EXPECT_EQ(count, 0u);
      ASSERT_EQ(reader.damage().size(), 1u);
      EXPECT_EQ(reader.damage()[0].kind, DamageKind::bad_header);
    }
  }
}

TEST(RecordDamage, UnknownRecordTypeWithGoodCrcIsSkipped) {
  TempDir dir;
  Built b = build_log(16, 3);
  std::vector<std::uint8_t> extra;
  append_record(extra, static_cast<RecordType>(200), 0, 5, std::vector<std::uint8_t>{1, 2});
  b.bytes.insert(b.bytes.begin() + static_cast<std::ptrdiff_t>(b.offsets[1]), extra.begin(), extra.end());
  test::write_bytes(dir.path() / "u.navlog", b.bytes);
  LogReader reader({(dir.path() / "u.navlog").string()});
  EXPECT_EQ(read_all(reader), b.records);
  EXPECT_TRUE(reader.damage().empty());
  EXPECT_EQ(reader.skipped_unknown(), 1u);
}

}  // namespace
}  // namespace navd::record
