// SPDX-License-Identifier: Apache-2.0
// Real receivers' odd optional fields must never cost the sentence (gpsd's
// policy, which decodes every one of these): one test per quirk, each on a
// sentence written here with a correct checksum. The optional field becomes
// absent and is counted by field and reason; an impossible position makes the
// position absent and the fix invalid, the time and the other fields stay.
// Only a broken checksum, a truncated sentence or an unreadable essential
// field (the time) rejects a sentence.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "drivers/nmea/encoder.hpp"
#include "drivers/nmea/parser.hpp"
#include "tests/drivers/nmea_sentence_text.hpp"

using namespace drivers;
using namespace drivers::nmea;

namespace {

using test_support::with_cs;

struct Parsed {
  std::vector<Message> msgs;
  RejectCounters rejects;
  FieldCounters fields;
};

Parsed parse_body(std::string_view body) {
  const std::string text = with_cs(body);
  NmeaParser p;
  Parsed r;
  p.feed(RxChunk{{reinterpret_cast<const std::uint8_t*>(text.data()), text.size()}, 1},
         [&](const Message& m, const Sentence&) { r.msgs.push_back(m); });
  p.finish();
  r.rejects = p.counters();
  r.fields = p.field_counters();
  return r;
}

template <class T>
T only(const Parsed& r) {
  EXPECT_EQ(r.rejects.total_rejected(), 0u);
  EXPECT_EQ(r.msgs.size(), 1u);
  if (r.msgs.size() != 1 || !std::holds_alternative<T>(r.msgs[0])) {
    ADD_FAILURE() << "no message of the expected type";
    return T{};
  }
  return std::get<T>(r.msgs[0]);
}

constexpr TimeOfDay kNoon{((12 * 60 + 35) * 60 + 19) * 1'000'000'000LL};

TEST(NmeaQuirks, RmcMagneticVariationUnknownMarker) {
  const Parsed r = parse_body("GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,999.9,E,A");
  const Rmc m = only<Rmc>(r);
  EXPECT_FALSE(m.mag_var_deg);
  EXPECT_TRUE(m.valid);
  ASSERT_TRUE(m.position);
  EXPECT_DOUBLE_EQ(*m.course_deg, 84.4);
  EXPECT_EQ(r.fields.count(Field::magnetic_variation, FieldIssue::out_of_range), 1u);
  EXPECT_EQ(r.fields.total(), 1u);
}

TEST(NmeaQuirks, RmcMagneticVariationWithoutHemisphere) {
  const Parsed r = parse_body("GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,003.1,,A");
  const Rmc m = only<Rmc>(r);
  EXPECT_FALSE(m.mag_var_deg);
  EXPECT_TRUE(m.valid);
  EXPECT_EQ(m.mode, 'A');
  EXPECT_EQ(r.fields.count(Field::magnetic_variation, FieldIssue::malformed), 1u);
}

TEST(NmeaQuirks, RmcMalformedDate) {
  for (const char* date : {"310294", "23o394", "2303945", "000000"}) {
    const Parsed r = parse_body(std::string("GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,") + date + ",003.1,W,A");
    const Rmc m = only<Rmc>(r);
    EXPECT_FALSE(m.date) << date;
    ASSERT_TRUE(m.utc) << date;
    EXPECT_EQ(*m.utc, kNoon);
    EXPECT_DOUBLE_EQ(*m.mag_var_deg, -3.1);
    EXPECT_EQ(r.fields.count(Field::date, FieldIssue::malformed), 1u) << date;
  }
}

TEST(NmeaQuirks, NoFixRmcWithImpossibleLatitude) {
  // 89 deg 60' is not a latitude; the receiver has no fix anyway.
  const Parsed r = parse_body("GPRMC,123519,V,8960.000,N,00000.000,E,,,230394,,,N");
  const Rmc m = only<Rmc>(r);
  EXPECT_FALSE(m.position);
  EXPECT_FALSE(m.valid);
  EXPECT_EQ(*m.utc, kNoon);
  ASSERT_TRUE(m.date);
  EXPECT_EQ(m.date->year, 1994);
  EXPECT_EQ(r.fields.count(Field::position, FieldIssue::out_of_range), 1u);
}

TEST(NmeaQuirks, ImpossiblePositionMakesAnActiveRmcInvalid) {
  const Parsed r = parse_body("GPRMC,123519,A,4807.038,N,36000.000,E,022.4,084.4,230394,003.1,W,A");
  const Rmc m = only<Rmc>(r);
  EXPECT_FALSE(m.position);
  EXPECT_FALSE(m.valid);  // status A, but nothing to navigate with
  EXPECT_DOUBLE_EQ(*m.speed_mps, 22.4 * kKnotToMps);
  EXPECT_EQ(r.fields.count(Field::position, FieldIssue::out_of_range), 1u);
}

TEST(NmeaQuirks, GgaWithLongitude360KeepsTimeAndQuality) {
  const Parsed r = parse_body("GPGGA,123519,4807.038,N,36000.000,E,1,08,0.9,545.4,M,46.9,M,,");
  const Gga g = only<Gga>(r);
  EXPECT_FALSE(g.position);
  EXPECT_FALSE(has_fix(g));
  EXPECT_EQ(*g.utc, kNoon);
  EXPECT_EQ(g.fix_quality, 1);
  EXPECT_DOUBLE_EQ(*g.hdop, 0.9);
  EXPECT_DOUBLE_EQ(*g.alt_msl_m, 545.4);
  EXPECT_EQ(r.fields.count(Field::position, FieldIssue::out_of_range), 1u);
}

TEST(NmeaQuirks, PositionWithoutHemisphereIsMalformed) {
  const Parsed r = parse_body("GPGGA,123519,4807.038,,01131.000,E,1,08,0.9,545.4,M,46.9,M,,");
  const Gga g = only<Gga>(r);
  EXPECT_FALSE(g.position);
  EXPECT_FALSE(has_fix(g));
  EXPECT_EQ(r.fields.count(Field::position, FieldIssue::malformed), 1u);
}

TEST(NmeaQuirks, GgaOptionalFieldsOneByOne) {
  // HDOP 150, altitude 999999 m, geoid separation 300 m, age "x", station 2000:
  // each dropped on its own, the fix itself stays usable.
  const Parsed r = parse_body("GPGGA,123519,4807.038,N,01131.000,E,2,08,150,999999,M,300.0,M,x,2000");
  const Gga g = only<Gga>(r);
  EXPECT_TRUE(has_fix(g));
  EXPECT_EQ(*g.satellites, 8u);
  EXPECT_FALSE(g.hdop);
  EXPECT_FALSE(g.alt_msl_m);
  EXPECT_FALSE(g.geoid_sep_m);
  EXPECT_FALSE(g.dgps_age_s);
  EXPECT_FALSE(g.dgps_station);
  EXPECT_EQ(r.fields.count(Field::hdop, FieldIssue::out_of_range), 1u);
  EXPECT_EQ(r.fields.count(Field::altitude, FieldIssue::out_of_range), 1u);
  EXPECT_EQ(r.fields.count(Field::geoid_separation, FieldIssue::out_of_range), 1u);
  EXPECT_EQ(r.fields.count(Field::dgps_age, FieldIssue::malformed), 1u);
  EXPECT_EQ(r.fields.count(Field::dgps_station, FieldIssue::out_of_range), 1u);
  EXPECT_EQ(r.fields.total(), 5u);
}

TEST(NmeaQuirks, GgaNonNumericAltitudeAndQuality) {
  const Parsed r = parse_body("GPGGA,123519,4807.038,N,01131.000,E,X,08,0.9,nan,M,46.9,M,,");
  const Gga g = only<Gga>(r);
  EXPECT_EQ(g.fix_quality, 0);  // unreadable quality: no fix claimed
  EXPECT_FALSE(has_fix(g));
  EXPECT_TRUE(g.position);
  EXPECT_FALSE(g.alt_msl_m);
  EXPECT_DOUBLE_EQ(*g.geoid_sep_m, 46.9);
  EXPECT_EQ(r.fields.count(Field::fix_quality, FieldIssue::malformed), 1u);
  EXPECT_EQ(r.fields.count(Field::altitude, FieldIssue::malformed), 1u);
}

TEST(NmeaQuirks, RmcCourseAndSpeedOutOfRange) {
  const Parsed r = parse_body("GPRMC,123519,A,4807.038,N,01131.000,E,2000.0,361.0,230394,003.1,W");
  const Rmc m = only<Rmc>(r);
  EXPECT_TRUE(m.valid);
  EXPECT_FALSE(m.speed_mps);
  EXPECT_FALSE(m.course_deg);
  EXPECT_EQ(r.fields.count(Field::speed, FieldIssue::out_of_range), 1u);
  EXPECT_EQ(r.fields.count(Field::course, FieldIssue::out_of_range), 1u);
}

TEST(NmeaQuirks, VtgHdtGstZdaOptionalFields) {
  const Vtg v = only<Vtg>(parse_body("GPVTG,054.7,T,abc,M,005.5,N,010.2,K,A"));
  EXPECT_DOUBLE_EQ(*v.course_true_deg, 54.7);
  EXPECT_FALSE(v.course_mag_deg);
  const Parsed h = parse_body("HEHDT,400.00,T");
  EXPECT_FALSE(only<Hdt>(h).heading_deg);
  EXPECT_EQ(h.fields.count(Field::heading, FieldIssue::out_of_range), 1u);
  const Gst g = only<Gst>(parse_body("GPGST,172814.0,0.006,0.023,0.020,273.6,-0.023,0.020,0.031"));
  EXPECT_FALSE(g.sigma_lat_m);
  EXPECT_DOUBLE_EQ(*g.sigma_lon_m, 0.020);
  const Parsed z = parse_body("GPZDA,201530.00,30,02,2002,25,00");
  const Zda zda = only<Zda>(z);
  EXPECT_FALSE(zda.date);
  EXPECT_FALSE(zda.zone_hours);
  EXPECT_EQ(*zda.zone_minutes, 0);
  EXPECT_TRUE(zda.utc);
  EXPECT_EQ(z.fields.count(Field::date, FieldIssue::out_of_range), 1u);
  EXPECT_EQ(z.fields.count(Field::zone, FieldIssue::out_of_range), 1u);
}

TEST(NmeaQuirks, OnlyChecksumTruncationAndEssentialFieldsReject) {
  {  // broken checksum
    std::string s = with_cs("GPRMC,123519,A,4807.038,N,01131.000,E,022.4,084.4,230394,999.9,E,A");
    s[s.find('*') + 1] ^= 1;
    NmeaParser p;
    std::size_t n = 0;
    p.feed(RxChunk{{reinterpret_cast<const std::uint8_t*>(s.data()), s.size()}, 1},
           [&](const Message&, const Sentence&) { ++n; });
    EXPECT_EQ(n, 0u);
    EXPECT_EQ(p.counters().count(RejectReason::bad_checksum), 1u);
    EXPECT_EQ(p.field_counters().total(), 0u);
  }
  // Truncated: fewer fields than the layout has.
  EXPECT_EQ(parse_body("GPGGA,123519,4807.038,N,01131.000").rejects.count(RejectReason::malformed), 1u);
  // The time of a GGA is essential: unreadable -> the sentence goes.
  const Parsed t = parse_body("GPGGA,12:35:19,4807.038,N,01131.000,E,1,08,0.9,545.4,M,46.9,M,,");
  EXPECT_TRUE(t.msgs.empty());
  EXPECT_EQ(t.rejects.count(RejectReason::malformed), 1u);
  EXPECT_EQ(t.fields.total(), 0u);  // nothing counted for a rejected sentence
}

TEST(NmeaQuirks, LongInputLinesAcceptedOutputStaysWithin82) {
  // High-precision GGAs of 100+ characters (beyond NMEA 0183's 82) are read.
  const std::string with_dgps =
      "GNGGA,123519.000000,4807.0380000001,N,01131.0000000001,E,4,32,0.512345,545.456789,M,46.912345,M,1.234567,0123";
  const std::string without_dgps =
      "GNGGA,123519.000000,4807.0380000001,N,01131.0000000001,E,4,32,0.512345,545.456789,M,46.912345,M,,";
  for (const std::string& body : {with_dgps, without_dgps}) {
    ASSERT_GT(with_cs(body).size(), kMaxOutputLength);
    EXPECT_TRUE(has_fix(only<Gga>(parse_body(body))));
  }
  // Written back, a sentence is at most 82 characters: one that would be
  // longer (the DGPS fields make it 83) is refused, never cut.
  const Encoded fits = encode(only<Gga>(parse_body(without_dgps)));
  ASSERT_TRUE(fits.ok()) << reject_reason_name(fits.error);
  EXPECT_LE(fits.text().size(), kMaxOutputLength);
  const Encoded too_long = encode(only<Gga>(parse_body(with_dgps)));
  EXPECT_EQ(too_long.error, RejectReason::bad_length);
  EXPECT_TRUE(too_long.text().empty());
}

}  // namespace
