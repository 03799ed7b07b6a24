// SPDX-License-Identifier: Apache-2.0
// Adaptive measurement noise: a robust, windowed estimate of the factor lambda by which a
// sensor's configured R understates its real noise (R_true = lambda R), from its innovations.
//
// Innovation-based covariance matching (Mehra 1972; Mohamed & Schwarz 1999, J. Geodesy 73,
// 193-203) takes E[y y^T] = H P H^T + R. Two changes make it answer noise only:
//  - It uses the differences of consecutive innovations, dy = y_i - y_{i-1}. An INS that has
//    drifted shows as a steady (slowly changing) innovation, which cancels in dy; the white
//    part (the sensor's noise, and the filter's own corrections, since an optimal filter's
//    innovations are white) does not: cov(dy) = S_i + S_{i-1}. The drift is the persistent-
//    rejection reset's business (Navigator::apply_resettable), the noise this estimator's.
//  - It is robust: the mean of q = dy^T (S0_i + S0_{i-1})^-1 dy (S0 = H P H^T + R with the
//    unscaled R) is taken as median(q) * dof / median(chi2_dof), so a minority of outliers (up to
//    a quarter of the pairs: each outlier spoils two) hardly moves it.
// With rho = tr((S0_i + S0_{i-1})^-1 (R_i + R_{i-1})), E[q] = dof + (lambda - 1) rho, so
//   lambda = 1 + (E[q] - dof - margin) / mean(rho),  bounded to [1, max_scale]
// (never below 1: a sensor better than its spec keeps its spec; the margin, two sigma of the
// window's estimate under the null, keeps a sensor that meets its spec at 1). Innovations count whether
// the update was accepted or rejected, so the estimate can never lock itself out.
#pragma once
#include <array>

#include "nav/rotation.hpp"
#include "nav/time.hpp"

namespace nav {

class NoiseScaleEstimator {
 public:
  friend struct StateAccess;  // a recording's checkpoint (nav/navigator_state.cpp)
  static constexpr int kMaxWindow = 128;
  /// window: pairs of pings used (clamped to [8, kMaxWindow]); pings further apart than
  /// max_pair_gap_s are not paired (the drift no longer cancels).
  explicit NoiseScaleEstimator(int window = 30, double max_scale = 10.0, double max_pair_gap_s = 3.0);

  /// One ping's innovation y, H P H^T before its update and its unscaled R (3 axes).
  void add(Time t, const Vec3& y, const Mat3& HPHt, const Mat3& R);
  /// The variance scale for the next ping: 1 until a third of the window is filled.
  double scale() const { return scale_; }
  /// Forget everything (a new sensor mode, a restart).
  void restart();

 private:
  void estimate();

  int window_;
  double max_scale_;
  double max_pair_gap_s_;
  std::array<double, kMaxWindow> q_{}, rho_{};
  int size_ = 0, head_ = 0;
  bool have_last_ = false;
  Time last_t_;
  Vec3 last_y_ = Vec3::Zero();
  Mat3 last_S0_ = Mat3::Zero(), last_R_ = Mat3::Zero();
  double scale_ = 1.0;
  std::array<double, kMaxWindow> scratch_{};
};

}  // namespace nav
