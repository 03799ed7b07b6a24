// The block-structured covariance propagation and the expanded Joseph update against the dense
// formulas they replace (nav/covariance.hpp).
#include <gtest/gtest.h>

#include "nav/covariance.hpp"

using namespace nav;
using namespace nav::sx;

namespace {

StateMat random_covariance(unsigned seed) {
  std::srand(seed);
  const StateMat A = StateMat::Random();
  const StateMat P = A * A.transpose() + StateMat::Identity();
  return 0.5 * (P + P.transpose());  // exactly symmetric, as the filter keeps it
}

ErrorModelPoint point_at(double lat_deg, const Vec3& v, const Vec3& rpy_rad) {
  ErrorModelPoint p;
  p.position = Geodetic{lat_deg * kDegToRad, 0.3, -20.0};
  p.v_n_mps = v;
  p.C_n_b = (Eigen::AngleAxisd(rpy_rad.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy_rad.y(), Vec3::UnitY()) *
             Eigen::AngleAxisd(rpy_rad.x(), Vec3::UnitX()))
                .toRotationMatrix();
  p.f_n_mps2 = Vec3(0.3, -0.2, -9.81);
  p.gravity_jacobian = Earth::wgs84().gravity_jacobian_ned(p.position.lat_rad, p.position.h_m);
  return p;
}

}  // namespace

TEST(CovariancePropagator, EqualsDenseTransitionOverAnInterval) {
  // GNSS, DVL bias and sound-speed time constants short enough that their decay over the interval matters.
  const ErrorModelTaus taus{3600.0, 3600.0, 30.0, 20.0, 60.0};
  CovariancePropagator prop(taus);
  StateMat P = random_covariance(3);
  StateVec qc = StateVec::LinSpaced(1e-3, 2e-2);
  StateMat phi_dense = StateMat::Identity();
  const double dt = 0.01;
  for (int k = 0; k < 5; ++k) {
    const ErrorModelPoint p = point_at(40.0 + k, Vec3(2.0, -1.0 + 0.1 * k, 0.2), Vec3(0.1, -0.05, 0.3 * k));
    prop.accumulate(error_model_blocks(p, taus), dt);
    phi_dense = (StateMat::Identity() + dt * error_model_F(p, taus)) * phi_dense;
  }
  EXPECT_DOUBLE_EQ(prop.elapsed_s(), 5 * dt);
  const StateMat half_q = (0.5 * 5 * dt * qc).asDiagonal();
  const StateMat expected = phi_dense * (P + half_q) * phi_dense.transpose() + half_q;
  prop.form(P, qc);
  // The dense reference decays the Gauss-Markov states by prod(1 - dt/tau), the propagator by
  // exp(-T/tau): they differ by n (dt/tau)^2 / 2 ~ 6e-7 relative here; the rest is rounding.
  EXPECT_LT((P - expected).cwiseAbs().maxCoeff(), 1e-5 * expected.cwiseAbs().maxCoeff());
  EXPECT_EQ((P - P.transpose()).cwiseAbs().maxCoeff(), 0.0);
  // The uncoupled states with no decay (calibration, time offset, lever arm) are exactly kept.
  const StateMat before = random_covariance(3);
  EXPECT_EQ(P(kDvlScale, kDvlLever), before(kDvlScale, kDvlLever));
  EXPECT_NEAR(P(kDvlBias, kDvlBias), (before(kDvlBias, kDvlBias) + half_q(kDvlBias, kDvlBias)) * std::exp(-2 * 5 * dt / 20.0) + half_q(kDvlBias, kDvlBias), 1e-12);
  // Formed: the transition is back to the identity.
  EXPECT_EQ(prop.elapsed_s(), 0.0);
  const StateMat again = P;
  prop.form(P, qc);
  EXPECT_EQ(P, again);
}

TEST(JosephUpdate, EqualsTheDenseJosephFormForAMaskedGain) {
  const StateMat P0 = random_covariance(5);
  std::srand(11);
  const Eigen::Matrix<double, 3, kN> H = Eigen::Matrix<double, 3, kN>::Random();
  const Mat3 R = Vec3(0.1, 0.2, 0.3).asDiagonal();
  const Eigen::Matrix<double, kN, 3> PHt = P0 * H.transpose();
  const Mat3 S = H * PHt + R;
  Eigen::Matrix<double, kN, 3> K = PHt * S.inverse();
  K.middleRows<4>(kDvlMis).setZero();  // consider states: a sub-optimal gain
  StateMat P = P0;
  joseph_update<3>(P, K, PHt, S);
  const StateMat IKH = StateMat::Identity() - K * H;
  const StateMat expected = IKH * P0 * IKH.transpose() + K * R * K.transpose();
  EXPECT_LT((P - expected).cwiseAbs().maxCoeff(), 1e-11 * expected.cwiseAbs().maxCoeff());
  EXPECT_EQ((P - P.transpose()).cwiseAbs().maxCoeff(), 0.0);
}
