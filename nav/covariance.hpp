// SPDX-License-Identifier: Apache-2.0
// Covariance propagation that uses the transition's block structure (docs/navigation.md,
// "Covariance propagation cost"). Only the 15 INS states (position, velocity, attitude, gyro and
// accelerometer bias) are coupled by F; every other state (DVL calibration, GNSS error, DVL time
// offset, DVL bias, lever arm) is a random constant or a first-order Gauss-Markov process on its
// own, so its transition is the scalar exp(-T/tau) (1 for a constant). Phi is therefore
// block-diagonal: a dense 15x15 block and a diagonal, both formed when P is formed.
//
// The coupled block: every IMU sample only adds F dt to the integral A = sum F dt (ten 3x3
// blocks); when P is formed, Phi_c = exp(A) to third order, I + A (I + A/2 (I + A/3)). This
// differs from the time-ordered product of the samples' transitions by the commutator terms
// 1/2 sum_{j>k} [F_j, F_k] dt^2 only, which vanish for a constant F and are of order
// |F| |dF/dt| T^3 (T = covariance_interval_s); the per-sample first-order product
// prod (I + F_k dt) instead misses 1/n of the F^2 T^2 / 2 term for n samples, so the integral
// is at least as accurate and costs 3 block-sparse products per interval instead of n.
// The bias rows of Phi_c are diagonal (F has only -1/tau there), which form() uses.
#pragma once
#include "nav/error_model.hpp"
#include "nav/state_index.hpp"

namespace nav {

class CovariancePropagator {
 public:
  friend struct StateAccess;  // a recording's checkpoint (nav/navigator_state.cpp)
  /// The decays of the uncoupled states (-1/tau, 0 for a constant), taken from the taus.
  explicit CovariancePropagator(const ErrorModelTaus& taus);

  /// A <- A + F dt on the coupled block (the uncoupled diagonal needs only the elapsed time).
  void accumulate(const ErrorModelBlocks& blocks, double dt_s);
  /// Time accumulated since the last form().
  double elapsed_s() const { return elapsed_s_; }
  /// P <- Phi (P + Qc T/2) Phi^T + Qc T/2 (trapezoidal Q_d, Qc diagonal), symmetric by
  /// construction; then A <- 0. Nothing to do when no time has elapsed.
  void form(StateMat& P, const StateVec& qc);
  void restart();
  /// The transition the last form() applied: the coupled block and the uncoupled diagonal.
  const CoupledMat& transition_coupled() const { return phi_; }
  const UncoupledVec& transition_uncoupled() const { return transition_uncoupled_; }

 private:
  static constexpr int kUncoupled = sx::kN - kCoupledStates;
  /// phi_ = exp(A) to third order (the class comment).
  void form_transition();

  ErrorModelBlocks integral_;  ///< A = sum F dt since the last form(), block by block
  CoupledMat phi_;
  /// phi_'s dense rows (position, velocity, attitude) and a zero row (whole SIMD packets), and
  /// the diagonal of its bias rows.
  using Transition = Eigen::Matrix<double, sx::kGyroBias + 1, kCoupledStates>;
  Transition transition_top_;
  Eigen::Matrix<double, kCoupledStates - sx::kGyroBias, 1> transition_bias_;
  Eigen::Matrix<double, kUncoupled, 1> decay_;  ///< -1/tau per uncoupled state
  UncoupledVec transition_uncoupled_ = UncoupledVec::Ones();
  double transition_elapsed_s_ = 0.0;  ///< the interval transition_uncoupled_ holds
  double elapsed_s_ = 0.0;
};

/// Joseph-form update for any gain K (the masked Schmidt gain too):
///   P <- (I - K H) P (I - K H)^T + K R K^T = P - PHt K^T - K PHt^T + K S K^T = P + X K^T + K X^T
/// with PHt = P H^T, S = H P H^T + R, X = K S / 2 - PHt: the same matrix up to rounding, in
/// O(N^2 M) instead of two dense N^3 products, and symmetric by construction.
template <int M>
void joseph_update(StateMat& P, const Eigen::Matrix<double, sx::kN, M>& K, const Eigen::Matrix<double, sx::kN, M>& PHt,
                   const Eigen::Matrix<double, M, M>& S) {
  const Eigen::Matrix<double, sx::kN, M> X = 0.5 * K * S - PHt;
  const StateMat XKt = X.lazyProduct(K.transpose());
  P += XKt + XKt.transpose();
}

}  // namespace nav
