// SPDX-License-Identifier: Apache-2.0
// Depth sensors -> nav::Depth (daemon/bridge/depth_bridge.hpp).
#include <gtest/gtest.h>

#include <limits>

#include "daemon/bridge/depth_bridge.hpp"

namespace {

namespace depth = drivers::depth;
using navd::BridgeReject;
using navd::DepthBridge;

navd::SensorOptions depth_sensor() {
  navd::SensorOptions s;
  s.kind = navd::SensorKind::depth;
  s.depth_sigma_m = 0.02;
  s.latency_s = 0.05;
  return s;
}

TEST(DepthBridge, PrvatAndKeller) {
  const DepthBridge b(depth_sensor());
  depth::Prvat p;
  p.t_rx_ns = 1'000'000'000;
  p.pressure_pa = 2e5;
  p.depth_m = 9.87;
  auto r = b.map(p);
  ASSERT_TRUE(r) << navd::to_string(r.reject);
  EXPECT_EQ(r.value->m.depth_m, 9.87);
  EXPECT_EQ(r.value->m.sigma_m, 0.02);
  EXPECT_EQ(r.value->when.source, navd::ValidityTime::Source::rx_minus_latency);
  EXPECT_EQ(r.value->when.rx_based().ns, 950'000'000);
  // Through the stream's variant too.
  EXPECT_EQ(b.map(depth::DepthMessage{p}).value->m.depth_m, 9.87);

  depth::KellerReading k;
  k.channel = depth::KellerChannel::p1;
  k.depth_m = 120.5;
  EXPECT_EQ(b.map(k).value->m.depth_m, 120.5);
  k.channel = depth::KellerChannel::t;
  k.depth_m.reset();
  EXPECT_EQ(b.map(k).reject, BridgeReject::not_pressure);
}

TEST(DepthBridge, SounderDepthIsNotVehicleDepth) {
  const DepthBridge b(depth_sensor());
  drivers::nmea::Dbt dbt;
  dbt.depth_m = 35.0;
  EXPECT_EQ(b.map(dbt).reject, BridgeReject::not_vehicle_depth);
  EXPECT_EQ(b.map(depth::DepthMessage{dbt}).reject, BridgeReject::not_vehicle_depth);
  drivers::nmea::Dpt dpt;
  dpt.depth_m = 35.0;
  EXPECT_EQ(b.map(depth::DepthMessage{dpt}).reject, BridgeReject::not_vehicle_depth);
}

TEST(DepthBridge, Refusals) {
  const DepthBridge b(depth_sensor());
  depth::Prvat p;
  EXPECT_EQ(b.map(p).reject, BridgeReject::missing_field);  // PRVAT without pressure
  p.depth_m = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(b.map(p).reject, BridgeReject::non_finite);
  p.depth_m = 13000.0;
  EXPECT_EQ(b.map(p).reject, BridgeReject::implausible_value);
  p.depth_m = -11.0;
  EXPECT_EQ(b.map(p).reject, BridgeReject::implausible_value);
  p.depth_m = -0.3;  // at the surface, atmosphere drift: kept
  EXPECT_TRUE(b.map(p));
  EXPECT_EQ(b.map(depth::DepthMessage{}).reject, BridgeReject::missing_field);
}

}  // namespace
