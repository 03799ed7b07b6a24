// SPDX-License-Identifier: Apache-2.0
// Depth: pressure -> depth formula, Valeport $PRVAT parsing (plus DBT/DPT
// on the same stream), split reads, garbage, bad checksums, implausible values.
#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "drivers/common/crc.hpp"
#include "drivers/depth/keller.hpp"
#include "drivers/depth/prvat.hpp"
#include "tests/drivers/nmea_sentence_text.hpp"

using namespace drivers;
using namespace drivers::depth;

namespace {

using test_support::with_cs;

struct Out {
  std::vector<DepthMessage> msgs;
  RejectCounters counters;
};

Out run(const std::string& text, std::size_t cut = std::string::npos, DepthConfig cfg = {}) {
  DepthParser p(cfg);
  Out o;
  const std::size_t c = std::min(cut, text.size());
  for (auto part : {std::string_view(text).substr(0, c), std::string_view(text).substr(c)})
    p.feed({{reinterpret_cast<const std::uint8_t*>(part.data()), part.size()}, 9},
           [&](const DepthMessage& m, const nmea::Sentence&) { o.msgs.push_back(m); });
  p.finish();
  o.counters = p.counters();
  return o;
}

TEST(PressureDepth, HydrostaticFormula) {
  DepthConfig c;  // 1025 kg/m^3, 101325 Pa, 9.80665 m/s^2, absolute
  // 10 m of sea water: 1025 * 9.80665 * 10 = 100518.1625 Pa above the atmosphere.
  EXPECT_NEAR(*depth_from_pressure_m(101325.0 + 100518.1625, c), 10.0, 1e-12);
  EXPECT_NEAR(*depth_from_pressure_m(101325.0, c), 0.0, 1e-12);
  c.pressure_is_absolute = false;
  EXPECT_NEAR(*depth_from_pressure_m(100518.1625, c), 10.0, 1e-12);
  c.water_density_kgpm3 = 1000.0;
  EXPECT_NEAR(*depth_from_pressure_m(9806.65, c), 1.0, 1e-12);
  EXPECT_FALSE(depth_from_pressure_m(std::nan(""), c));
  c.water_density_kgpm3 = 10.0;
  EXPECT_FALSE(validate(c).empty());
  EXPECT_FALSE(depth_from_pressure_m(1e5, c));
}

TEST(PressureDepth, InverseRoundTrip) {
  DepthConfig c;
  for (double d : {0.0, 0.5, 12.25, 300.0, 6000.0})
    EXPECT_NEAR(*depth_from_pressure_m(pressure_from_depth_pa(d, c), c), d, 1e-9);
}

TEST(Prvat, DecodesWithDepth) {
  const Out o = run(with_cs("PRVAT,12.34,M,20.1843,dBar"));
  ASSERT_EQ(o.msgs.size(), 1u);
  const auto& m = std::get<Prvat>(o.msgs[0]);
  EXPECT_EQ(m.t_rx_ns, 9);
  EXPECT_DOUBLE_EQ(*m.altitude_m, 12.34);
  EXPECT_DOUBLE_EQ(*m.pressure_pa, 201843.0);
  EXPECT_NEAR(*m.depth_m, (201843.0 - 101325.0) / (1025.0 * 9.80665), 1e-12);
}

TEST(Prvat, EmptyFieldsAndDbtDpt) {
  const Out o = run(with_cs("PRVAT,,M,,dBar") + with_cs("SDDBT,7.8,f,2.4,M,1.3,F") + with_cs("SDDPT,2.2,0.5"));
  ASSERT_EQ(o.msgs.size(), 3u);
  EXPECT_FALSE(std::get<Prvat>(o.msgs[0]).depth_m);
  EXPECT_DOUBLE_EQ(*std::get<nmea::Dbt>(o.msgs[1]).depth_m, 2.4);
  EXPECT_DOUBLE_EQ(*std::get<nmea::Dpt>(o.msgs[2]).offset_m, 0.5);
}

struct Bad {
  const char* name;
  std::string text;
  RejectReason reason;
};

class PrvatBad : public ::testing::TestWithParam<Bad> {};

TEST_P(PrvatBad, Rejected) {
  const Out o = run(GetParam().text);
  EXPECT_TRUE(o.msgs.empty());
  EXPECT_EQ(o.counters.count(GetParam().reason), 1u) << reject_reason_name(GetParam().reason);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, PrvatBad,
    ::testing::Values(
        Bad{"bad_checksum", "$PRVAT,12.34,M,20.1843,dBar*00\r\n", RejectReason::bad_checksum},
        Bad{"missing_checksum", "$PRVAT,12.34,M,20.1843,dBar\r\n", RejectReason::missing_checksum},
        Bad{"negative_pressure", with_cs("PRVAT,12.34,M,-1.0,dBar"), RejectReason::implausible_value},
        Bad{"huge_pressure", with_cs("PRVAT,12.34,M,99999.0,dBar"), RejectReason::implausible_value},
        Bad{"altitude_neg", with_cs("PRVAT,-3,M,20.0,dBar"), RejectReason::implausible_value},
        Bad{"nan", with_cs("PRVAT,nan,M,20.0,dBar"), RejectReason::malformed},
        Bad{"units", with_cs("PRVAT,1.0,F,20.0,dBar"), RejectReason::malformed},
        Bad{"fields", with_cs("PRVAT,1.0,M,20.0"), RejectReason::malformed},
        Bad{"gnss_on_depth_port", with_cs("GPHDT,1.0,T"), RejectReason::unknown_sentence},
        Bad{"truncated", "$PRVAT,12.34,M,20.1", RejectReason::bad_length}),
    [](const auto& i) { return std::string(i.param.name); });

TEST(Prvat, SplitAtEveryBoundaryAndGarbage) {
  const std::string text = "\x7f\x80xx" + with_cs("PRVAT,12.34,M,20.1843,dBar") + "zz" +
                           with_cs("PRVAT,1.00,M,5.0000,dBar");
  for (std::size_t a = 0; a <= text.size(); ++a) {
    const Out o = run(text, a);
    ASSERT_EQ(o.msgs.size(), 2u) << a;
    ASSERT_EQ(o.counters.count(RejectReason::garbage), 2u) << a;
  }
}

TEST(Prvat, RoundTripRandom) {
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> alt(0, 100), dbar(0, 600);
  for (int i = 0; i < 1000; ++i) {
    Prvat m;
    m.altitude_m = alt(rng);
    m.pressure_pa = dbar(rng) * kPaPerDbar;
    const Out o = run(encode_prvat(m));
    ASSERT_EQ(o.msgs.size(), 1u);
    const auto& d = std::get<Prvat>(o.msgs[0]);
    EXPECT_NEAR(*d.altitude_m, *m.altitude_m, 0.005 + 1e-9);
    EXPECT_NEAR(*d.pressure_pa, *m.pressure_pa, 0.5 + 1e-6);  // 1e-4 dbar = 1 Pa resolution
  }
}

}  // namespace

