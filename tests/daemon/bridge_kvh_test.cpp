// SPDX-License-Identifier: Apache-2.0
// KVH sample -> nav::ImuSample (daemon/bridge/kvh_bridge.hpp): case-to-body rotation, no gap hold,
// refusals. Values hand-computed.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "daemon/bridge/kvh_bridge.hpp"

namespace {

using navd::BridgeReject;
using navd::KvhBridge;
using navd::SensorOptions;

constexpr double kDeg = M_PI / 180.0;

SensorOptions imu(double roll_deg = 0, double pitch_deg = 0, double yaw_deg = 0) {
  SensorOptions s;
  s.kind = navd::SensorKind::imu;
  s.protocol = navd::Protocol::kvh1750;
  s.kvh.data_rate_hz = 100.0;
  s.mounting_rpy_rad = {roll_deg * kDeg, pitch_deg * kDeg, yaw_deg * kDeg};
  return s;
}

drivers::KvhSample sample(std::array<double, 3> dtheta, std::array<double, 3> dv) {
  drivers::KvhSample s;
  s.dtheta_rad = dtheta;
  s.dv_mps = dv;
  s.gyro_valid = {true, true, true};
  s.accel_valid = {true, true, true};
  s.dt_nominal_s = 0.01;
  return s;
}

void expect_vec(const nav::Vec3& v, double x, double y, double z, double tol = 1e-15) {
  EXPECT_NEAR(v.x(), x, tol);
  EXPECT_NEAR(v.y(), y, tol);
  EXPECT_NEAR(v.z(), z, tol);
}

TEST(KvhBridge, IdentityMountingPassesIncrementsAndTime) {
  const KvhBridge b(imu());
  const auto r = b.map(sample({1e-4, -2e-4, 3e-4}, {0.01, 0.02, -0.098}), nav::Time{1'230'000'000}, 0.01);
  ASSERT_TRUE(r) << navd::to_string(r.reject);
  EXPECT_EQ(r.reject, BridgeReject::none);
  EXPECT_EQ(r.value->t.ns, 1'230'000'000);
  EXPECT_EQ(r.value->dt_s, 0.01);
  expect_vec(r.value->dtheta_b_rad, 1e-4, -2e-4, 3e-4);
  expect_vec(r.value->dvel_b_mps, 0.01, 0.02, -0.098);
}

TEST(KvhBridge, Yaw90CaseXPointsToStarboard) {
  // C_b_imu = Rz(90 deg): case x -> body y (starboard), case y -> body -x (aft).
  const KvhBridge b(imu(0, 0, 90));
  const auto r = b.map(sample({1e-4, 2e-4, 3e-4}, {0.1, 0.2, 0.3}), nav::Time{0}, 0.01);
  ASSERT_TRUE(r);
  expect_vec(r.value->dtheta_b_rad, -2e-4, 1e-4, 3e-4);
  expect_vec(r.value->dvel_b_mps, -0.2, 0.1, 0.3);
}

TEST(KvhBridge, Roll180UpsideDownAndPitch90) {
  // Rx(180): (x, y, z) -> (x, -y, -z).
  const auto r = KvhBridge(imu(180, 0, 0)).map(sample({1e-4, 2e-4, 3e-4}, {0.1, 0.2, 0.3}), nav::Time{0}, 0.01);
  ASSERT_TRUE(r);
  expect_vec(r.value->dtheta_b_rad, 1e-4, -2e-4, -3e-4);
  expect_vec(r.value->dvel_b_mps, 0.1, -0.2, -0.3);
  // Ry(90): case x -> body -z (up), case z -> body x.
  const auto p = KvhBridge(imu(0, 90, 0)).map(sample({1e-4, 2e-4, 3e-4}, {0.1, 0.2, 0.3}), nav::Time{0}, 0.01);
  ASSERT_TRUE(p);
  expect_vec(p.value->dvel_b_mps, 0.3, 0.2, -0.1);
}

TEST(KvhBridge, IncrementsAreTheSamplesOwnWhateverTheGap) {
  // Lost samples are the core's to bridge (nav/eskf.hpp): the mapping never scales increments
  // or refuses a sample for the time that passed before it.
  const KvhBridge b(imu());
  const auto r = b.map(sample({1e-4, 0, 0}, {0, 0, -0.098}), nav::Time{3'000'000'000}, 0.01);
  ASSERT_TRUE(r);
  EXPECT_EQ(r.value->dt_s, 0.01);
  EXPECT_EQ(r.value->t.ns, 3'000'000'000);
  expect_vec(r.value->dtheta_b_rad, 1e-4, 0, 0);
  expect_vec(r.value->dvel_b_mps, 0, 0, -0.098);
}

TEST(KvhBridge, Refusals) {
  const KvhBridge b(imu());
  auto s = sample({1e-4, 0, 0}, {0, 0, -0.098});
  s.gyro_valid[1] = false;
  EXPECT_EQ(b.map(s, nav::Time{0}, 0.01).reject, BridgeReject::invalid_axis);
  s = sample({1e-4, 0, 0}, {0, 0, -0.098});
  s.accel_valid[2] = false;
  EXPECT_EQ(b.map(s, nav::Time{0}, 0.01).reject, BridgeReject::invalid_axis);
  EXPECT_FALSE(b.map(s, nav::Time{0}, 0.01).value);

  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(b.map(sample({nan, 0, 0}, {0, 0, 0}), nav::Time{0}, 0.01).reject, BridgeReject::non_finite);
  EXPECT_EQ(b.map(sample({0, 0, 0}, {0, inf, 0}), nav::Time{0}, 0.01).reject, BridgeReject::non_finite);
  for (double dt : {0.0, -0.01, nan, inf})
    EXPECT_EQ(b.map(sample({0, 0, 0}, {0, 0, 0}), nav::Time{0}, dt).reject, BridgeReject::bad_interval) << dt;
  // 30 rad/s limit * 0.01 s = 0.3 rad per sample; 100 g * 0.01 s = 9.8 m/s per sample.
  EXPECT_EQ(b.map(sample({0.31, 0, 0}, {0, 0, 0}), nav::Time{0}, 0.01).reject, BridgeReject::implausible_value);
  EXPECT_EQ(b.map(sample({0, 0, 0}, {0, 0, 9.9}), nav::Time{0}, 0.01).reject, BridgeReject::implausible_value);
  EXPECT_TRUE(b.map(sample({0.29, 0, 0}, {0, 0, 9.7}), nav::Time{0}, 0.01));
}

}  // namespace
