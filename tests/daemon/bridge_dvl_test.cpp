// SPDX-License-Identifier: Apache-2.0
// DVL reports -> nav::DvlVelocity (daemon/bridge/dvl_bridge.hpp): Water Linked validity,
// covariance, mounting rotation and time hints; PD6 axis mapping and signs. Hand-computed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "daemon/bridge/dvl_bridge.hpp"

namespace {

namespace dvl = drivers::dvl;
using navd::BridgeReject;
using navd::DvlBridge;
using navd::DvlOptions;
using navd::ValidityTime;

constexpr std::int64_t kMs = 1'000'000LL;

navd::SensorOptions dvl_sensor(DvlOptions::TovPolicy policy = DvlOptions::TovPolicy::never, double yaw_deg = 0) {
  navd::SensorOptions s;
  s.kind = navd::SensorKind::dvl;
  s.latency_s = 0.15;
  s.dvl.tov_policy = policy;
  s.dvl.transport_latency_s = 0.01;
  s.mounting_rpy_rad = {0, 0, yaw_deg * M_PI / 180.0};
  return s;
}

dvl::WlVelocity wl() {
  dvl::WlVelocity v;
  v.t_rx_ns = 50'000 * kMs;
  v.velocity_mps = {1.0, -0.2, 0.05};
  v.velocity_valid = true;
  v.has_covariance = true;
  v.covariance_m2ps2 = {1e-4, 1e-6, 0, 1e-6, 4e-4, 0, 0, 0, 9e-4};
  v.altitude_m = 12.5;
  return v;
}

TEST(DvlBridge, WaterLinkedVelocityCovarianceAltitude) {
  const auto r = DvlBridge(dvl_sensor()).map(wl());
  ASSERT_TRUE(r) << navd::to_string(r.reject);
  const nav::DvlVelocity& m = r.value->m;
  EXPECT_TRUE(m.valid);
  EXPECT_EQ(m.v_d_mps, nav::Vec3(1.0, -0.2, 0.05));  // WL: x fwd, y right, z down, as sent
  EXPECT_TRUE(m.has_covariance);
  EXPECT_EQ(m.cov_d(0, 0), 1e-4);
  EXPECT_EQ(m.cov_d(1, 1), 4e-4);
  EXPECT_EQ(m.cov_d(0, 1), 1e-6);
  EXPECT_EQ(m.cov_d(2, 2), 9e-4);
  EXPECT_EQ(m.altitude_m, 12.5);
}

TEST(DvlBridge, ValidityFromStatusAndAltitude) {
  const DvlBridge b(dvl_sensor());
  auto v = wl();
  v.altitude_m = 0.2;  // below min_altitude_m 0.3: too close to the bottom
  auto r = b.map(v);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r.value->m.valid);
  EXPECT_FALSE(r.value->m.has_covariance);
  v.altitude_m.reset();  // altitude unknown: the DVL's own flag decides
  EXPECT_TRUE(b.map(v).value->m.valid);
  EXPECT_EQ(b.map(v).value->m.altitude_m, -1.0);
  v.velocity_valid = false;
  v.velocity_mps = {std::numeric_limits<double>::quiet_NaN(), 0, 0};  // placeholder numbers
  r = b.map(v);
  ASSERT_TRUE(r);
  EXPECT_FALSE(r.value->m.valid);
  EXPECT_EQ(r.value->m.v_d_mps, nav::Vec3::Zero());
}

TEST(DvlBridge, CovarianceOnlyWhenUsableAndWanted) {
  auto v = wl();
  auto no_cov = dvl_sensor();
  no_cov.dvl.use_covariance = false;
  EXPECT_FALSE(DvlBridge(no_cov).map(v).value->m.has_covariance);
  v.covariance_m2ps2 = {};  // sent as zeros: would be an infinite weight
  EXPECT_FALSE(DvlBridge(dvl_sensor()).map(v).value->m.has_covariance);
  v.has_covariance = false;
  EXPECT_FALSE(DvlBridge(dvl_sensor()).map(v).value->m.has_covariance);
}

