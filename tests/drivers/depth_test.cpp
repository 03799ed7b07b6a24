// Depth: pressure -> depth formula, Valeport $PRVAT parsing (plus DBT/DPT
// on the same stream), split reads, garbage, bad checksums, implausible values.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "drivers/depth/prvat.hpp"

using namespace drivers;
using namespace drivers::depth;

namespace {

std::string with_cs(std::string_view body) {
  char buf[8];
  std::snprintf(buf, sizeof buf, "*%02X\r\n", nmea::checksum(body));
  return "$" + std::string(body) + buf;
}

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
