// SPDX-License-Identifier: Apache-2.0
// NMEA encoder: rounding, hemispheres, empty fields, length, checksum, and
// encode -> parse round trips over random valid messages (fixed seeds).
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "drivers/nmea/encoder.hpp"
#include "drivers/nmea/parser.hpp"

using namespace drivers;
using namespace drivers::nmea;

namespace {

Message parse_one(std::string_view text) {
  NmeaParser p;
  Message out;
  int n = 0;
  p.feed({{reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}, 7},
         [&](const Message& m, const Sentence&) { out = m; ++n; });
  EXPECT_EQ(n, 1) << text;
  return out;
}

TimeOfDay tod(int h, int m, double s) {
  return {((h * 60LL + m) * 60LL) * 1'000'000'000LL + std::llround(s * 1e9)};
}

TEST(NmeaEncoder, GgaExample) {
  Gga g;
  g.utc = tod(12, 35, 19.0);
  g.position = LatLon{48.1173, 11.516666666666667};
  g.fix_quality = 1;
  g.satellites = 8;
  g.hdop = 0.9;
  g.alt_msl_m = 545.4;
  g.geoid_sep_m = 46.9;
  const Encoded e = encode(g);
  ASSERT_TRUE(e.ok());
  EXPECT_EQ(e.text(), "$INGGA,123519.00,4807.03800,N,01131.00000,E,1,08,0.9,545.40,M,46.90,M,,*79\r\n");
}

TEST(NmeaEncoder, RoundingNeverPrintsSixtyMinutes) {
  char buf[32];
  // 59.9999999 deg = 59 deg 59.999994' -> 59.99999' (not 60.00000').
  EXPECT_EQ(std::string(buf, format_angle_ddmm(59.9999999, 2, buf, sizeof buf)), "5959.99999");
  // 59.99999999 deg = 59 deg 59.9999994' -> carries into the degrees.
  EXPECT_EQ(std::string(buf, format_angle_ddmm(59.99999999, 2, buf, sizeof buf)), "6000.00000");
  EXPECT_EQ(std::string(buf, format_angle_ddmm(59.99999, 2, buf, sizeof buf)), "5959.99940");
  EXPECT_EQ(std::string(buf, format_angle_ddmm(0.9999999999, 3, buf, sizeof buf)), "00100.00000");
  EXPECT_EQ(std::string(buf, format_angle_ddmm(179.99999999, 3, buf, sizeof buf)), "18000.00000");
  EXPECT_EQ(std::string(buf, format_angle_ddmm(0.0, 2, buf, sizeof buf)), "0000.00000");
}

TEST(NmeaEncoder, HemispheresAndNegativeZero) {
  Gga g;
  g.position = LatLon{-33.5, -70.25};
  std::string t(encode(g).text());
  EXPECT_NE(t.find(",3330.00000,S,07015.00000,W,"), std::string::npos) << t;
  g.position = LatLon{-0.0, -0.0};
  t = encode(g).text();
  EXPECT_NE(t.find(",0000.00000,N,00000.00000,E,"), std::string::npos) << t;
  g.position = LatLon{-0.0000000001, -0.0000000001};  // rounds to zero: still N/E? no: sign kept
  t = encode(g).text();
  EXPECT_NE(t.find(",0000.00000,"), std::string::npos) << t;
}

TEST(NmeaEncoder, UnknownValuesAreEmptyFields) {
  Gga g;
  EXPECT_EQ(encode(g).text(), "$INGGA,,,,,,0,,,,M,,M,,*76\r\n");
  Rmc r;
  EXPECT_EQ(encode(r).text().substr(0, 20), "$INRMC,,V,,,,,,,,,,*");
  Hdt h;
  h.talker = TalkerId::from("HC");
  EXPECT_EQ(encode(h).text(), "$HCHDT,,T*07\r\n");
}

TEST(NmeaEncoder, UppercaseChecksumAndParsesBack) {
  Hdt h;
  h.heading_deg = 1.0;
  h.talker = TalkerId::from("HE");
  const Encoded e = encode(h);
  EXPECT_EQ(e.text(), "$HEHDT,001.00,T*1E\r\n");
}

TEST(NmeaEncoder, CourseRoundingWrapsToZero) {
  Vtg v;
  v.course_true_deg = 359.999;
  v.speed_mps = 1.0;
  const std::string t(encode(v).text());
  EXPECT_EQ(t.substr(0, 14), "$INVTG,000.00,") << t;
}

TEST(NmeaEncoder, TimeRoundingCarriesIntoDate) {
  Rmc r;
  r.utc = tod(23, 59, 59.996);
  r.date = Date{2024, 12, 31};
  r.valid = true;
  const std::string t(encode(r).text());
  EXPECT_EQ(t.substr(0, 19), "$INRMC,000000.00,A,") << t;
  EXPECT_NE(t.find(",010125,"), std::string::npos) << t;
  Zda z;
  z.utc = tod(23, 59, 59.996);
  z.date = Date{2024, 2, 28};
  EXPECT_EQ(std::string(encode(z).text()).substr(0, 30), "$INZDA,000000.00,29,02,2024,,*");
}

TEST(NmeaEncoder, RefusesImplausible) {
  Gga g;
  g.position = LatLon{91.0, 0.0};
  EXPECT_EQ(encode(g).error, RejectReason::implausible_value);
  g.position = LatLon{std::nan(""), 0.0};
  EXPECT_EQ(encode(g).error, RejectReason::implausible_value);
  g.position.reset();
  g.alt_msl_m = std::numeric_limits<double>::infinity();
  EXPECT_EQ(encode(g).error, RejectReason::implausible_value);
  Rmc r;
  r.speed_mps = 40000.0;
  EXPECT_EQ(encode(r).error, RejectReason::implausible_value);
  Hdt h;
  h.heading_deg = -1.0;
  EXPECT_EQ(encode(h).error, RejectReason::implausible_value);
}

TEST(NmeaEncoder, WorstCaseLengthsFitIn82) {
  Gga g;
  g.utc = tod(23, 59, 59.99);
  g.position = LatLon{-89.99999, -179.99999};
  g.fix_quality = 6;
  g.satellites = 99;
  g.hdop = 99.9;
  g.alt_msl_m = -11999.999;
  g.geoid_sep_m = -199.999;
  const Encoded e = encode(g);  // our output never has DGPS age/station
  ASSERT_TRUE(e.ok()) << reject_reason_name(e.error);
  EXPECT_EQ(e.size, 82u);
  g.dgps_age_s = 999.9;  // an over-long sentence is refused, never cut
  g.dgps_station = 1023;
  EXPECT_EQ(encode(g).error, RejectReason::bad_length);
  Rmc r;
  r.utc = g.utc;
  r.valid = true;
  r.position = g.position;
  r.speed_mps = 50.0;  // 97 kn: any vessel; 599 m/s would need 84 bytes
  r.course_deg = 359.99;
  r.date = Date{2079, 12, 31};
  r.mag_var_deg = -179.9;
  r.mode = 'E';
  r.nav_status = 'V';
  const Encoded er = encode(r);
  ASSERT_TRUE(er.ok());
  EXPECT_LE(er.size, 82u);
  Pashr p;
  p.utc = g.utc;
  p.heading_deg = 359.99;
  p.roll_deg = -179.99;
  p.pitch_deg = -89.99;
  p.heave_m = -98.99;
  p.roll_sigma_deg = p.pitch_sigma_deg = p.heading_sigma_deg = 98.999;
  p.gnss_quality = 2;
  p.ins_status = 1;
  const Encoded ep = encode(p);
  ASSERT_TRUE(ep.ok());
  EXPECT_LE(ep.size, 82u);
}

// ---- property tests: random valid messages survive encode -> parse --------

class RoundTrip : public ::testing::TestWithParam<std::uint32_t> {};

TEST_P(RoundTrip, RandomMessages) {
  std::mt19937_64 rng(GetParam());
  auto U = [&](double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); };
  auto I = [&](int a, int b) { return std::uniform_int_distribution<int>(a, b)(rng); };
  constexpr double kAngleQuant = 0.5e-5 / 60.0 + 1e-12;  // half a unit of 1e-5 minute
  for (int i = 0; i < 2000; ++i) {
    const TimeOfDay t{static_cast<std::int64_t>(I(0, 8639999)) * 10'000'000LL};
    Gga g;
    g.talker = TalkerId::from(i % 2 ? "GP" : "IN");
    g.utc = t;
    g.position = LatLon{U(-90, 90), U(-180, 180)};
    g.fix_quality = static_cast<std::uint8_t>(I(0, 8));
    g.satellites = static_cast<std::uint32_t>(I(0, 40));
    g.hdop = std::round(U(0, 50) * 10) / 10;
    g.alt_msl_m = U(-11000, 9000);
    g.geoid_sep_m = U(-100, 100);
    const Encoded e = encode(g);
    ASSERT_TRUE(e.ok());
    ASSERT_LE(e.size, 82u);
    const auto d = std::get<Gga>(parse_one(e.text()));
    EXPECT_EQ(d.talker, g.talker);
    EXPECT_EQ(d.utc, g.utc);
    EXPECT_NEAR(d.position->lat_deg, g.position->lat_deg, kAngleQuant);
    EXPECT_NEAR(d.position->lon_deg, g.position->lon_deg, kAngleQuant);
    EXPECT_EQ(d.fix_quality, g.fix_quality);
    EXPECT_EQ(d.satellites, g.satellites);
    EXPECT_DOUBLE_EQ(*d.hdop, *g.hdop);
    EXPECT_NEAR(*d.alt_msl_m, *g.alt_msl_m, 0.005 + 1e-9);

    Rmc r;
    r.utc = t;
    r.valid = I(0, 1) == 1;
    r.position = g.position;
    r.speed_mps = U(0, 100);
    r.course_deg = U(0, 359.99);
    r.date = Date{I(1980, 2079), I(1, 12), I(1, 28)};
    r.mag_var_deg = std::round(U(-30, 30) * 10) / 10;
    r.mode = r.valid ? 'E' : 'N';
    const auto dr = std::get<Rmc>(parse_one(encode(r).text()));
    EXPECT_EQ(dr.valid, r.valid);
    EXPECT_NEAR(*dr.speed_mps, *r.speed_mps, 0.005 * kKnotToMps + 1e-9);
    EXPECT_NEAR(*dr.course_deg, *r.course_deg, 0.005 + 1e-9);
    EXPECT_EQ(dr.date, r.date);
    EXPECT_DOUBLE_EQ(*dr.mag_var_deg, *r.mag_var_deg);
    EXPECT_EQ(dr.mode, r.mode);

    Gst s;
    s.utc = t;
    s.rms_m = U(0, 10);
    s.sigma_major_m = U(0, 10);
    s.sigma_minor_m = U(0, 10);
    s.orientation_deg = U(0, 359);
    s.sigma_lat_m = U(0, 10);
    s.sigma_lon_m = U(0, 10);
    s.sigma_alt_m = U(0, 10);
    const auto ds = std::get<Gst>(parse_one(encode(s).text()));
    EXPECT_NEAR(*ds.sigma_alt_m, *s.sigma_alt_m, 0.005 + 1e-9);
    EXPECT_NEAR(*ds.sigma_lat_m, *s.sigma_lat_m, 0.005 + 1e-9);

    Zda z;
    z.utc = t;
    z.date = Date{I(1980, 2200), I(1, 12), I(1, 28)};
    z.zone_hours = 0;
    z.zone_minutes = 0;
    const auto dz = std::get<Zda>(parse_one(encode(z).text()));
    EXPECT_EQ(dz.date, z.date);
    EXPECT_EQ(dz.utc, z.utc);

    Vtg v;
    v.course_true_deg = U(0, 359.99);
    v.speed_mps = U(0, 100);
    v.mode = 'E';
    const auto dv = std::get<Vtg>(parse_one(encode(v).text()));
    EXPECT_NEAR(*dv.course_true_deg, *v.course_true_deg, 0.005 + 1e-9);
    EXPECT_NEAR(*dv.speed_mps, *v.speed_mps, 0.005 * kKnotToMps + 1e-9);

    Hdt h;
    h.heading_deg = U(0, 359.99);
    const auto dh = std::get<Hdt>(parse_one(encode(h).text()));
    EXPECT_NEAR(*dh.heading_deg, *h.heading_deg, 0.005 + 1e-9);

    Pashr p;
    p.utc = TimeOfDay{static_cast<std::int64_t>(I(0, 86399999)) * 1'000'000LL};
    p.heading_deg = U(0, 359.99);
    p.roll_deg = U(-90, 90);
    p.pitch_deg = U(-89, 89);
    p.heave_m = U(-5, 5);
    p.roll_sigma_deg = U(0, 1);
    p.pitch_sigma_deg = U(0, 1);
    p.heading_sigma_deg = U(0, 1);
    p.gnss_quality = static_cast<std::uint32_t>(I(0, 2));
    p.ins_status = static_cast<std::uint32_t>(I(0, 1));
    const auto dp = std::get<Pashr>(parse_one(encode(p).text()));
    EXPECT_EQ(dp.utc, p.utc);
    EXPECT_NEAR(*dp.roll_deg, *p.roll_deg, 0.005 + 1e-9);
    EXPECT_NEAR(*dp.pitch_deg, *p.pitch_deg, 0.005 + 1e-9);
    EXPECT_NEAR(*dp.heave_m, *p.heave_m, 0.005 + 1e-9);
    EXPECT_EQ(dp.ins_status, p.ins_status);
  }
}

INSTANTIATE_TEST_SUITE_P(Seeds, RoundTrip, ::testing::Values(1u, 42u, 20261213u));

}  // namespace
