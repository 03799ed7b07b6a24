// SPDX-License-Identifier: Apache-2.0
// The block-structured covariance propagation and the expanded Joseph update against dense
// reference formulas written without any of the fast paths' structure (nav/covariance.hpp):
// an index slip in a block, a missing coupling or a wrong order of the transition's series shows
// up as a difference from them.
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

ErrorModelPoint point_at(double lat_deg, const Vec3& v, const Vec3& rpy_rad, const Vec3& f_n_mps2) {
  ErrorModelPoint p;
  p.position = Geodetic{lat_deg * kDegToRad, 0.3, -20.0};
  p.v_n_mps = v;
  p.C_n_b = (Eigen::AngleAxisd(rpy_rad.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(rpy_rad.y(), Vec3::UnitY()) *
             Eigen::AngleAxisd(rpy_rad.x(), Vec3::UnitX()))
                .toRotationMatrix();
  p.f_n_mps2 = f_n_mps2;
  p.gravity_jacobian = Earth::wgs84().gravity_jacobian_ned(p.position.lat_rad, p.position.h_m);
  return p;
}

/// exp(A) by its Taylor series to 25 terms: |A| < 1 here, so exact to rounding.
StateMat dense_exp(const StateMat& A) {
  StateMat sum = StateMat::Identity(), term = StateMat::Identity();
  for (int k = 1; k < 25; ++k) {
    term = term * A / static_cast<double>(k);
    sum += term;
  }
  return sum;
}

// GNSS, DVL bias and sound-speed time constants short enough that their decay over the interval matters.
const ErrorModelTaus kTaus{3600.0, 3600.0, 30.0, 20.0, 60.0};
constexpr double kDt_s = 0.01;
constexpr int kSamples = 5;  // one covariance_interval_s at 100 Hz

struct Propagated {
  StateMat P, exact, first_order_product;
};

/// The propagator over kSamples samples with F from `point(k)`, against the exact transition of
/// F held over each sample (prod exp(F_k dt)) and the first-order product prod (I + F_k dt).
template <class PointOf>
Propagated propagate(PointOf point) {
  CovariancePropagator prop(kTaus);
  const StateMat P0 = random_covariance(3);
  const StateVec qc = StateVec::LinSpaced(1e-3, 2e-2);
  StateMat phi_exact = StateMat::Identity(), phi_product = StateMat::Identity();
  for (int k = 0; k < kSamples; ++k) {
    const ErrorModelPoint p = point(k);
    prop.accumulate(error_model_blocks(p, kTaus), kDt_s);
    const StateMat F = error_model_F(p, kTaus);
    phi_exact = dense_exp(kDt_s * F) * phi_exact;
    phi_product = (StateMat::Identity() + kDt_s * F) * phi_product;
  }
  EXPECT_DOUBLE_EQ(prop.elapsed_s(), kSamples * kDt_s);
  const StateMat half_q = (0.5 * kSamples * kDt_s * qc).asDiagonal();
  Propagated r;
  r.exact = phi_exact * (P0 + half_q) * phi_exact.transpose() + half_q;
  r.first_order_product = phi_product * (P0 + half_q) * phi_product.transpose() + half_q;
  r.P = P0;
  prop.form(r.P, qc);
  EXPECT_EQ((r.P - r.P.transpose()).cwiseAbs().maxCoeff(), 0.0);
  // Formed: the integral is back to zero, a second form() changes nothing.
  EXPECT_EQ(prop.elapsed_s(), 0.0);
  const StateMat again = r.P;
  prop.form(r.P, qc);
  EXPECT_EQ(r.P, again);
  return r;
}

double relative_error(const StateMat& P, const StateMat& reference) {
  return (P - reference).cwiseAbs().maxCoeff() / reference.cwiseAbs().maxCoeff();
}

}  // namespace

TEST(CovariancePropagator, EqualsTheExactTransitionForAConstantF) {
  const Propagated r = propagate([](int) { return point_at(40.0, Vec3(2.0, -1.0, 0.2), Vec3(0.1, -0.05, 0.3), Vec3(0.3, -0.2, -9.81)); });
  // exp(A) to third order: the first term left out is A^4 / 24, ~(|F| T)^4 / 24 on the strongest
  // chain (position <- velocity <- attitude <- gyro bias, |F| T ~ 0.5 for f = 9.8 m/s^2 and
  // T = 0.05 s, times the others' ~T), measured 7e-10 here.
  EXPECT_LT(relative_error(r.P, r.exact), 1e-8);
  // The uncoupled states with no decay (calibration, time offset, lever arm) are exactly kept.
  const StateMat before = random_covariance(3);
  EXPECT_EQ(r.P(kDvlScale, kDvlLever), before(kDvlScale, kDvlLever));
  const double half_q = 0.5 * kSamples * kDt_s * StateVec::LinSpaced(1e-3, 2e-2)(kDvlBias);
  EXPECT_NEAR(r.P(kDvlBias, kDvlBias), (before(kDvlBias, kDvlBias) + half_q) * std::exp(-2 * kSamples * kDt_s / 20.0) + half_q,
              1e-12);
}

TEST(CovariancePropagator, ATimeVaryingFIsCloserToExactThanTheSamplesFirstOrderProduct) {
  // Wave motion (5 s period): attitude, vertical velocity and specific force oscillate.
  const Propagated r = propagate([](int k) {
    const double phase = 2.0 * M_PI * k * kDt_s / 5.0;
    return point_at(40.0, Vec3(1.5, 0.1, 0.3 * std::sin(phase)),
                    Vec3(0.05 * std::sin(phase), 0.02 * std::cos(phase), 0.3 + 0.01 * k),
                    Vec3(0.3 * std::cos(phase), -0.2, -9.81 + 0.5 * std::sin(phase)));
  });
  // The integral's error is the commutator terms (|F| |dF/dt| T^3; measured 8e-5); the product of
  // first-order steps misses 1/5 of the F^2 T^2 / 2 term (measured 2e-3).
  const double integral_error = relative_error(r.P, r.exact);
  EXPECT_LT(integral_error, 2e-4);
  EXPECT_LT(integral_error, 0.1 * relative_error(r.first_order_product, r.exact));
}

TEST(CovariancePropagator, AbruptlyChangingFStaysAsCloseAsTheFirstOrderProduct) {
  // A stress far beyond any vehicle: latitude 1 deg and heading 0.3 rad per sample.
  const Propagated r = propagate([](int k) {
    return point_at(40.0 + k, Vec3(2.0, -1.0 + 0.1 * k, 0.2), Vec3(0.1, -0.05, 0.3 * k), Vec3(0.3, -0.2, -9.81));
  });
  // Both measured 2e-3 (the commutators are then as large as the product's 1/n term).
  EXPECT_LT(relative_error(r.P, r.exact), 1.5 * relative_error(r.first_order_product, r.exact));
  EXPECT_LT(relative_error(r.P, r.exact), 5e-3);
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
