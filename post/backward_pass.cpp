// SPDX-License-Identifier: Apache-2.0
#include "post/backward_pass.hpp"

#include <algorithm>
#include <string>

#include "nav/earth.hpp"
#include "nav/rotation.hpp"

namespace post {

namespace {
constexpr int kN = nav::sx::kN;
constexpr int kAtt = nav::sx::kAtt;
using DynMat = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic>;

/// The backward information (lambda, Lambda) and the working matrices, kept across records.
struct Backward {
  StateVec lambda = StateVec::Zero();
  StateMat Lambda = StateMat::Zero();
  StateMat M, P, P_s, W, A;
  ForwardNode node;
};

/// Through a forward transition M (x_k+1 = M x_k): lambda = M^T lambda, Lambda = M^T Lambda M.
void through_transition(Backward& b) {
  b.lambda = (b.M.transpose() * b.lambda).eval();
  b.W.noalias() = b.Lambda * b.M;
  b.Lambda.noalias() = b.M.transpose() * b.W;
}

/// Through a measurement update; "" or what is wrong with the record.
std::string through_update(Backward& b, const LogRecordView& rec) {
  const int m = rec.dof;
  if (m < 1 || m > 3 || rec.data.size() != update_doubles(m)) return "smoother log: damaged update record";
  const double* d = rec.data.data();
  const Eigen::Map<const DynMat> H(d, m, kN);
  const Eigen::Map<const DynMat> K(d + m * kN, kN, m);
  const Eigen::Map<const DynMat> Si(d + 2 * m * kN, m, m);
  const Eigen::Map<const Eigen::VectorXd> Siy(d + 2 * m * kN + m * m, m);
  const Eigen::Map<const nav::Mat3> G(d + 2 * m * kN + m * m + m);
  // u = G^T lambda, W = G^T Lambda G (G is the identity but for the attitude block).
  StateVec u = b.lambda;
  u.segment<3>(kAtt) = G.transpose() * b.lambda.segment<3>(kAtt);
  b.W = b.Lambda;
  const Eigen::Matrix<double, 3, kN> rows = G.transpose() * b.W.block<3, kN>(kAtt, 0);
  b.W.block<3, kN>(kAtt, 0) = rows;
  const Eigen::Matrix<double, kN, 3> cols = b.W.block<kN, 3>(0, kAtt) * G;
  b.W.block<kN, 3>(0, kAtt) = cols;
  b.A.setIdentity();
  b.A.noalias() -= K * H;
  b.lambda.noalias() = b.A.transpose() * u;
  b.lambda.noalias() += H.transpose() * Siy;
  b.M.noalias() = b.W * b.A;
  b.Lambda.noalias() = b.A.transpose() * b.M;
  b.Lambda.noalias() += H.transpose() * (Si * H);
  return "";
}

/// The smoothed node at a forward node: dx = P lambda, P_s = P - P Lambda P.
SmoothedNode smoothed_at_node(Backward& b, const double* d, const NodeVisitor& visit) {
  decode_node(d, b.node, b.P);
  SmoothedNode s;
  s.fwd = b.node;
  s.dx.noalias() = b.P * b.lambda;
  b.M.noalias() = b.Lambda * b.P;
  b.P_s = b.P;
  b.P_s.noalias() -= b.P * b.M;
  s.sigma_fwd = b.P.diagonal().cwiseMax(0.0).cwiseSqrt();
  s.sigma = b.P_s.diagonal().cwiseMax(0.0).cwiseSqrt();
  if (visit) visit(b.node, b.P, s.dx, b.P_s);
  return s;
}
}  // namespace

BackwardResult smooth_backward(const std::string& log_path, const NodeVisitor& visit,
                               const std::function<void(std::uint64_t, std::uint64_t)>& progress) {
  BackwardResult res;
  SmootherLogReader reader(log_path);
  if (!reader.ok()) {
    res.error = reader.error();
    return res;
  }
  Backward b;
  LogRecordView rec;
  while (reader.previous(rec)) {
    ++res.records;
    if (progress && (res.records & 1023u) == 0) progress(reader.size_bytes() - reader.position(), reader.size_bytes());
    const double* d = rec.data.data();
    switch (rec.kind) {
      case RecordKind::propagation:
        decode_propagation(d, b.M);
        through_transition(b);
        break;
      case RecordKind::map:
        b.M = Eigen::Map<const StateMat>(d);
        through_transition(b);
        break;
      case RecordKind::update:
        res.error = through_update(b, rec);
        if (!res.error.empty()) return res;
        break;
      case RecordKind::node:
        if (rec.data.size() != node_doubles()) {
          res.error = "smoother log: damaged node record";
          return res;
        }
        res.nodes.push_back(smoothed_at_node(b, d, visit));
        break;
    }
    b.Lambda = (0.5 * (b.Lambda + b.Lambda.transpose())).eval();
  }
  if (!reader.ok()) res.error = reader.error();
  std::reverse(res.nodes.begin(), res.nodes.end());
  if (progress) progress(reader.size_bytes(), reader.size_bytes());
  return res;
}

WholeState apply_error(const ForwardNode& f, const StateVec& dx) {
  using namespace nav::sx;
  WholeState w;
  w.position = nav::Earth::wgs84().displace(f.position, dx.segment<3>(kPos));
  w.v_n_mps = f.v_n_mps + dx.segment<3>(kVel);
  // C_true = exp([phi x]) C_est (nav/state_index.hpp).
  w.q_n_b = (nav::quat_from_rotvec(dx.segment<3>(kAtt)) * f.q_n_b).normalized();
  w.misalignment_rad = f.misalignment_rad + dx.segment<3>(kDvlMis);
  w.scale_factor = f.scale_factor + dx(kDvlScale);
  return w;
}

}  // namespace post
