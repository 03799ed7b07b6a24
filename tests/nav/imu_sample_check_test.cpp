// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "nav/imu_sample_check.hpp"
#include "nav/inertial_alignment.hpp"
#include "nav/motion_alignment.hpp"

using namespace nav;

namespace {
ImuSample level_at_rest(double dt_s = 0.01) {
  ImuSample s;
  s.t = Time::from_s(1.0);
  s.dt_s = dt_s;
  s.dvel_b_mps = Vec3(0.0, 0.0, -9.81 * dt_s);
  return s;
}
}  // namespace

TEST(ImuSampleCheck, EachFaultHasItsReason) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(check_imu_sample(level_at_rest()), ImuSampleFault::None);
  EXPECT_EQ(check_imu_sample(level_at_rest(kMaxImuInterval_s)), ImuSampleFault::None);

  ImuSample s = level_at_rest();
  s.dtheta_b_rad.y() = nan;
  EXPECT_EQ(check_imu_sample(s), ImuSampleFault::NonFinite);
  s = level_at_rest();
  s.dvel_b_mps.z() = -inf;
  EXPECT_EQ(check_imu_sample(s), ImuSampleFault::NonFinite);
  EXPECT_EQ(check_imu_sample(level_at_rest(nan)), ImuSampleFault::NonFinite);

  for (double dt : {0.0, -0.01, kMaxImuInterval_s * 1.001})
    EXPECT_EQ(check_imu_sample(level_at_rest(dt)), ImuSampleFault::BadInterval) << dt;

  // The limits are on the mean rate / specific force over the interval, so they hold at any rate.
  s = level_at_rest(0.001);
  s.dtheta_b_rad.x() = 1.01 * kMaxImuRateRadps * s.dt_s;
  EXPECT_EQ(check_imu_sample(s), ImuSampleFault::Implausible);
  s.dtheta_b_rad.x() = 0.99 * kMaxImuRateRadps * s.dt_s;
  EXPECT_EQ(check_imu_sample(s), ImuSampleFault::None);
  s = level_at_rest(0.005);
  s.dvel_b_mps = Vec3(0.0, 1.01 * kMaxImuSpecificForceMps2 * s.dt_s, 0.0);
  EXPECT_EQ(check_imu_sample(s), ImuSampleFault::Implausible);

  EXPECT_STREQ(to_string(ImuSampleFault::Implausible), "implausible");
}

TEST(ImuSampleCheck, BothAlignersRefuseWhatTheCheckRefuses) {
  Geodetic mooring;
  mooring.lat_rad = 45.0 * kDegToRad;
  InertialFrameAligner inertial(mooring);
  MotionAligner motion(mooring, AlignmentConfig{}, ImuNoise{});
  ImuSample absurd = level_at_rest();
  absurd.dtheta_b_rad.z() = 2.0 * kMaxImuRateRadps * absurd.dt_s;  // a corrupt frame, not a turn
  EXPECT_FALSE(inertial.add(absurd));
  EXPECT_EQ(inertial.last_reject(), InertialFrameAligner::Reject::Implausible);
  EXPECT_EQ(inertial.samples(), 0u);
  EXPECT_FALSE(motion.add(absurd));
  EXPECT_EQ(motion.rejected(), 1u);
  EXPECT_TRUE(inertial.add(level_at_rest()));
  EXPECT_TRUE(motion.add(level_at_rest()));
}
