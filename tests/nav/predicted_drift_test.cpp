// SPDX-License-Identifier: Apache-2.0
// The dead-reckoning drift a calibration implies (nav/predicted_drift.hpp) checked against the
// DVL measurement model itself: navigating on the DVL, the filter keeps H dx = 0 for the DVL's
// innovation, so a calibration or heading error dx_j leaves a velocity error
// dv = -H_v^-1 H_j dx_j. Its along- and across-track parts per unit speed are the drift per
// distance travelled; the formula's signs (heading and gamma add, k and sound speed subtract)
// must be those of the model, on a case with a heading, a mounting and a scale.
#include <gtest/gtest.h>

#include <random>

#include "nav/measurement_models.hpp"
#include "nav/predicted_drift.hpp"

namespace {

using namespace nav;

struct Case {
  Nominal x;
  DvlVelocity z;
  DvlSpec spec;
  Vec3 along_n, across_n;  ///< horizontal unit vectors of the track
};

Case level_vehicle_on_a_heading() {
  Case c;
  const double heading = 30.0 * kDegToRad;
  c.x.nav.position = Geodetic{43.5 * kDegToRad, 10.2 * kDegToRad, 0.0};
  c.x.nav.q_n_b = Quat(Eigen::AngleAxisd(heading, Vec3::UnitZ()));
  c.along_n = Vec3(std::cos(heading), std::sin(heading), 0.0);
  c.across_n = Vec3(-std::sin(heading), std::cos(heading), 0.0);
  c.x.nav.v_n_mps = 1.5 * c.along_n;
  c.x.dvl_misalignment_rad = Vec3(0.7, -2.2, 1.4) * kDegToRad;
  c.x.dvl_scale_factor = 0.054;
  c.spec.lever_b_m = Vec3::Zero();
  c.z.valid = true;
  return c;
}

/// Velocity error per unit speed (along, across) that a unit error of state j leaves.
Eigen::Vector2d drift_direction(const Case& c, int j) {
  const Linearized<3> m = dvl_model(c.x, c.z, c.spec);
  const Mat3 H_v = m.H.block<3, 3>(0, sx::kVel);
  const Vec3 dv = -H_v.inverse() * m.H.col(j);
  const double speed = c.x.nav.v_n_mps.norm();
  return Eigen::Vector2d(dv.dot(c.along_n), dv.dot(c.across_n)) / speed;
}

TEST(PredictedDrift, SignsAndScalesFollowTheDvlModel) {
  const Case c = level_vehicle_on_a_heading();
  const Eigen::Vector2d heading = drift_direction(c, sx::kAtt + 2);
  const Eigen::Vector2d gamma = drift_direction(c, sx::kDvlMis + 2);
  const Eigen::Vector2d k = drift_direction(c, sx::kDvlScale);
  const Eigen::Vector2d e = drift_direction(c, sx::kDvlSoundSpeed);
  // Heading and gamma: across the track, one radian per radian, the same sign (they add).
  EXPECT_NEAR(std::abs(heading.y()), 1.0, 1e-3);
  EXPECT_NEAR(gamma.y(), heading.y(), 2e-3);  // alpha, beta of ~2 deg tilt gamma's axis by < 0.1 %
  EXPECT_NEAR(heading.x(), 0.0, 1e-6);
  EXPECT_NEAR(gamma.x(), 0.0, 0.05);  // beta tilts the DVL's z: a little along-track
  // Scale and sound speed: along the track, opposite signs (they subtract), 1 / (1 + k) and 1.
  EXPECT_NEAR(std::abs(k.x()), 1.0 / (1.0 + c.x.dvl_scale_factor), 1e-6);
  EXPECT_NEAR(e.x(), -k.x() * (1.0 + c.x.dvl_scale_factor), 1e-6);
  EXPECT_NEAR(k.y(), 0.0, 1e-9);
}

TEST(PredictedDrift, MatchesThePropagatedCovarianceOfTheModel) {
  // For random covariances, the formula equals 100 sqrt(trace(J P J^T)) with J the model's drift
  // directions, within the small terms it leaves out (the tilted gamma axis).
  const Case c = level_vehicle_on_a_heading();
  Eigen::Matrix<double, 2, sx::kN> J = Eigen::Matrix<double, 2, sx::kN>::Zero();
  for (int j : {sx::kAtt + 2, sx::kDvlMis + 2, sx::kDvlScale, sx::kDvlSoundSpeed})
    J.col(j) = drift_direction(c, j);
  J(0, sx::kDvlMis + 2) = 0.0;  // the along-track part of gamma is beta's tilt, left out
  std::mt19937 rng(7);
  std::normal_distribution<double> n01;
  for (int trial = 0; trial < 20; ++trial) {
    Eigen::Matrix<double, sx::kN, sx::kN> L = Eigen::Matrix<double, sx::kN, sx::kN>::Zero();
    for (int r = 0; r < sx::kN; ++r)
      for (int q = 0; q < sx::kN; ++q) L(r, q) = 1e-3 * n01(rng);
    const StateMat P = L * L.transpose();
    const double direct = 100.0 * std::sqrt((J * P * J.transpose()).trace());
    EXPECT_NEAR(predicted_drift_percent_dt(P, true, c.x.dvl_scale_factor) / direct, 1.0, 0.01) << "trial " << trial;
  }
}

TEST(PredictedDrift, CorrelatedHeadingAndGammaCancelAcrossTrack) {
  // After a calibration against GNSS the sum heading + gamma is what was observed: a perfectly
  // anti-correlated pair leaves no cross-track drift.
  StateMat P = StateMat::Zero();
  const double s = 0.1 * kDegToRad;
  P(sx::kAtt + 2, sx::kAtt + 2) = P(sx::kDvlMis + 2, sx::kDvlMis + 2) = s * s;
  P(sx::kAtt + 2, sx::kDvlMis + 2) = P(sx::kDvlMis + 2, sx::kAtt + 2) = -s * s;
  EXPECT_NEAR(predicted_drift_percent_dt(P, false, 0.0), 0.0, 1e-9);
  P(sx::kAtt + 2, sx::kDvlMis + 2) = P(sx::kDvlMis + 2, sx::kAtt + 2) = 0.0;
  EXPECT_NEAR(predicted_drift_percent_dt(P, false, 0.0), 100.0 * std::sqrt(2.0) * s, 1e-9);
  P(sx::kDvlScale, sx::kDvlScale) = 0.001 * 0.001;
  EXPECT_NEAR(predicted_drift_percent_dt(P, false, 0.0), 100.0 * std::sqrt(2.0 * s * s + 1e-6), 1e-9);
}

}  // namespace