TEST(DvlBridge, MountingYaw90RotatesVelocityAndCovariance) {
  // DVL x axis toward starboard: v_d = Rz(90) v_s = (-vy, vx, vz); cov rotated C P C^T swaps x/y.
  const auto r = DvlBridge(dvl_sensor(DvlOptions::TovPolicy::never, 90)).map(wl());
  ASSERT_TRUE(r);
  const nav::DvlVelocity& m = r.value->m;
  EXPECT_NEAR(m.v_d_mps.x(), 0.2, 1e-15);
  EXPECT_NEAR(m.v_d_mps.y(), 1.0, 1e-15);
  EXPECT_NEAR(m.v_d_mps.z(), 0.05, 1e-15);
  EXPECT_NEAR(m.cov_d(0, 0), 4e-4, 1e-18);
  EXPECT_NEAR(m.cov_d(1, 1), 1e-4, 1e-18);
  EXPECT_NEAR(m.cov_d(0, 1), -1e-6, 1e-18);
  EXPECT_NEAR(m.cov_d(2, 2), 9e-4, 1e-18);
}

TEST(DvlBridge, TimeHints) {
  auto v = wl();
  v.time_of_validity_us = 1'767'225'600'000'000ULL;
  v.time_of_transmission_us = 1'767'225'600'200'000ULL;  // the DVL says: 200 ms processing

  // never: the DVL's own latency (tot - tov) + transport, its clock offset cancels.
  ValidityTime w = DvlBridge(dvl_sensor(DvlOptions::TovPolicy::never)).map(v).value->when;
  EXPECT_EQ(w.source, ValidityTime::Source::rx_minus_sensor_latency);
  EXPECT_EQ(w.latency_ns, 210 * kMs);
  EXPECT_EQ(w.rx_based().ns, 50'000 * kMs - 210 * kMs);

  // always: tov as Unix ns, trusted.
  w = DvlBridge(dvl_sensor(DvlOptions::TovPolicy::always)).map(v).value->when;
  EXPECT_EQ(w.source, ValidityTime::Source::utc_unix);
  EXPECT_EQ(w.utc_ns, 1'767'225'600'000'000'000LL);
  EXPECT_EQ(w.max_utc_disagreement_ns, -1);
  EXPECT_EQ(w.latency_ns, 210 * kMs);  // the fallback is still the best rx-based estimate

  // auto: tov, trusted only if it agrees with our clock within clock_agreement_s (0.5 s).
  w = DvlBridge(dvl_sensor(DvlOptions::TovPolicy::auto_detect)).map(v).value->when;
  EXPECT_EQ(w.source, ValidityTime::Source::utc_unix);
  EXPECT_EQ(w.max_utc_disagreement_ns, 500 * kMs);

  // Implausible sensor latency (tot before tov, or > 1.5 s): the configured latency_s.
  const DvlBridge never(dvl_sensor(DvlOptions::TovPolicy::never));
  v.time_of_transmission_us = *v.time_of_validity_us - 1;
  w = never.map(v).value->when;
  EXPECT_EQ(w.source, ValidityTime::Source::rx_minus_latency);
  EXPECT_EQ(w.latency_ns, 150 * kMs);
  v.time_of_transmission_us = *v.time_of_validity_us + 1'600'000;
  EXPECT_EQ(never.map(v).value->when.source, ValidityTime::Source::rx_minus_latency);
  // Only tov: no latency measurement.
  v.time_of_transmission_us.reset();
  EXPECT_EQ(never.map(v).value->when.source, ValidityTime::Source::rx_minus_latency);
  EXPECT_EQ(DvlBridge(dvl_sensor(DvlOptions::TovPolicy::always)).map(v).value->when.source,
            ValidityTime::Source::utc_unix);
  // Neither.
  v.time_of_validity_us.reset();
  EXPECT_EQ(DvlBridge(dvl_sensor(DvlOptions::TovPolicy::always)).map(v).value->when.source,
            ValidityTime::Source::rx_minus_latency);
}

TEST(DvlBridge, WaterLinkedRefusals) {
  const DvlBridge b(dvl_sensor());
  auto v = wl();
  v.velocity_mps[2] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(b.map(v).reject, BridgeReject::non_finite);
  v = wl();
  v.velocity_mps = {11.0, 0, 0};
  EXPECT_EQ(b.map(v).reject, BridgeReject::implausible_value);
  v = wl();
  v.covariance_m2ps2[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(b.map(v).reject, BridgeReject::non_finite);
  v = wl();
  v.altitude_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(b.map(v).reject, BridgeReject::non_finite);
}

/// Decodes one PD6 sentence with the driver (so the field order is the driver's, not ours).
dvl::Pd6Velocity pd6(const std::string& line) {
  dvl::Pd6Message m;
  EXPECT_EQ(dvl::decode_pd6(line, 77 * kMs, m), drivers::RejectReason::none) << line;
  const auto* v = std::get_if<dvl::Pd6Velocity>(&m);
  EXPECT_NE(v, nullptr) << line;
  return v ? *v : dvl::Pd6Velocity{};
}

TEST(DvlBridge, Pd6InstrumentFrameAxesAndSigns) {
  const DvlBridge b(dvl_sensor());
  // 1 m/s forward (instrument Y, beam 4 -> 3), 0.1 m/s to starboard (X, beam 1 -> 2), sinking
  // 0.05 m/s (Z up = -50 mm/s): FRD (1.0, 0.1, +0.05).
  const auto r = b.map(pd6(":BI,  +100, +1000,   -50,    +3,A"));
  ASSERT_TRUE(r) << navd::to_string(r.reject);
  EXPECT_TRUE(r.value->m.valid);
  EXPECT_NEAR(r.value->m.v_d_mps.x(), 1.0, 1e-12);
  EXPECT_NEAR(r.value->m.v_d_mps.y(), 0.1, 1e-12);
  EXPECT_NEAR(r.value->m.v_d_mps.z(), 0.05, 1e-12);
  EXPECT_FALSE(r.value->m.has_covariance);
  EXPECT_EQ(r.value->when.source, ValidityTime::Source::rx_minus_latency);
  EXPECT_EQ(r.value->when.rx_based().ns, 77 * kMs - 150 * kMs);
}

TEST(DvlBridge, Pd6ShipFrameAxesAndSigns) {
  const DvlBridge b(dvl_sensor());
  // transverse +0.1 (to starboard), longitudinal +1.0 (forward), normal -0.05 (down).
  const auto r = b.map(pd6(":BS,  +100, +1000,   -50,A"));
  ASSERT_TRUE(r);
  EXPECT_NEAR(r.value->m.v_d_mps.x(), 1.0, 1e-12);
  EXPECT_NEAR(r.value->m.v_d_mps.y(), 0.1, 1e-12);
  EXPECT_NEAR(r.value->m.v_d_mps.z(), 0.05, 1e-12);
  // The configured mounting applies on top (yaw 90: forward -> starboard).
  const auto m = DvlBridge(dvl_sensor(DvlOptions::TovPolicy::never, 90)).map(pd6(":BS,  +100, +1000,   -50,A"));
  EXPECT_NEAR(m.value->m.v_d_mps.x(), -0.1, 1e-12);
  EXPECT_NEAR(m.value->m.v_d_mps.y(), 1.0, 1e-12);
}

TEST(DvlBridge, Pd6InvalidWaterAndEarth) {
  const DvlBridge b(dvl_sensor());
  auto r = b.map(pd6(":BI,-32768,  -420, +2000,    +0,V"));
  ASSERT_TRUE(r);
  EXPECT_FALSE(r.value->m.valid);
  r = b.map(pd6(":BI,  +123,-32768, +2000,    +0,A"));  // a component invalid despite 'A'
  ASSERT_TRUE(r);
  EXPECT_FALSE(r.value->m.valid);
  r = b.map(pd6(":BI,  +123,  -420, +2000,-32768,A"));  // only the error velocity missing: fine
  ASSERT_TRUE(r);
  EXPECT_TRUE(r.value->m.valid);
  EXPECT_EQ(b.map(pd6(":WI,  +123,  -420, +2000,    +0,A")).reject, BridgeReject::water_track);
  EXPECT_EQ(b.map(pd6(":BE,  +123,  -420, +2000,A")).reject, BridgeReject::earth_frame);
}

}  // namespace
