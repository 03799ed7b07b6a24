// SPDX-License-Identifier: Apache-2.0
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>

#include "nav/increment_corrections.hpp"

using namespace nav;

namespace {

/// Exact increments of a constant body rate w and a constant body specific force f over T,
/// resolved in the body frame at the start of the interval:
///   rotation = w T,  dv = int_0^T exp(t [w x]) f dt
///     = T f + (1 - cos wT) / w^2 (w x f) + (T - sin(wT) / w) / w^2 (w x (w x f))   (Rodrigues).
Vec3 exact_dv(const Vec3& w, const Vec3& f, double T) {
  const double a = w.norm();
  return T * f + (1.0 - std::cos(a * T)) / (a * a) * w.cross(f) +
         (T - std::sin(a * T) / a) / (a * a) * w.cross(w.cross(f));
}

}  // namespace

TEST(IncrementCorrections, ConstantRateAndForceGiveTheExactVelocityIncrement) {
  // The sensor delivers the plain integrals w T and f T (body-fixed rate and force). The 1/2 and
  // 1/6 rotation terms are the series of the exact result to third order, and the two-sample
  // terms cancel for a constant input, so what is left is the fourth-order remainder, at most
  // |f| T (wT)^3 / 24 = 3.3e-8 m/s here (w T = 0.02 rad, |f| T = 0.098 m/s); the third-order
  // term alone is 200 times larger (6.5e-6 m/s), so the bound catches a missing or wrong one.
  const Vec3 w = Vec3(0.6, -1.2, 1.5).normalized() * 2.0;  // rad/s
  const Vec3 f(0.8, -0.3, -9.8);                          // m/s^2
  const double T = 0.01;
  IncrementCorrector c;
  const Vec3 exact = exact_dv(w, f, T);
  for (int k = 0; k < 3; ++k) {  // first interval (no predecessor) and the following ones
    const CorrectedIncrement out = c.next(w * T, f * T);
    EXPECT_LT((out.dvel_b_mps - exact).norm(), 3.5e-8) << "interval " << k;
    EXPECT_LT((out.rotation_b_rad - w * T).norm(), 1e-15) << "interval " << k;
    // Without the rotation terms the error would be the first-order |w x f| T^2 / 2.
    EXPECT_GT((f * T - exact).norm(), 1e-4);
  }
}

TEST(IncrementCorrections, ConingRotationVectorMatchesTheExactAttitudeChange) {
  // Classical coning (Savage 1998): the body axis traces a cone of half-angle beta at wc. The
  // one-sample rotation vector misses the non-commutativity of the rotation; the two-sample
  // correction recovers it to (wc T)^4. Reference attitude from the closed form of the motion.
  const double beta = 0.05, wc = 2.0 * M_PI * 5.0, T = 0.001;
  auto C = [&](double t) {
    return Eigen::AngleAxisd(wc * t, Vec3::UnitZ()) * Eigen::AngleAxisd(beta, Vec3::UnitX()) *
           Eigen::AngleAxisd(-wc * t, Vec3::UnitZ());
  };
  // Body rate from the attitude's derivative (central difference), integrated with Simpson's
  // rule: independent of the formulas under test.
  auto rate = [&](double t) -> Vec3 {
    const double h = 1e-6;
    const Eigen::Matrix3d dC = (C(t + h).toRotationMatrix() - C(t - h).toRotationMatrix()) / (2 * h);
    const Eigen::Matrix3d W = C(t).toRotationMatrix().transpose() * dC;
    return Vec3(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) * 0.5;
  };
  auto dtheta = [&](double a, double b) -> Vec3 {
    const int n = 200;
    Vec3 s = rate(a) + rate(b);
    for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * rate(a + (b - a) * i / n);
    return s * (b - a) / (3.0 * n);
  };
  IncrementCorrector c;
  Quat q_one = Quat(C(0.0)), q_two = Quat(C(0.0));
  const int n = 1000;  // 1 s, five cone periods
  for (int k = 1; k <= n; ++k) {
    const Vec3 dth = dtheta((k - 1) * T, k * T);
    const CorrectedIncrement out = c.next(dth, Vec3::Zero());
    q_one = (q_one * quat_from_rotvec(dth)).normalized();
    q_two = (q_two * quat_from_rotvec(out.rotation_b_rad)).normalized();
  }
  const Quat truth(C(n * T));
  const double err_one = rotvec_from_quat(q_one * truth.conjugate()).norm();
  const double err_two = rotvec_from_quat(q_two * truth.conjugate()).norm();
  // The one-sample rotation drifts about the cone axis at 0.5 wc beta^2 (wc T)^2 / 6
  // = 6.5e-6 rad/s (Savage 1998, part 1); the two-sample correction leaves a drift of order
  // (wc T)^4, which the test bounds at 1 % of it.
  EXPECT_GT(err_one, 5e-6);
  EXPECT_LT(err_two, err_one / 100.0) << err_two << " vs " << err_one;
}

TEST(IncrementCorrections, ResetForgetsThePreviousInterval) {
  IncrementCorrector used, fresh;
  used.next(Vec3(0.01, -0.02, 0.005), Vec3(0.1, 0.0, -0.098));
  used.reset();
  const Vec3 dth(-0.003, 0.004, 0.002), dv(0.02, 0.01, -0.098);
  const CorrectedIncrement a = used.next(dth, dv), b = fresh.next(dth, dv);
  EXPECT_EQ(a.rotation_b_rad, b.rotation_b_rad);
  EXPECT_EQ(a.dvel_b_mps, b.dvel_b_mps);
  // And the first interval has no two-sample term: the rotation is the plain increment.
  EXPECT_EQ(b.rotation_b_rad, dth);
}
