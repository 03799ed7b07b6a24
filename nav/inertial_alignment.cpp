// SPDX-License-Identifier: Apache-2.0
#include "nav/inertial_alignment.hpp"

#include <Eigen/SVD>
#include <cmath>

#include "nav/imu_sample_check.hpp"

namespace nav {
namespace {

// (x - sin x) / x^3 and (x^2/2 - 1 + cos x) / x^4, stable for small x (series below 1, whose
// terms fall by x^2 / ((2k+4)(2k+5)) each, so 10 terms are exact to double precision).
double f3(double x) {
  if (std::abs(x) >= 1.0) return (x - std::sin(x)) / (x * x * x);
  double term = 1.0 / 6.0, sum = 0.0;
  for (int k = 0; k < 10; ++k) {
    sum += term;
    term *= -x * x / ((2.0 * k + 4.0) * (2.0 * k + 5.0));
  }
  return sum;
}
double f4(double x) {
  if (std::abs(x) >= 1.0) return (0.5 * x * x - 1.0 + std::cos(x)) / (x * x * x * x);
  double term = 1.0 / 24.0, sum = 0.0;
  for (int k = 0; k < 10; ++k) {
    sum += term;
    term *= -x * x / ((2.0 * k + 5.0) * (2.0 * k + 6.0));
  }
  return sum;
}

// Inefficiency factors of the tapered, projected fit relative to the optimal gyrocompass (see
// sigma_attitude_rad below). Computed once, offline, as the standard deviation of the weighted
// least-squares coefficient of t^3 (heading) resp. t^2 (tilt) with regressors {1, t, t^2, t^3}
// and weight t (T - t) on [0, T] when the residual is a doubly (ARW) or singly (VRW) integrated
// Brownian motion, normalised to the optimal estimators (discretised with 2e4 points). Without
// the taper the factors would be 1.28, 5.05 and 2.79.
constexpr double kHeadingArwFactor = 1.35;  // vs ARW / (W sqrt(T))
constexpr double kHeadingVrwFactor = 5.94;  // vs VRW / (g W T^1.5)
constexpr double kTiltVrwFactor = 3.23;     // vs VRW / (g sqrt(T))

}  // namespace

InertialFrameAligner::InertialFrameAligner(const Geodetic& approximate_position,
                                           const AlignmentConfig& config, double min_duration_s)
    : position_(approximate_position),
      config_(config),
      min_duration_s_(min_duration_s),
      omega_ie_n_(Earth::wgs84().omega_ie_n(approximate_position.lat_rad)),
      gravity_n_(Earth::wgs84().gravity_n(approximate_position.lat_rad, approximate_position.h_m)) {}

void InertialFrameAligner::reset() {
  const Geodetic p = position_;
  const AlignmentConfig c = config_;
  const double m = min_duration_s_;
  const std::uint64_t rej = rejected_, rst = restarts_;
  *this = InertialFrameAligner(p, c, m);
  rejected_ = rej;
  restarts_ = rst;
}

bool InertialFrameAligner::add(const ImuSample& s) {
  last_reject_ = Reject::None;
  switch (check_imu_sample(s)) {
    case ImuSampleFault::None: break;
    case ImuSampleFault::NonFinite: last_reject_ = Reject::NonFinite; break;
    case ImuSampleFault::BadInterval: last_reject_ = Reject::BadInterval; break;
    case ImuSampleFault::Implausible: last_reject_ = Reject::Implausible; break;
  }
  if (last_reject_ == Reject::None && started_ && s.t <= last_t_) {
    last_reject_ = Reject::TimeNotIncreasing;
  }
  if (last_reject_ != Reject::None) {
    ++rejected_;
    return false;
  }
  if (started_) {
    // A gap: the increments of the missing interval cannot be recovered, C_b0_b would be wrong.
    const double gap_s = seconds_between(last_t_, s.t) - s.dt_s;
    if (std::abs(gap_s) > 0.5 * s.dt_s) {
      const std::uint64_t rst = restarts_ + 1;
      reset();
      restarts_ = rst;
    }
  }
  if (!started_) start_from(s);
  integrate(s);
  return true;
}

void InertialFrameAligner::start_from(const ImuSample& s) {
  started_ = true;
  t0_ = Time{s.t.ns - static_cast<std::int64_t>(std::llround(s.dt_s * 1e9))};
  last_t_ = t0_;
}

void InertialFrameAligner::integrate(const ImuSample& s) {
  const double dt = seconds_between(last_t_, s.t);
  const CorrectedIncrement c = corrector_.next(s.dtheta_b_rad, s.dvel_b_mps);

  // Velocity and position loci in b0: dV = C_b0_b(k-1) dv; trapezoid for the second integral.
  const Vec3 dV = q_b0_b_ * c.dvel_b_mps;
  p_b0_ += v_b0_ * dt + 0.5 * dV * dt;
  v_b0_ += dV;
  q_b0_b_ = (q_b0_b_ * quat_from_rotvec(c.rotation_b_rad)).normalized();
  last_t_ = s.t;
  elapsed_s_ = seconds_between(t0_, s.t);

  // Running sums of the projected Wahba problem.
  const double t = elapsed_s_;
  const Vec3 q = reference_position(t);
  ++n_;
  const Mat3 qp = q * p_b0_.transpose();
  double tj = 1.0;
  for (std::size_t j = 0; j < 5; ++j) {
    s_t_[j] += tj;
    if (j < 4) {
      s_p_[j] += tj * p_b0_;
      s_q_[j] += tj * q;
    }
    if (j < 3) s_qp_[j] += tj * qp;
    tj *= t;
  }
}

// q(t) = int_0^t int_0^s C_n0_n(u) (-g_n) du ds with C_n0_n(u) = exp(u K), K = [w_ie_n x]
// (moored: the NED frame turns with the Earth only). Rodrigues: exp(uK) = I + sin(wu)/w K +
// (1 - cos wu)/w^2 K^2, integrated twice in closed form:
//   int int exp(uK) = t^2/2 I + t^3 f3(wt) K + t^4 f4(wt) K^2.
Vec3 InertialFrameAligner::reference_position(double t) const {
  const double w = omega_ie_n_.norm();
  const double x = w * t;
  const Vec3 f = -gravity_n_;
  const Vec3 kf = omega_ie_n_.cross(f);
  const Vec3 kkf = omega_ie_n_.cross(kf);
  return 0.5 * t * t * f + t * t * t * f3(x) * kf + t * t * t * t * f4(x) * kkf;
}

// Weighted Wahba with nuisance terms. For a fixed rotation R the cost
//   J = sum_k w_k |q_k - R p_k - c0 - c1 t_k|^2,   w_k = t_k (T - t_k)
// is minimised over (c0, c1) by the weighted least-squares fit of (q - R p) on {1, t}; with
// W = diag(w), X = [1 t] and the (W-orthogonal) projector M = I - X (X^T W X)^-1 X^T W,
//   J = const - 2 tr(R^T B),   B = Q^T W M P = Q^T W P - (Q^T W X) (X^T W X)^-1 (X^T W P),
// and every product expands into the running sums because w is a polynomial in t:
//   Q^T W P = T S_qp[1] - S_qp[2],  Q^T W X = [T S_q[1] - S_q[2], T S_q[2] - S_q[3]],
//   X^T W X = [[T S_1 - S_2, T S_2 - S_3], [T S_2 - S_3, T S_3 - S_4]].
// R is Wahba's solution for B (Markley 1988 SVD method: B = U S V^T,
// R = U diag(1, 1, det U det V) V^T).
std::optional<Mat3> InertialFrameAligner::C_n0_b0() const {
  if (!started_ || n_ < 10 || elapsed_s_ < min_duration_s_) return std::nullopt;
  const double T = elapsed_s_;
  const double g00 = T * s_t_[1] - s_t_[2], g01 = T * s_t_[2] - s_t_[3], g11 = T * s_t_[3] - s_t_[4];
  const double det = g00 * g11 - g01 * g01;
  if (!(det > 0.0)) return std::nullopt;
  const double a00 = g11 / det, a01 = -g01 / det, a11 = g00 / det;
  const Vec3 qw0 = T * s_q_[1] - s_q_[2], qw1 = T * s_q_[2] - s_q_[3];
  const Vec3 pw0 = T * s_p_[1] - s_p_[2], pw1 = T * s_p_[2] - s_p_[3];
  const Mat3 B = (T * s_qp_[1] - s_qp_[2]) -
                 (a00 * qw0 * pw0.transpose() + a01 * (qw0 * pw1.transpose() + qw1 * pw0.transpose()) +
                  a11 * qw1 * pw1.transpose());
  if (!B.allFinite()) return std::nullopt;
  const Eigen::JacobiSVD<Mat3> svd(B, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Vec3 sv = svd.singularValues();
  // Rank 2 needed: the vertical (gravity) and the direction in which the Earth's rotation has
  // turned gravity in b0. Its singular value grows as (W t)^2 relative to the first.
  if (!(sv(0) > 0.0) || !(sv(1) > 1e-10 * sv(0))) return std::nullopt;
  const Mat3 U = svd.matrixU();
  const Mat3 V = svd.matrixV();
  const double d = U.determinant() * V.determinant();
  const Mat3 R = U * Vec3(1.0, 1.0, d).asDiagonal() * V.transpose();
  if (!R.allFinite()) return std::nullopt;
  return R;
}

std::optional<Mat3> InertialFrameAligner::C_n_b() const {
  const auto R = C_n0_b0();
  if (!R) return std::nullopt;
  const double w = omega_ie_n_.norm();
  const Mat3 C_n_n0 = Eigen::AngleAxisd(-w * elapsed_s_, omega_ie_n_ / w).toRotationMatrix();
  const Mat3 C = C_n_n0 * (*R) * q_b0_b_.toRotationMatrix();
  if (!C.allFinite()) return std::nullopt;
  return C;
}

// Attitude 1-sigma allowed by the inertial sensor errors after T = elapsed_s() of moored
// alignment. W = Omega_ie cos(L) (horizontal Earth rate), g = |g_n|.
//
// Linearise the fit about the truth: R = (I + [d x]) R_true, d = (dN, dE, dD) in n0. The
// projected loci are q~(t) = V(t) down + H(t) west with V ~ g t^2/2 and H ~ g W t^3/6 (the
// Earth's rotation swings gravity westward in the inertial frame: w_ie x down = W west). A
// residual e(t) along north is explained by d x q~ = (dE V + dD H) north, so heading dD and
// east tilt dE are the least-squares coefficients of the t^3 and t^2 shapes of the north
// residual (after the {1, t} nuisance fit) -- weighted least squares on {1, t, t^2, t^3}.
//
// Heading:
//  * east gyro bias eps_E: the computed b0 frame tilts by eps_E t about east, which adds
//    g eps_E t^3/6 to the north residual -- exactly the heading shape, so (any weighting)
//    dD = -eps_E / W (the classical gyrocompass limit, Titterton & Weston ch. 10);
//  * ARW N_g: the tilt is a Brownian motion, the north residual its double integral times g;
//    the best possible estimate of the rate W dD from a random walk over T has variance
//    N_g^2 / T, so dD >= N_g / (W sqrt(T)); our fit is k = 1.35 times that;
//  * VRW N_a: the residual is an integrated Brownian motion; an optimal fit of the acceleration
//    slope g W dD gives sqrt(12) N_a / (g W T^1.5); our fit: 5.94 N_a / (g W T^1.5);
//  * horizontal accelerometer bias b: body-fixed, so in b0 it turns with the vertical Earth rate
//    Omega sin L and leaves a north t^3 term: dD = tan(L) b_E / g;
//  * the vertical gyro error since the start (C_b0_b at the latest sample): eps_D T, N_g sqrt(T).
// Tilt (each of north and east):
//  * accelerometer bias: (-b_E, b_N) / g (the classical levelling limit);
//  * VRW: 3.23 N_a / (g sqrt(T)) (t^2 coefficient);
//  * gyro drift of C_b0_b since the start, bounded by eps T + N_g sqrt(T) (conservative: the fit
//    cancels part of it).
// Gyro bias: the turn-on uncertainty, the bias instability and the rate random walk over T,
// eps^2 = s_init^2 + s_instab^2 + RRW^2 T / 3; accelerometer bias likewise (s_init, s_instab).
// The contributions are independent and added in quadrature. The test suite checks the bias
// terms to their predicted values and the random part by Monte Carlo (alignment_test.cpp); a
// 200-run Monte Carlo of the moored 45 N case gave heading rms ARW-only 0.0775 / 0.0579 deg at
// 300 / 600 s (predicted 0.0756 / 0.0534), VRW-only 0.0428 / 0.0148 (predicted 0.0432 / 0.0153),
// both 0.0915 / 0.0574 (predicted 0.0871 / 0.0556): agreement within the 5 % sampling error.
// Not included -- the wave/mooring residual, which the aligner cannot know: a horizontal
// displacement A sin(w t + phase) along north is bounded, but it still leaks into the heading.
// Computed as above (worst phase, offline), the leak is about
//   3e4 A / (w^2 g W T^5)   with the taper, for w T >= 15 (without it: 1700 A / (w g W T^4)).
// For A = 0.25 m at 8 s: 1e-5 rad at 300 s, 3e-7 rad at 600 s; for A = 1 m at 10 s, 6e-5 rad at
// 300 s; for slow mooring drift (A = 5 m at 60 s period) 0.011 rad at 300 s, 3.5e-4 rad at 600 s
// -- there the alignment has to run longer or the fine alignment (Kalman filter with the moored
// position/velocity pseudo-measurements) must take over. Also not included: scale factors.
Vec3 InertialFrameAligner::sigma_attitude_rad(const ImuNoise& imu) const {
  const double T = std::max(elapsed_s_, 1.0);
  const double W = std::max(omega_ie_n_.head<2>().norm(), 1e-9);
  const double g = gravity_n_.norm();
  const double tan_l = std::tan(position_.lat_rad);
  const double eps = std::sqrt(imu.gyro_bias_initial_sigma_radps * imu.gyro_bias_initial_sigma_radps +
                               imu.gyro_bias_instability_radps * imu.gyro_bias_instability_radps +
                               imu.gyro_rrw_radps_per_sqrt_s * imu.gyro_rrw_radps_per_sqrt_s * T / 3.0);
  const double ba = std::hypot(imu.accel_bias_initial_sigma_mps2, imu.accel_bias_instability_mps2);
  const double ng = imu.gyro_arw_rad_per_sqrt_s;
  const double na = imu.accel_vrw_mps_per_sqrt_s;
  const double sT = std::sqrt(T);

  const double h_bias = eps / W;
  const double h_arw = kHeadingArwFactor * ng / (W * sT);
  const double h_vrw = kHeadingVrwFactor * na / (g * W * T * sT);
  const double h_acc = ba / g * std::abs(tan_l);
  const double h_end = std::hypot(eps * T, ng * sT);
  const double heading = std::sqrt(h_bias * h_bias + h_arw * h_arw + h_vrw * h_vrw + h_acc * h_acc +
                                   h_end * h_end);

  const double l_acc = ba / g;
  const double l_vrw = kTiltVrwFactor * na / (g * sT);
  const double l_gyro = eps * T + ng * sT;
  const double level = std::sqrt(l_acc * l_acc + l_vrw * l_vrw + l_gyro * l_gyro);
  return Vec3(level, level, heading);
}

}  // namespace nav