// ---- Keller bus function 73 ----------------------------------------------

namespace {

struct KOut {
  std::vector<KellerMessage> msgs;
  RejectCounters counters;
};

KOut krun(const std::vector<std::uint8_t>& bytes, std::size_t cut = SIZE_MAX, KellerOptions opt = {}) {
  KellerParser p(opt);
  KOut o;
  const std::size_t c = std::min(cut, bytes.size());
  const std::span<const std::uint8_t> all(bytes);
  for (auto part : {all.first(c), all.subspan(c)})
    p.feed({part, 3}, [&](const KellerMessage& m) { o.msgs.push_back(m); });
  p.finish();
  o.counters = p.counters();
  return o;
}

std::vector<std::uint8_t> cat(std::initializer_list<std::span<const std::uint8_t>> parts) {
  std::vector<std::uint8_t> v;
  for (auto p : parts) v.insert(v.end(), p.begin(), p.end());
  return v;
}

TEST(Keller, RequestLayoutAndCrcHighByteFirst) {
  const auto req = encode_keller_f73_request(1, KellerChannel::p1);
  EXPECT_EQ(req[0], 1);
  EXPECT_EQ(req[1], 73);
  EXPECT_EQ(req[2], 1);
  const std::uint16_t crc = Crc16Modbus::compute(std::span<const std::uint8_t>(req.data(), 3));
  EXPECT_EQ(req[3], crc >> 8);
  EXPECT_EQ(req[4], crc & 0xFF);
}

TEST(Keller, ReplyDecodesToPressureAndDepth) {
  const auto rep = encode_keller_f73_reply(1, 2.01843f, 0x00);
  const KOut o = krun({rep.begin(), rep.end()});
  ASSERT_EQ(o.msgs.size(), 1u);
  const auto& k = std::get<KellerReading>(o.msgs[0]);
  EXPECT_EQ(k.address, 1);
  EXPECT_FLOAT_EQ(k.value, 2.01843f);
  EXPECT_NEAR(*k.pressure_pa, 201843.0, 0.05);
  EXPECT_NEAR(*k.depth_m, (201843.0 - 101325.0) / (1025.0 * 9.80665), 1e-5);
}

TEST(Keller, SplitGarbageCorruptionException) {
  const auto a = encode_keller_f73_reply(1, 1.5f, 0);
  auto bad = encode_keller_f73_reply(1, 1.6f, 0);
  bad[4] ^= 0x10;
  const std::uint8_t exc_body[3] = {1, 73 | 0x80, 2};
  const std::uint16_t crc = Crc16Modbus::compute(std::span<const std::uint8_t>(exc_body, 3));
  const std::uint8_t exc[5] = {1, 73 | 0x80, 2, static_cast<std::uint8_t>(crc >> 8), static_cast<std::uint8_t>(crc)};
  const std::uint8_t junk[4] = {0xFF, 0xFE, 0x00, 0x13};
  const auto stream = cat({junk, a, bad, exc, a});
  for (std::size_t c = 0; c <= stream.size(); ++c) {
    const KOut o = krun(stream, c);
    ASSERT_EQ(o.msgs.size(), 3u) << c;
    EXPECT_TRUE(std::holds_alternative<KellerException>(o.msgs[1])) << c;
    EXPECT_EQ(std::get<KellerException>(o.msgs[1]).code, 2);
    EXPECT_EQ(o.counters.count(RejectReason::bad_checksum), 1u) << c;
  }
}

TEST(Keller, ImplausibleAndTruncated) {
  const auto nan = encode_keller_f73_reply(1, std::numeric_limits<float>::quiet_NaN(), 0);
  EXPECT_EQ(krun({nan.begin(), nan.end()}).counters.count(RejectReason::implausible_value), 1u);
  const auto big = encode_keller_f73_reply(1, 5000.0f, 0);
  EXPECT_EQ(krun({big.begin(), big.end()}).counters.count(RejectReason::implausible_value), 1u);
  const auto ok = encode_keller_f73_reply(1, 1.0f, 0);
  const KOut t = krun({ok.begin(), ok.begin() + 6});
  EXPECT_TRUE(t.msgs.empty());
  EXPECT_EQ(t.counters.count(RejectReason::bad_length), 1u);
}

TEST(Keller, AddressFilterAndTemperatureChannel) {
  const auto rep = encode_keller_f73_reply(5, 21.5f, 0);
  KellerOptions opt;
  opt.address = 5;
  opt.channel = KellerChannel::t;
  const KOut o = krun({rep.begin(), rep.end()}, SIZE_MAX, opt);
  ASSERT_EQ(o.msgs.size(), 1u);
  EXPECT_FALSE(std::get<KellerReading>(o.msgs[0]).depth_m);
  opt.address = 6;
  EXPECT_TRUE(krun({rep.begin(), rep.end()}, SIZE_MAX, opt).msgs.empty());
}

}  // namespace
