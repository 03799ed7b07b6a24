#include "nav/covariance.hpp"

namespace nav {

namespace {
constexpr int kC = kCoupledStates;
constexpr int kU = sx::kN - kCoupledStates;
}  // namespace

CovariancePropagator::CovariancePropagator(const ErrorModelTaus& taus) : decay_(uncoupled_decays(taus)) {
  restart();
}

void CovariancePropagator::restart() {
  phi_.setIdentity();
  elapsed_s_ = 0.0;
}

void CovariancePropagator::accumulate(const ErrorModelBlocks& blocks, double dt_s) {
  multiply_F_coupled(blocks, phi_, scratch_);
  phi_.noalias() += dt_s * scratch_;
  elapsed_s_ += dt_s;
}

void CovariancePropagator::form(StateMat& P, const StateVec& qc) {
  if (elapsed_s_ <= 0.0) return;
  const StateVec half_q = 0.5 * elapsed_s_ * qc;
  P.diagonal() += half_q;
  // Phi = diag(Phi_c, D): P_cc <- Phi_c P_cc Phi_c^T, P_cu <- Phi_c P_cu D, P_uu <- D P_uu D.
  const Eigen::Array<double, kU, 1> d = (elapsed_s_ * decay_).array().exp();
  // lazyProduct: at these fixed small sizes the coefficient-wise kernel beats GEMM's packing.
  scratch_.noalias() = phi_.lazyProduct(P.topLeftCorner<kC, kC>());
  P.topLeftCorner<kC, kC>().noalias() = scratch_.lazyProduct(phi_.transpose());
  const Eigen::Matrix<double, kC, kU> cu = phi_.lazyProduct(P.topRightCorner<kC, kU>()) * d.matrix().asDiagonal();
  P.topRightCorner<kC, kU>() = cu;
  P.bottomLeftCorner<kU, kC>() = cu.transpose();
  P.bottomRightCorner<kU, kU>().array() *= (d.matrix() * d.matrix().transpose()).array();
  P.diagonal() += half_q;
  // The two products above round differently on either side of the diagonal.
  const CoupledMat sym = 0.5 * (P.topLeftCorner<kC, kC>() + P.topLeftCorner<kC, kC>().transpose());
  P.topLeftCorner<kC, kC>() = sym;
  restart();
}

}  // namespace nav
