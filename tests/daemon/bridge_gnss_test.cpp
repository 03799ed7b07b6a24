// SPDX-License-Identifier: Apache-2.0
// NMEA GNSS -> nav:: measurements (daemon/bridge/gnss_bridge.hpp): geoid, GST sigma selection,
// velocity from speed + course, heading, UTC time sentences, refusals. Values hand-computed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "daemon/bridge/gnss_bridge.hpp"

namespace {

namespace nmea = drivers::nmea;
using navd::BridgeReject;
using navd::GnssAssembler;
using navd::ValidityTime;

constexpr double kDeg = M_PI / 180.0;
constexpr std::int64_t kS = 1'000'000'000LL;

navd::SensorOptions gnss() {
  navd::SensorOptions s;
  s.kind = navd::SensorKind::gnss;
  s.latency_s = 0.08;
  s.gnss.sigma_horizontal_m = 2.0;
  s.gnss.sigma_vertical_m = 4.0;
  s.gnss.sigma_velocity_mps = 0.15;
  s.gnss.sigma_heading_rad = 0.3 * kDeg;
  s.gnss.default_geoid_separation_m = 3.0;
  return s;
}

nmea::TimeOfDay tod(int h, int m, double s) { return {(h * 3600LL + m * 60LL) * kS + std::llround(s * 1e9)}; }

nmea::Gga gga(nmea::TimeOfDay t, std::int64_t t_rx_ns) {
  nmea::Gga g;
  g.t_rx_ns = t_rx_ns;
  g.utc = t;
  g.position = nmea::LatLon{43.5, -10.25};
  g.fix_quality = 1;
  g.satellites = 9;
  g.hdop = 1.2;
  g.alt_msl_m = 10.0;
  g.geoid_sep_m = 47.5;
  return g;
}

nmea::Gst gst(nmea::TimeOfDay t, std::int64_t t_rx_ns, double sn, double se, double sd) {
  nmea::Gst g;
  g.t_rx_ns = t_rx_ns;
  g.utc = t;
  g.sigma_lat_m = sn;
  g.sigma_lon_m = se;
  g.sigma_alt_m = sd;
  return g;
}

TEST(GnssBridge, GgaToAntennaPositionWithGeoid) {
  const GnssAssembler a(gnss());
  const auto r = a.on_gga(gga(tod(12, 0, 1.5), 100 * kS));
  ASSERT_TRUE(r) << navd::to_string(r.reject);
  const nav::GnssPosition& p = r.value->m;
  EXPECT_DOUBLE_EQ(p.antenna.lat_rad, 43.5 * kDeg);
  EXPECT_DOUBLE_EQ(p.antenna.lon_rad, -10.25 * kDeg);
  EXPECT_DOUBLE_EQ(p.antenna.h_m, 57.5);  // 10 m MSL + 47.5 m geoid above the ellipsoid
  EXPECT_DOUBLE_EQ(p.geoid_separation_m, 47.5);  // kept with the fix for the MSL altitude navd sends
  EXPECT_EQ(p.fix_quality, 1);
  EXPECT_EQ(p.satellites, 9);
  EXPECT_DOUBLE_EQ(p.hdop, 1.2);
  // No GST yet: the configured sigma.
  EXPECT_EQ(p.sigma_ned_m, nav::Vec3(2.0, 2.0, 4.0));
  // Time hint: the GGA's UTC time of day; the fallback is rx - latency_s.
  const ValidityTime& w = r.value->when;
  EXPECT_EQ(w.source, ValidityTime::Source::utc_time_of_day);
  EXPECT_EQ(w.utc_ns, (12 * 3600LL + 1) * kS + 500'000'000);
  EXPECT_EQ(w.t_rx_ns, 100 * kS);
  EXPECT_EQ(w.latency_ns, 80'000'000);

  auto g = gga(tod(12, 0, 1.5), 100 * kS);
  g.geoid_sep_m.reset();  // receiver left field 11 empty: the configured separation
  EXPECT_DOUBLE_EQ(a.on_gga(g).value->m.antenna.h_m, 13.0);
  EXPECT_DOUBLE_EQ(a.on_gga(g).value->m.geoid_separation_m, 3.0);
  g.utc.reset();  // no time field: receive stamp minus latency
  EXPECT_EQ(a.on_gga(g).value->when.source, ValidityTime::Source::rx_minus_latency);
}

TEST(GnssBridge, NoFixAndRefusals) {
  const GnssAssembler a(gnss());
  auto g = gga(tod(0, 0, 0), 0);
  g.fix_quality = 0;
  EXPECT_EQ(a.on_gga(g).reject, BridgeReject::no_fix);
  for (std::uint8_t q : {6, 7, 9}) {
    g.fix_quality = q;
    EXPECT_EQ(a.on_gga(g).reject, BridgeReject::no_fix) << int(q);
  }
  for (std::uint8_t q : {1, 2, 4, 5, 8}) {
    g.fix_quality = q;
    EXPECT_TRUE(a.on_gga(g)) << int(q);
  }
  g = gga(tod(0, 0, 0), 0);
  g.position.reset();
  EXPECT_EQ(a.on_gga(g).reject, BridgeReject::no_fix);
  g = gga(tod(0, 0, 0), 0);
  g.alt_msl_m.reset();
  EXPECT_EQ(a.on_gga(g).reject, BridgeReject::missing_field);
  g = gga(tod(0, 0, 0), 0);
  g.alt_msl_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(a.on_gga(g).reject, BridgeReject::non_finite);
  g.alt_msl_m = 200000.0;
  EXPECT_EQ(a.on_gga(g).reject, BridgeReject::implausible_value);
  g = gga(tod(0, 0, 0), 0);
  g.position->lat_deg = 91.0;
  EXPECT_EQ(a.on_gga(g).reject, BridgeReject::implausible_value);
}

TEST(GnssBridge, GstOfTheSameOrPreviousSecondSetsSigma) {
  GnssAssembler a(gnss());
  a.on_gst(gst(tod(12, 0, 0), 100 * kS, 0.5, 0.7, 1.1));
  // Previous second (GST follows its GGA: the last epoch's).
  EXPECT_EQ(a.on_gga(gga(tod(12, 0, 1), 101 * kS)).value->m.sigma_ned_m, nav::Vec3(0.5, 0.7, 1.1));
  // Same second.
  EXPECT_EQ(a.on_gga(gga(tod(12, 0, 0), 100 * kS)).value->m.sigma_ned_m, nav::Vec3(0.5, 0.7, 1.1));
  // Two seconds later: too old (the GST belongs to an epoch before a gap).
  EXPECT_EQ(a.on_gga(gga(tod(12, 0, 2), 102 * kS)).value->m.sigma_ned_m, nav::Vec3(2.0, 2.0, 4.0));
  // Same UTC but received long ago (receiver repeating a stale time): rx age > gst_max_age_s.
  EXPECT_EQ(a.on_gga(gga(tod(12, 0, 1), 103 * kS)).value->m.sigma_ned_m, nav::Vec3(2.0, 2.0, 4.0));
  // Across midnight: GST 23:59:59.5, GGA 00:00:00.5.
  a.on_gst(gst(tod(23, 59, 59.5), 200 * kS, 0.3, 0.3, 0.6));
  EXPECT_EQ(a.on_gga(gga(tod(0, 0, 0.5), 201 * kS)).value->m.sigma_ned_m, nav::Vec3(0.3, 0.3, 0.6));
  // GST without altitude sigma: that axis from the configuration; 0.00 is floored at 1 cm.
  nmea::Gst partial = gst(tod(1, 0, 0), 300 * kS, 0.0, 0.4, 0.0);
  partial.sigma_alt_m.reset();
  a.on_gst(partial);
  EXPECT_EQ(a.on_gga(gga(tod(1, 0, 0.2), 300 * kS + 200'000'000)).value->m.sigma_ned_m, nav::Vec3(0.01, 0.4, 4.0));
}

TEST(GnssBridge, HdopScalingOfTheConfiguredSigma) {
  navd::SensorOptions s = gnss();
  s.gnss.scale_sigma_by_hdop = true;  // [sensor.gnss] scale_sigma_by_hdop
  const GnssAssembler a(s);
  auto g = gga(tod(0, 0, 0), 0);
  g.hdop = 2.5;
  EXPECT_EQ(a.on_gga(g).value->m.sigma_ned_m, nav::Vec3(5.0, 5.0, 10.0));
  g.hdop = 0.7;  // better than 1: the configured values are a floor
  EXPECT_EQ(a.on_gga(g).value->m.sigma_ned_m, nav::Vec3(2.0, 2.0, 4.0));
}

TEST(GnssBridge, RmcSpeedAndCourseAt45Degrees) {
  const GnssAssembler a(gnss());
  nmea::Rmc r;
  r.t_rx_ns = 7 * kS;
  r.utc = tod(0, 0, 7);
  r.valid = true;
  r.speed_mps = 2.0;
  r.course_deg = 45.0;
  auto v = a.on_rmc(r);
  ASSERT_TRUE(v) << navd::to_string(v.reject);
  EXPECT_NEAR(v.value->m.v_n_mps.x(), std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(v.value->m.v_n_mps.y(), std::sqrt(2.0), 1e-15);
  EXPECT_EQ(v.value->m.v_n_mps.z(), 0.0);
  EXPECT_FALSE(v.value->m.has_vertical);
  EXPECT_EQ(v.value->m.sigma_ned_mps.x(), 0.15);
  EXPECT_EQ(v.value->when.source, ValidityTime::Source::utc_time_of_day);
  EXPECT_EQ(v.value->when.utc_ns, 7 * kS);
  r.course_deg = 225.0;  // south-west
  v = a.on_rmc(r);
  EXPECT_NEAR(v.value->m.v_n_mps.x(), -std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(v.value->m.v_n_mps.y(), -std::sqrt(2.0), 1e-15);

  r.speed_mps = 0.4;  // below min_speed_for_course_mps (0.5)
  EXPECT_EQ(a.on_rmc(r).reject, BridgeReject::course_undefined);
  r.speed_mps = 2.0;
  r.course_deg.reset();
  EXPECT_EQ(a.on_rmc(r).reject, BridgeReject::missing_field);
  r.course_deg = 361.0;
  EXPECT_EQ(a.on_rmc(r).reject, BridgeReject::implausible_value);
  r.course_deg = 45.0;
  r.valid = false;
  EXPECT_EQ(a.on_rmc(r).reject, BridgeReject::status_void);
  auto no_vel = gnss();
  no_vel.gnss.use_velocity = false;
  r.valid = true;
  EXPECT_EQ(GnssAssembler(no_vel).on_rmc(r).reject, BridgeReject::unused_by_config);
}

TEST(GnssBridge, VtgAndHdt) {
  const GnssAssembler a(gnss());
  nmea::Vtg v;
  v.t_rx_ns = 9 * kS;
  v.course_true_deg = 135.0;
  v.speed_mps = 1.0;
  v.mode = 'A';
  const auto r = a.on_vtg(v);
  ASSERT_TRUE(r);
  EXPECT_NEAR(r.value->m.v_n_mps.x(), -std::sqrt(0.5), 1e-15);
  EXPECT_NEAR(r.value->m.v_n_mps.y(), std::sqrt(0.5), 1e-15);
  EXPECT_EQ(r.value->when.source, ValidityTime::Source::rx_minus_latency);
  EXPECT_EQ(r.value->when.rx_based().ns, 9 * kS - 80'000'000);
  v.mode = 'N';
  EXPECT_EQ(a.on_vtg(v).reject, BridgeReject::status_void);

  nmea::Hdt h;
  h.t_rx_ns = 3 * kS;
  h.heading_deg = 270.0;
  const auto hd = a.on_hdt(h);
  ASSERT_TRUE(hd);
  EXPECT_NEAR(hd.value->m.heading_rad, -M_PI / 2, 1e-15);  // wrapped to (-pi, pi]
  EXPECT_DOUBLE_EQ(hd.value->m.sigma_rad, 0.3 * kDeg);
  h.heading_deg = 400.0;
  EXPECT_EQ(a.on_hdt(h).reject, BridgeReject::implausible_value);
  h.heading_deg.reset();
  EXPECT_EQ(a.on_hdt(h).reject, BridgeReject::missing_field);
  auto no_hdt = gnss();
  no_hdt.gnss.use_heading = false;
  h.heading_deg = 10.0;
  EXPECT_EQ(GnssAssembler(no_hdt).on_hdt(h).reject, BridgeReject::unused_by_config);
}

TEST(GnssBridge, UtcTimeSentences) {
  nmea::Zda z;
  z.t_rx_ns = 42;
  z.utc = tod(0, 0, 1.25);
  z.date = nmea::Date{2026, 1, 1};
  const auto u = GnssAssembler::utc_time(z);
  ASSERT_TRUE(u);
  EXPECT_EQ(u->kind, navd::UtcTimeSentence::Kind::zda);
  EXPECT_EQ(u->utc_unix_ns, 1'767'225'601'250'000'000LL);  // 2026-01-01T00:00:01.25Z
  EXPECT_EQ(u->t_rx_ns, 42);
  z.date = nmea::Date{2024, 2, 29};
  z.utc = tod(12, 34, 56);
  EXPECT_EQ(GnssAssembler::utc_time(z)->utc_unix_ns, 1'709'210'096LL * kS);
  z.date = nmea::Date{2026, 2, 30};
  EXPECT_FALSE(GnssAssembler::utc_time(z));
  z.date.reset();
  EXPECT_FALSE(GnssAssembler::utc_time(z));

  nmea::Rmc r;
  r.utc = tod(0, 0, 1);
  r.date = nmea::Date{2026, 1, 1};
  r.valid = false;  // void: the receiver's time is not trusted
  EXPECT_FALSE(GnssAssembler::utc_time(r));
  r.valid = true;
  EXPECT_EQ(GnssAssembler::utc_time(r)->kind, navd::UtcTimeSentence::Kind::rmc);
}

TEST(GnssBridge, FeedDispatchesAndKeepsTheGst) {
  GnssAssembler a(gnss());
  EXPECT_EQ(a.feed(nmea::Message{gst(tod(5, 0, 0), kS, 0.8, 0.9, 1.0)}).reject, BridgeReject::none);
  navd::GnssOutput o = a.feed(nmea::Message{gga(tod(5, 0, 1), 2 * kS)});
  ASSERT_TRUE(o.position);
  EXPECT_EQ(o.position->m.sigma_ned_m, nav::Vec3(0.8, 0.9, 1.0));
  EXPECT_FALSE(o.velocity || o.heading || o.utc_time);

  auto none = gga(tod(5, 0, 2), 3 * kS);
  none.fix_quality = 0;
  o = a.feed(nmea::Message{none});
  EXPECT_FALSE(o.position);
  EXPECT_EQ(o.reject, BridgeReject::no_fix);

  nmea::Rmc r;
  r.utc = tod(5, 0, 2);
  r.date = nmea::Date{2026, 1, 1};
  r.valid = true;  // time, no speed: a UTC time and a missing_field velocity
  o = a.feed(nmea::Message{r});
  EXPECT_TRUE(o.utc_time);
  EXPECT_FALSE(o.velocity);
  EXPECT_EQ(o.reject, BridgeReject::missing_field);
  o = a.feed(nmea::Message{nmea::Other{}});
  EXPECT_EQ(o.reject, BridgeReject::none);
  EXPECT_FALSE(o.position || o.velocity || o.heading || o.utc_time);
}

}  // namespace
