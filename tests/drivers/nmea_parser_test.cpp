// SPDX-License-Identifier: Apache-2.0
// Table-driven tests of the NMEA 0183 parser: good sentences of every type,
// split reads at every byte boundary, garbage, corrupted checksums, missing
// checksums, truncated and over-long lines. What happens to a sentence with a
// malformed or out-of-range optional field: nmea_field_quirks_test.cpp.
#include <gtest/gtest.h>

#include <cctype>
#include <cstdio>
#include <string>
#include <vector>

#include "drivers/nmea/parser.hpp"
#include "tests/drivers/nmea_sentence_text.hpp"

using namespace drivers;
using namespace drivers::nmea;

namespace {

using test_support::with_cs;

struct ParseRun {
  std::vector<Message> msgs;
  std::vector<std::string> raws;
  RejectCounters counters;
};

ParseRun parse(const std::string& text, std::vector<std::size_t> cuts = {}, NmeaOptions opt = {}) {
  NmeaParser p(opt);
  ParseRun r;
  std::size_t at = 0;
  cuts.push_back(text.size());
  std::int64_t t = 100;
  for (std::size_t c : cuts) {
    const RxChunk chunk{{reinterpret_cast<const std::uint8_t*>(text.data()) + at, c - at}, t++};
    p.feed(chunk, [&](const Message& m, const Sentence& s) {
      r.msgs.push_back(m);
      r.raws.emplace_back(s.raw);
    });
    at = c;
  }
  p.finish();
  r.counters = p.counters();
  return r;
}

struct Case {
  const char* name;
  std::string body;  // without '$' and checksum
  std::size_t variant_index;
  RejectReason reason;
};

class NmeaTable : public ::testing::TestWithParam<Case> {};

TEST_P(NmeaTable, DecodesOrRejects) {
  const Case& c = GetParam();
  const ParseRun r = parse(with_cs(c.body));
  if (c.reason == RejectReason::none) {
    ASSERT_EQ(r.msgs.size(), 1u) << c.body;
    EXPECT_EQ(r.msgs[0].index(), c.variant_index);
    EXPECT_EQ(r.counters.total_rejected(), 0u);
    EXPECT_EQ(r.raws[0], "$" + c.body + with_cs(c.body).substr(c.body.size() + 1, 3));
  } else {
    EXPECT_TRUE(r.msgs.empty()) << c.body;
    EXPECT_EQ(r.counters.count(c.reason), 1u)
        << c.body << " reason " << reject_reason_name(c.reason);
  }
}

constexpr std::size_t kGga = 1, kRmc = 2, kGst = 3, kZda = 4, kVtg = 5, kHdt = 6, kDbt = 7,
                      kDpt = 8, kPashr = 9;
using R = RejectReason;

INSTANTIATE_TEST_SUITE_P(
    Sentences, NmeaTable,
    ::testing::Values(
        Case{"gga", "GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,", kGga, R::none},
        Case{"gga_empty", "GPGGA,,,,,,0,,,,M,,M,,", kGga, R::none},
        Case{"gga_lat91", "GPGGA,123519,9107.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,", kGga, R::none},
        Case{"gga_lat90_plus", "GPGGA,123519,9000.001,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,", kGga, R::none},
        Case{"gga_lon181", "GPGGA,123519,4807.038,N,18100.000,E,1,08,0.9,545.4,M,46.9,M,,", kGga, R::none},
        Case{"gga_min60", "GPGGA,123519,4860.000,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,", kGga, R::none},
        Case{"gga_hemi", "GPGGA,123519,4807.038,X,01131.000,E,1,08,0.9,545.4,M,46.9,M,,", kGga, R::none},
        Case{"gga_nan_alt", "GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,nan,M,46.9,M,,", kGga, R::none},
        Case{"gga_inf_alt", "GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,inf,M,46.9,M,,", kGga, R::none},
        Case{"gga_exp_alt", "GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,1e3,M,46.9,M,,", kGga, R::none},
        Case{"gga_alt_space", "GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,999999,M,46.9,M,,", kGga, R::none},
        Case{"gga_bad_time", "GPGGA,12a519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,", 0, R::malformed},
        Case{"rmc_bad_time", "GPRMC,1235.9,A,4807.038,N,01131.000,E,1.0,1.0,230394,003.1,W", 0, R::malformed},
        Case{"rmc_short", "GPRMC,123519,A,4807.038,N,01131.000,E,1.0", 0, R::malformed},
        Case{"vtg_layout", "GPVTG,054.7,X,034.4,M,005.5,N,010.2,K,A", 0, R::malformed},
        Case{"gga_hour25", "GPGGA,253519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,", 0, R::malformed},
        Case{"gga_short", "GPGGA,123519,4807.038,N", 0, R::malformed},
        Case{"rmc", "GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W", kRmc, R::none},
        Case{"rmc_23", "GNRMC,123519.00,A,4807.038,S,01131.000,W,0.0,,230394,,,A,V", kRmc, R::none},
        Case{"rmc_speed", "GPRMC,123519,A,4807.038,N,01131.000,E,2000.0,084.4,230394,003.1,W", kRmc, R::none},
        Case{"rmc_course", "GPRMC,123519,A,4807.038,N,01131.000,E,1.0,361.0,230394,003.1,W", kRmc, R::none},
        Case{"rmc_date", "GPRMC,123519,A,4807.038,N,01131.000,E,1.0,1.0,310294,003.1,W", kRmc, R::none},
        Case{"rmc_status", "GPRMC,123519,X,4807.038,N,01131.000,E,1.0,1.0,230394,003.1,W", 0, R::malformed},
        Case{"gst", "GPGST,172814.0,0.006,0.023,0.020,273.6,0.023,0.020,0.031", kGst, R::none},
        Case{"gst_neg", "GPGST,172814.0,0.006,0.023,0.020,273.6,-0.023,0.020,0.031", kGst, R::none},
        Case{"zda", "GPZDA,201530.00,04,07,2002,00,00", kZda, R::none},
        Case{"zda_empty_zone", "GNZDA,170600.000,06,02,2026,,", kZda, R::none},
        Case{"zda_feb30", "GPZDA,201530.00,30,02,2002,00,00", kZda, R::none},
        Case{"vtg", "GPVTG,054.7,T,034.4,M,005.5,N,010.2,K,A", kVtg, R::none},
        Case{"vtg_old", "GPVTG,054.7,034.4,005.5,010.2", kVtg, R::none},
        Case{"vtg_empty_true", "GPVTG,,T,1.7,M,0.0,N,0.0,K,A", kVtg, R::none},
        Case{"hdt", "HEHDT,274.07,T", kHdt, R::none},
        Case{"hdt_400", "HEHDT,400.00,T", kHdt, R::none},
        Case{"dbt", "SDDBT,7.8,f,2.4,M,1.3,F", kDbt, R::none},
        Case{"dbt_neg", "SDDBT,,f,-2.4,M,,F", kDbt, R::none},
        Case{"dpt", "INDPT,2.2,0.0", kDpt, R::none},
        Case{"pashr", "PASHR,204132.000,010.51,T,+00.39,-00.79,-00.84,0.151,0.075,0.555,1,0", kPashr, R::none},
        Case{"unknown", "GPGSV,3,1,12,28,14,150,41,09,15,254,41,10,43,192,47,13,06,081,36", 0, R::unknown_sentence},
        Case{"proprietary", "PGRMV,0.0,0.0,0.0", 0, R::unknown_sentence},
        Case{"lower_address", "gpGGA,1", 0, R::malformed}),
    [](const auto& info) { return std::string(info.param.name); });

const std::string kStream =
    "\x01\xff garbage" + with_cs("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,") +
    with_cs("GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,W") + "junk\r\n" +
    with_cs("HEHDT,274.07,T");

TEST(NmeaParser, StreamDecodes) {
  const ParseRun r = parse(kStream);
  ASSERT_EQ(r.msgs.size(), 3u);
  EXPECT_EQ(r.counters.count(R::garbage), 2u);
  EXPECT_EQ(r.counters.good(), 3u);
}

TEST(NmeaParser, SplitAtEveryByteBoundaryAndPairs) {
  const ParseRun whole = parse(kStream);
  for (std::size_t a = 0; a <= kStream.size(); ++a) {
    for (std::size_t b = a; b <= kStream.size(); b += 7) {
      const ParseRun r = parse(kStream, {a, b});
      ASSERT_EQ(r.raws, whole.raws) << a << "," << b;
      ASSERT_EQ(r.counters.count(R::garbage), 2u) << a << "," << b;
    }
  }
}

TEST(NmeaParser, ByteAtATimeCarriesChunkStamp) {
  std::vector<std::size_t> cuts;
  for (std::size_t i = 1; i < kStream.size(); ++i) cuts.push_back(i);
  const ParseRun r = parse(kStream, cuts);
  ASSERT_EQ(r.msgs.size(), 3u);
  // The stamp is that of the chunk which completed the sentence (its LF).
  const auto& g = std::get<Gga>(r.msgs[0]);
  const std::size_t lf = kStream.find('\n');
  EXPECT_EQ(g.t_rx_ns, 100 + static_cast<std::int64_t>(lf));
}

TEST(NmeaParser, CorruptedChecksumEveryPosition) {
  const std::string good = with_cs("GPGGA,123519,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,");
  const std::size_t star = good.find('*');
  for (std::size_t i = 1; i < star; ++i) {
    std::string bad = good;
    bad[i] = bad[i] == '1' ? '2' : '1';
    const ParseRun r = parse(bad);
    EXPECT_TRUE(r.msgs.empty()) << bad;
    EXPECT_EQ(r.counters.count(R::bad_checksum) + r.counters.count(R::malformed), 1u) << bad;
  }
  std::string bad = good;
  bad[star + 1] = bad[star + 1] == '0' ? '1' : '0';
  EXPECT_EQ(parse(bad).counters.count(R::bad_checksum), 1u);
}

TEST(NmeaParser, LowercaseChecksumAccepted) {
  std::string s = with_cs("HEHDT,1.0,T");
  const std::size_t star = s.find('*');
  for (std::size_t i = star + 1; i < star + 3; ++i)
    s[i] = static_cast<char>(std::tolower(static_cast<unsigned char>(s[i])));
  ASSERT_NE(s.substr(star + 1, 2), with_cs("HEHDT,1.0,T").substr(star + 1, 2));  // has a letter
  EXPECT_EQ(parse(s).msgs.size(), 1u) << s;
}

TEST(NmeaParser, MissingChecksumPolicy) {
  const std::string s = "$GPHDT,274.07,T\r\n";
  const ParseRun strict = parse(s);
  EXPECT_TRUE(strict.msgs.empty());
  EXPECT_EQ(strict.counters.count(R::missing_checksum), 1u);
  const ParseRun lax = parse(s, {}, NmeaOptions{ChecksumPolicy::allow_missing, false});
  ASSERT_EQ(lax.msgs.size(), 1u);
  EXPECT_DOUBLE_EQ(*std::get<Hdt>(lax.msgs[0]).heading_deg, 274.07);
}

TEST(NmeaParser, TruncatedAndCollidingSentences) {
  // A sentence cut by another one: only the cut one is lost.
  const ParseRun r = parse("$GPGSV,4,1,15,02,11,1" + with_cs("HEHDT,274.07,T") + "$GPGGA,1235");
  ASSERT_EQ(r.msgs.size(), 1u);
  EXPECT_EQ(r.counters.count(R::garbage), 1u);
  EXPECT_EQ(r.counters.count(R::bad_length), 1u);  // the truncated tail at end of stream
}

TEST(NmeaParser, OverlongLineRejectedThenResyncs) {
  const std::string longline = "$GPGGA," + std::string(300, '1') + "*00\r\n" + with_cs("HEHDT,274.07,T");
  const ParseRun r = parse(longline);
  ASSERT_EQ(r.msgs.size(), 1u);
  EXPECT_EQ(r.counters.count(R::bad_length), 1u);
}

TEST(NmeaParser, NonPrintableRejected) {
  std::string s = with_cs("GPHDT,27\x7f.07,T");
  EXPECT_EQ(parse(s).counters.count(R::malformed), 1u);
}

TEST(NmeaFields, LatLonExactToLastDigit) {
  const ParseRun r = parse(with_cs("GPGGA,132820.60,4134.49821229,N,09345.03351845,W,2,09,1.0,278.020,M,-31.442,M,7.6,0133"));
  ASSERT_EQ(r.msgs.size(), 1u);
  const auto& g = std::get<Gga>(r.msgs[0]);
  // The correctly rounded double of the exact rationals.
  EXPECT_EQ(g.position->lat_deg, (41.0 * 6e9 + 344982122.9 * 10) / 6e9);
  EXPECT_EQ(g.position->lat_deg, 249449821229.0 / 6e9);
  EXPECT_EQ(g.position->lon_deg, -(562503351845.0 / 6e9));
  EXPECT_EQ(g.utc->ns, ((13 * 60 + 28) * 60 + 20) * 1'000'000'000LL + 600'000'000);
  EXPECT_EQ(g.fix_quality, 2);
  EXPECT_DOUBLE_EQ(*g.alt_msl_m, 278.020);
  EXPECT_EQ(*g.dgps_station, 133u);
}

TEST(NmeaFields, RmcUnitsAndSigns) {
  const ParseRun r = parse(with_cs("GPRMC,123519,A,4807.038,S,01131.000,W,022.4,084.4,230394,003.1,W,A"));
  ASSERT_EQ(r.msgs.size(), 1u);
  const auto& m = std::get<Rmc>(r.msgs[0]);
  EXPECT_TRUE(m.valid);
  EXPECT_LT(m.position->lat_deg, 0);
  EXPECT_LT(m.position->lon_deg, 0);
  EXPECT_DOUBLE_EQ(*m.speed_mps, 22.4 * 1852.0 / 3600.0);
  EXPECT_DOUBLE_EQ(*m.mag_var_deg, -3.1);
  EXPECT_EQ(m.date->year, 1994);
  EXPECT_EQ(m.mode, 'A');
}

TEST(NmeaFields, DbtFallsBackToFeet) {
  const ParseRun r = parse(with_cs("SDDBT,10.0,f,,M,,F"));
  ASSERT_EQ(r.msgs.size(), 1u);
  EXPECT_DOUBLE_EQ(*std::get<Dbt>(r.msgs[0]).depth_m, 3.048);
}

}  // namespace
