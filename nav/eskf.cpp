// SPDX-License-Identifier: Apache-2.0
#include "nav/eskf.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <Eigen/Cholesky>

#include "nav/chi_square.hpp"
#include "nav/filter_observer.hpp"
#include "nav/imu_sample_check.hpp"

namespace nav {

using namespace sx;

namespace {
constexpr double kDisabledStateVariance = 1e-6;
// 1 us: a time offset that is not estimated adds nothing measurable to S.
constexpr double kDisabledTimeOffsetVariance = 1e-12;
constexpr double kRateLowPass_s = 0.05;
// An interval this many times the usual one is an outage, not sampling jitter (the daemon's
// clock model calls a gap at the same factor, ClockOptions::imu_gap_factor).
constexpr double kImuGapFactor = 1.5;
// Longest gap held at the measured rate (a few lost frames); longer ones are coasted.
constexpr double kMaxRateHold_s = 0.05;

bool finite(const Vec3& v) { return v.allFinite(); }
/// The state moved by dt (|dt| <= half an IMU interval) with its stored rates: a time of
/// validity between IMU ticks (a DVL latency) is predicted at that time, not at the nearest tick
/// (5 ms at 0.5 m/s^2 would be 2.5 mm/s, the DVL's own noise floor).
void move_to(Nominal& x, double dt) {
  x.nav.t = Time{x.nav.t.ns + static_cast<std::int64_t>(std::llround(dt * 1e9))};
  x.nav.v_n_mps += x.accel_n_mps2 * dt;
  x.nav.position = Earth::wgs84().displace(x.nav.position, x.nav.v_n_mps * dt);
  x.nav.q_n_b = (x.nav.q_n_b * quat_from_rotvec(body_rate_wrt_nav(x) * dt)).normalized();
  x.gyro_raw_radps += x.angular_accel_b_radps2 * dt;
}
}  // namespace

namespace {
ErrorModelTaus taus_of(const NavigatorConfig& cfg) {
  return ErrorModelTaus{cfg.imu.gyro_bias_tau_s, cfg.imu.accel_bias_tau_s, cfg.gnss.bias_tau_s,
                        cfg.dvl.bias_sigma_mps > 0.0 ? cfg.dvl.bias_tau_s : 0.0,
                        cfg.dvl.scale_drift_sigma > 0.0 ? cfg.dvl.scale_drift_tau_s : 0.0, cfg.dvl.current_tau_s};
}
}  // namespace

EskfCore::EskfCore(const NavigatorConfig& cfg) : cfg_(cfg), taus_(taus_of(cfg)), covariance_(taus_) {
  P_.setZero();
  qc_ = process_noise_density(cfg.imu, cfg.gnss, cfg.dvl, cfg.dvl_misalignment_process_radps, cfg.dvl_scale_process_per_s);
  dvl_bias_estimated_ = cfg.dvl.bias_sigma_mps > 0.0;
  gnss_bias_estimated_ = cfg.gnss.bias_sigma_horizontal_m > 0 || cfg.gnss.bias_sigma_vertical_m > 0;
  mask_.setOnes();
  if (!gnss_bias_estimated_) mask_.segment<3>(kGnssBias).setZero();
  if (!cfg.dvl.estimate_time_offset) mask_(kDvlTime) = 0.0;
  if (!dvl_bias_estimated_) mask_.segment<3>(kDvlBias).setZero();
  if (!cfg.dvl.estimate_lever_arm) mask_.segment<3>(kDvlLever).setZero();
  if (!sound_speed_estimated()) mask_(kDvlSoundSpeed) = 0.0;
  qc_(kDvlTime) = cfg.dvl.estimate_time_offset ? std::pow(cfg.dvl.time_offset_process_s_per_sqrt_s, 2) : 0.0;
  history_.entries.resize(std::max<std::size_t>(cfg.history_capacity, 8));
  history_.keep = history_.entries.size();
  set_calibration(DvlCalibration{});
  set_calibration_estimated(false);
}

void EskfCore::reset(const NavState& s, const Vec3& sp, const Vec3& sv, const Vec3& sa, const Vec3& bg,
                     const Vec3& ba) {
  const Eigen::Matrix4d cal_block = P_.block<4, 4>(kDvlMis, kDvlMis);
  projected_valid_ = false;
  ins_.reset(s);
  current_.nav = ins_.state();
  current_.gyro_raw_radps.setZero();
  current_.gyro_bias_radps = bg;
  current_.accel_bias_mps2 = ba;
  current_.gnss_bias_ned_m.setZero();
  current_.dvl_time_offset_s = 0.0;
  current_.dvl_bias_d_mps.setZero();
  current_.dvl_sound_speed_scale = 0.0;
  current_.dvl_lever_correction_b_m.setZero();
  current_.accel_n_mps2.setZero();
  current_.angular_accel_b_radps2.setZero();
  P_.setZero();
  P_.diagonal().segment<3>(kPos) = sp.cwiseAbs2();
  P_.diagonal().segment<3>(kVel) = sv.cwiseAbs2();
  P_.diagonal().segment<3>(kAtt) = sa.cwiseAbs2();
  P_.diagonal().segment<3>(kGyroBias).setConstant(std::pow(cfg_.imu.gyro_bias_initial_sigma_radps, 2));
  P_.diagonal().segment<3>(kAccelBias).setConstant(std::pow(cfg_.imu.accel_bias_initial_sigma_mps2, 2));
  P_.block<4, 4>(kDvlMis, kDvlMis) = cal_block;
  if (gnss_bias_estimated_) {
    P_.diagonal().segment<2>(kGnssBias).setConstant(std::pow(cfg_.gnss.bias_sigma_horizontal_m, 2));
    P_(kGnssBias + 2, kGnssBias + 2) = std::max(std::pow(cfg_.gnss.bias_sigma_vertical_m, 2), kDisabledStateVariance);
  } else {
    P_.diagonal().segment<3>(kGnssBias).setConstant(kDisabledStateVariance);
  }
  P_(kDvlTime, kDvlTime) =
      cfg_.dvl.estimate_time_offset ? std::pow(cfg_.dvl.time_offset_sigma_s, 2) : kDisabledTimeOffsetVariance;
  // Stationary start of the Gauss-Markov bias; when not modelled, 0.1 um/s adds nothing to S.
  P_.diagonal().segment<3>(kDvlBias).setConstant(dvl_bias_estimated_ ? std::pow(cfg_.dvl.bias_sigma_mps, 2) : 1e-14);
  P_.diagonal().segment<3>(kDvlLever).setConstant(std::max(std::pow(cfg_.dvl.lever_arm_sigma_m, 2), 1e-14));
  P_(kDvlSoundSpeed, kDvlSoundSpeed) = sound_speed_estimated() ? std::pow(cfg_.dvl.scale_drift_sigma, 2) : 1e-14;
  // The current is unknown to its stationary sigma until water-track pings see it.
  P_.diagonal().segment<2>(kCurrent).setConstant(std::max(std::pow(cfg_.dvl.current_sigma_mps, 2), 1e-14));
  current_.water_current_n_mps.setZero();
  covariance_.restart();
  rate_samples_ = 0;
  history_.size = 0;
  history_.head = 0;
  history_.pending_count = 0;
  push_history();
  initialised_ = true;
  if (observer_) {  // only the calibration's error carries over
    StateMat J = StateMat::Zero();
    J.block<4, 4>(kDvlMis, kDvlMis).setIdentity();
    observer_->on_linear_map(current_, P_, J);
  }
}

namespace {
/// The interval one IMU sample's increments are integrated over.
struct ImuInterval {
  double dt_s;
  Vec3 dtheta_b_rad, dvel_b_mps;
  double unseen_s;  ///< lost before the sample: the covariance grows by the motion not seen
};

// Samples lost before this one: the time since the previous sample is longer than the
// interval its increments span. A short gap is held at this sample's rate (a lost frame
// or two in a turn loses no heading); a long one is coasted at constant velocity and
// attitude, since holding a wave's instantaneous roll rate for seconds does more harm than
// good. Either way the covariance grows by the motion not seen (NavigatorConfig).
ImuInterval bridge_lost_samples(const ImuSample& s, bool initialised, Time prev_t, Strapdown& ins) {
  ImuInterval iv{s.dt_s, s.dtheta_b_rad, s.dvel_b_mps, 0.0};
  if (!initialised) return iv;
  const double span_s = seconds_between(prev_t, s.t);
  if (span_s > kImuGapFactor * iv.dt_s) {
    iv.unseen_s = span_s - iv.dt_s;
    if (iv.unseen_s <= kMaxRateHold_s) {
      iv.dtheta_b_rad *= span_s / iv.dt_s;
      iv.dvel_b_mps *= span_s / iv.dt_s;
      iv.dt_s = span_s;
    } else {
      NavState& x = ins.mutable_state();
      x.position = Earth::wgs84().displace(x.position, x.v_n_mps * iv.unseen_s);
      x.t = Time{s.t.ns - static_cast<std::int64_t>(std::llround(iv.dt_s * 1e9))};
    }
  }
  return iv;
}

bool all_finite(const NavState& x) {
  return finite(x.v_n_mps) && x.q_n_b.coeffs().allFinite() && std::isfinite(x.position.lat_rad) &&
         std::isfinite(x.position.lon_rad) && std::isfinite(x.position.h_m);
}

// Lever-arm terms need the rate at the end of the interval t, not its average (the rate at
// t - dt/2). Linear extrapolation from two averages leaves -dt^2/3 w'': for wave motion
// w'' = -Omega^2 w, a gain error of (Omega dt)^2 / 3 on w x l (1.3e-3 at Omega = 6 rad/s, 100
// Hz) that a steep short sea turns into a scale-factor error (4e-4 at Hs 1 m, Tp 3 s). The
// quadratic whose averages over the last three intervals match them gives
//   w(t) = (11 a0 - 7 a1 + 2 a2) / 6 + O(dt^3 w''')   (a0 newest; equal intervals assumed).
// `held`: how many of the older averages a1, a2 there are.
Vec3 end_of_interval_rate(const Vec3& a0, const Vec3& a1, const Vec3& a2, int held) {
  if (held >= 2) return (11.0 * a0 - 7.0 * a1 + 2.0 * a2) / 6.0;
  if (held == 1) return a0 + 0.5 * (a0 - a1);
  return a0;
}

// The rates of change only enter Jacobians (the time-offset column, move_to): low-pass them
// (first order, 50 ms) so that sensor noise differenced over one 10 ms step (VRW ~3e-3 m/s^2
// for a FOG IMU) does not pose as information about the time offset.
void low_pass_rates_of_change(Nominal& x, const Vec3& w_dot_b_radps2, const Vec3& v_before_n_mps,
                              const Vec3& v_after_n_mps, double dt) {
  const double lp = std::min(1.0, dt / kRateLowPass_s);
  x.angular_accel_b_radps2 += lp * (w_dot_b_radps2 - x.angular_accel_b_radps2);
  x.accel_n_mps2 += lp * ((v_after_n_mps - v_before_n_mps) / dt - x.accel_n_mps2);
}

/// exp(-dt / tau) of each Gauss-Markov state (gyro, accel, GNSS bias, DVL bias, sound speed,
/// current); 1 where tau is 0 (a random constant).
std::array<double, 6> decay_factors(const ErrorModelTaus& taus, double dt) {
  auto factor = [dt](double tau_s) { return tau_s > 0 ? std::exp(-dt / tau_s) : 1.0; };
  return {factor(taus.gyro_bias_tau_s), factor(taus.accel_bias_tau_s),      factor(taus.gnss_bias_tau_s),
          factor(taus.dvl_bias_tau_s),  factor(taus.dvl_sound_speed_tau_s), factor(taus.current_tau_s)};
}

/// The estimated Gauss-Markov states decay toward zero between updates.
void decay_gauss_markov(Nominal& x, const std::array<double, 6>& f, const ErrorModelTaus& taus, bool gnss_bias_estimated) {
  if (taus.gyro_bias_tau_s > 0) x.gyro_bias_radps *= f[0];
  if (taus.accel_bias_tau_s > 0) x.accel_bias_mps2 *= f[1];
  if (gnss_bias_estimated && taus.gnss_bias_tau_s > 0) x.gnss_bias_ned_m *= f[2];
  if (taus.dvl_bias_tau_s > 0) x.dvl_bias_d_mps *= f[3];
  if (taus.dvl_sound_speed_tau_s > 0) x.dvl_sound_speed_scale *= f[4];
  if (taus.current_tau_s > 0) x.water_current_n_mps *= f[5];
}

/// The motion not seen during an IMU outage of unseen_s (a constant acceleration and rate of
/// these sigmas), added to the position, velocity and attitude variances.
void grow_by_unseen_motion(StateMat& P, double unseen_s, double accel_sigma_mps2, double rate_sigma_radps) {
  const double a = accel_sigma_mps2, w = rate_sigma_radps;
  P.diagonal().segment<3>(kPos).array() += std::pow(0.5 * a * unseen_s * unseen_s, 2);
  P.diagonal().segment<3>(kVel).array() += std::pow(a * unseen_s, 2);
  P.diagonal().segment<3>(kAtt).array() += std::pow(w * unseen_s, 2);
}
}  // namespace

StepStatus EskfCore::propagate(const ImuSample& s) {
  if (check_imu_sample(s) != ImuSampleFault::None) return StepStatus::RejectedInvalid;
  if (initialised_ && s.t <= current_.nav.t) return StepStatus::RejectedTimeOrder;
  projected_valid_ = false;

  const ImuInterval iv = bridge_lost_samples(s, initialised_, current_.nav.t, ins_);
  const double dt = iv.dt_s;
  const NavState before = ins_.state();
  Increments inc;
  inc.dt_s = dt;
  inc.dtheta_b_rad = iv.dtheta_b_rad - current_.gyro_bias_radps * dt;
  inc.dvel_b_mps = iv.dvel_b_mps - current_.accel_bias_mps2 * dt;
  ins_.step(s.t, inc);
  const NavState& after = ins_.state();
  if (!all_finite(after)) {
    ins_.mutable_state() = before;
    return StepStatus::RejectedNumerical;
  }
  current_.nav = after;

  const Vec3 avg_rate = iv.dtheta_b_rad / dt;
  current_.gyro_raw_radps = end_of_interval_rate(avg_rate, prev_avg_rate_, prev2_avg_rate_, rate_samples_);
  const Vec3 w_dot = rate_samples_ >= 1 ? Vec3((avg_rate - prev_avg_rate_) / dt) : Vec3::Zero();
  low_pass_rates_of_change(current_, w_dot, before.v_n_mps, after.v_n_mps, dt);
  prev2_avg_rate_ = prev_avg_rate_;
  prev_avg_rate_ = avg_rate;
  rate_samples_ = std::min(rate_samples_ + 1, 2);
  last_f_b_ = inc.dvel_b_mps / dt;
  last_dt_s_ = dt;

  // The decay factors depend on dt only, which is the same from one sample to the next: kept
  // for the last dt (bit-identical).
  if (dt != decay_dt_s_) {
    decay_ = decay_factors(taus_, dt);
    decay_dt_s_ = dt;
  }
  decay_gauss_markov(current_, decay_, taus_, gnss_bias_estimated_);

  // The gravity gradient changes by ~1e-3 per 10 km: the mechanization's, taken at its gravity
  // reference (refreshed every 10 m of height, 200 m of latitude; nav/local_gravity.hpp), serves.
  const ErrorModelPoint point{after.position,        after.v_n_mps, after.q_n_b.toRotationMatrix(), ins_.specific_force_n_mps2(),
                              ins_.gravity_jacobian_ned(), &ins_.latitude_terms_now()};
  covariance_.accumulate(error_model_blocks(point, taus_), dt);
  if (covariance_.elapsed_s() >= cfg_.covariance_interval_s || iv.unseen_s > 0.0) flush_covariance();
  if (iv.unseen_s > 0.0) {
    grow_by_unseen_motion(P_, iv.unseen_s, cfg_.imu_gap_accel_sigma_mps2, cfg_.imu_gap_rate_sigma_radps);
    ++imu_outages_;
  }
  push_history();
  return StepStatus::Ok;
}

EskfCore::HistoryRing& EskfCore::HistoryRing::operator=(const HistoryRing& o) {
  if (this == &o) return *this;
  if (entries.size() != o.entries.size()) entries.resize(o.entries.size());  // same config: never
  keep = o.keep;
  size = std::min(o.size, o.keep);
  head = o.head;
  pushed = o.pushed;
  // The newest `size` entries in place: at most two contiguous runs (no index arithmetic each).
  const std::size_t n = entries.size(), start = (head + n - size) % n, first = std::min(size, n - start);
  std::copy(o.entries.begin() + static_cast<std::ptrdiff_t>(start),
            o.entries.begin() + static_cast<std::ptrdiff_t>(start + first), entries.begin() + static_cast<std::ptrdiff_t>(start));
  std::copy(o.entries.begin(), o.entries.begin() + static_cast<std::ptrdiff_t>(size - first), entries.begin());
  pending_count = o.pending_count;
  for (std::size_t k = 0; k < pending_count; ++k) pending[k] = o.pending[k];
  return *this;
}

void EskfCore::flush_covariance() {
  const double dt_s = covariance_.elapsed_s();
  if (dt_s > 0.0) projected_valid_ = false;
  covariance_.form(P_, qc_);
  if (observer_ && dt_s > 0.0)
    observer_->on_propagated(current_, P_, dt_s, covariance_.transition_coupled(), covariance_.transition_uncoupled());
}

void EskfCore::set_observer(FilterObserver* observer) {
  observer_ = observer;
  if (observer_) observer_->on_linear_map(current_, P_, StateMat::Zero());
}

void EskfCore::push_history() {
  history_.entries[history_.head] =
      HistoryEntry{current_.nav, current_.gyro_raw_radps, current_.accel_n_mps2, current_.angular_accel_b_radps2};
  history_.head = (history_.head + 1) % history_.entries.size();
  history_.size = std::min(history_.size + 1, history_.entries.size());
  ++history_.pushed;
  history_.keep = std::min(history_.entries.size(),
                           static_cast<std::size_t>(cfg_.max_latency_s / std::max(last_dt_s_, 1e-4)) + 3);
}

const Nominal* EskfCore::nominal_at(Time t, UpdateStatus& status) {
  status = UpdateStatus::Accepted;
  if (!initialised_) {
    status = UpdateStatus::RejectedNotReady;
    return nullptr;
  }
  const double ahead_s = seconds_between(current_.nav.t, t);
  if (ahead_s > 1.0001 * last_dt_s_) {
    status = UpdateStatus::RejectedFuture;
    return nullptr;
  }
  if (ahead_s >= -0.5 * last_dt_s_) {
    if (ahead_s == 0.0) return &current_;
    at_time_.value = current_;
    move_to(at_time_.value, ahead_s);
    return &at_time_.value;
  }
  if (-ahead_s > cfg_.max_latency_s) {
    status = UpdateStatus::RejectedTooLate;
    return nullptr;
  }
  // Walk back from the newest entry to the one nearest t.
  const std::size_t none = history_.entries.size();
  std::size_t best = none, best_i = 0;
  double best_err = 1e300;
  for (std::size_t i = 0; i < history_.size; ++i) {
    const std::size_t idx = (history_.head + none - 1 - i) % none;
    const double err = std::fabs(seconds_between(history_.entries[idx].nav.t, t));
    if (err < best_err) {
      best_err = err;
      best = idx;
      best_i = i;
    } else if (err > best_err) {
      break;  // entries are in time order: we passed the nearest one
    }
  }
  if (best == none || best_err > last_dt_s_) {
    status = UpdateStatus::RejectedTooLate;
    return nullptr;
  }
  const HistoryEntry& e = history_.entries[best];
  at_time_.value = current_;
  at_time_.value.nav = history_.corrected(best_i);
  at_time_.value.gyro_raw_radps = e.gyro_raw_radps;
  at_time_.value.accel_n_mps2 = e.accel_n_mps2;
  at_time_.value.angular_accel_b_radps2 = e.angular_accel_b_radps2;
  move_to(at_time_.value, seconds_between(e.nav.t, t));
  return &at_time_.value;
}

template <int M>
UpdateResult EskfCore::update(const Linearized<M>& m, double gate) {
  UpdateResult r;
  r.dof = M;
  r.gate = gate;
  if (!m.y.allFinite() || !m.H.allFinite() || !m.R.allFinite()) {
    r.status = UpdateStatus::RejectedInvalid;
    return r;
  }
  flush_covariance();
  Eigen::Matrix<double, kN, M> PHt;
  // The DVL's adaptive noise asked for H P H^T of this very H and P (projected_covariance): its
  // P H^T, the same product of the same operands, is taken rather than formed again.
  bool reuse = false;
  if constexpr (M == 3) reuse = projected_valid_ && m.H == projected_H_;
  projected_valid_ = false;
  if constexpr (M == 3) {
    if (reuse) PHt = projected_PHt_;
  }
  if (!reuse) PHt.noalias() = P_.lazyProduct(m.H.transpose());
  const Eigen::Matrix<double, M, M> S = m.H * PHt + m.R;
  const Eigen::LLT<Eigen::Matrix<double, M, M>> llt(S);
  if (llt.info() != Eigen::Success) {
    r.status = UpdateStatus::RejectedNumerical;
    return r;
  }
  r.nis = m.y.dot(llt.solve(m.y));
  for (int i = 0; i < std::min(M, 3); ++i) {
    r.innovation[static_cast<std::size_t>(i)] = m.y(i);
    r.innovation_sigma[static_cast<std::size_t>(i)] = std::sqrt(S(i, i));
  }
  if (!std::isfinite(r.nis)) {
    r.status = UpdateStatus::RejectedNumerical;
    return r;
  }
  if (r.nis > r.gate) {
    r.status = UpdateStatus::RejectedGate;
    return r;
  }
  Eigen::Matrix<double, kN, M> K = llt.solve(PHt.transpose()).transpose();
  // Consider states get no correction (Schmidt-Kalman), unless a smoother needs the optimal gain.
  if (!observer_ || !observer_->needs_optimal_gain()) K = (mask_.asDiagonal() * K).eval();
  const StateVec dx = K * m.y;
  // Joseph form, valid for the masked (sub-optimal) K too.
  P_backup_.value = P_;
  joseph_update<M>(P_, K, PHt, S);
  if (!dx.allFinite() || !P_.allFinite() || (P_.diagonal().array() <= 0.0).any()) {
    P_ = P_backup_.value;
    ++numerical_resets_;
    r.status = UpdateStatus::RejectedNumerical;
    return r;
  }
  inject(dx);
  // Attitude reset: the error after injecting phi_hat is phi' = phi - phi_hat + 1/2 phi_hat x phi
  // (BCH), so P <- G P G^T with G = I + 1/2 [phi_hat x] on the attitude block (Sola 2017, eq. 287).
  const Mat3 G = Mat3::Identity() + 0.5 * skew(Vec3(dx.segment<3>(kAtt)));
  const Eigen::Matrix<double, 3, kN> rows = G * P_.block<3, kN>(kAtt, 0);
  P_.block<3, kN>(kAtt, 0) = rows;
  const Eigen::Matrix<double, kN, 3> cols = P_.block<kN, 3>(0, kAtt) * G.transpose();
  P_.block<kN, 3>(0, kAtt) = cols;
  if (observer_) {
    const Eigen::Matrix<double, M, M> S_inv = llt.solve(Eigen::Matrix<double, M, M>::Identity());
    const Eigen::Matrix<double, M, 1> S_inv_y = llt.solve(m.y);
    // A 1 x kN H is row-major in Eigen, the same bytes as column-major for one row.
    observer_->on_updated(current_, P_, Eigen::Map<const Eigen::MatrixXd>(m.H.data(), M, kN),
                          Eigen::Map<const Eigen::MatrixXd>(K.data(), kN, M),
                          Eigen::Map<const Eigen::MatrixXd>(S_inv.data(), M, M),
                          Eigen::Map<const Eigen::VectorXd>(S_inv_y.data(), M), G);
  }
  r.status = UpdateStatus::Accepted;
  return r;
}

template UpdateResult EskfCore::update<1>(const Linearized<1>&, double);
template UpdateResult EskfCore::update<2>(const Linearized<2>&, double);
template UpdateResult EskfCore::update<3>(const Linearized<3>&, double);

void EskfCore::inflate_position_covariance(const Vec3& var_ned_m2) {
  flush_covariance();
  projected_valid_ = false;
  P_.diagonal().segment<3>(kPos) += var_ned_m2.cwiseMax(0.0);
}

void EskfCore::correlate_position_with_gnss_bias() {
  if (!gnss_bias_estimated_) return;
  flush_covariance();
  projected_valid_ = false;
  for (int i = 0; i < 3; ++i) {
    const double var_b = P_(kGnssBias + i, kGnssBias + i);
    P_(kPos + i, kPos + i) += var_b;
    P_(kPos + i, kGnssBias + i) = P_(kGnssBias + i, kPos + i) = -var_b;
  }
  if (observer_) {  // e_p <- e_p - e_b (P_pb was 0: just aligned)
    StateMat J = StateMat::Identity();
    J.block<3, 3>(kPos, kGnssBias) = -Mat3::Identity();
    observer_->on_linear_map(current_, P_, J);
  }
}

void EskfCore::inflate_velocity_covariance(const Vec3& var_ned_m2ps2) {
  flush_covariance();
  projected_valid_ = false;
  P_.diagonal().segment<3>(kVel) += var_ned_m2ps2.cwiseMax(0.0);
}

double EskfCore::dvl_time_offset_sigma_s() const {
  return cfg_.dvl.estimate_time_offset ? std::sqrt(P_(kDvlTime, kDvlTime)) : 0.0;
}

void EskfCore::set_sound_speed_measured(bool measured, double e, double sigma) {
  if (!sound_speed_estimated()) return;
  flush_covariance();
  projected_valid_ = false;
  const double s = std::max(sigma, 1e-7);
  const double tau = cfg_.dvl.scale_drift_tau_s;
  const double stationary = measured ? s : cfg_.dvl.scale_drift_sigma;
  qc_(kDvlSoundSpeed) = tau > 0.0 ? 2.0 * stationary * stationary / tau : 0.0;
  current_.dvl_sound_speed_scale = e;
  P_.row(kDvlSoundSpeed).setZero();
  P_.col(kDvlSoundSpeed).setZero();
  P_(kDvlSoundSpeed, kDvlSoundSpeed) = s * s;
  if (observer_) {  // e restarts: its chain breaks, the rest carries over
    StateMat J = StateMat::Identity();
    J(kDvlSoundSpeed, kDvlSoundSpeed) = 0.0;
    observer_->on_linear_map(current_, P_, J);
  }
}

Mat3 EskfCore::projected_covariance(const Eigen::Matrix<double, 3, kN>& H) {
  flush_covariance();
  projected_PHt_.noalias() = P_.lazyProduct(H.transpose());
  projected_H_ = H;
  projected_valid_ = true;
  return H * projected_PHt_;
}

double EskfCore::dvl_sound_speed_sigma() const {
  return sound_speed_estimated() ? std::sqrt(P_(kDvlSoundSpeed, kDvlSoundSpeed)) : 0.0;
}

Vec3 EskfCore::dvl_bias_sigma_d_mps() const {
  return dvl_bias_estimated_ ? Vec3(P_.diagonal().segment<3>(kDvlBias).cwiseSqrt()) : Vec3::Zero();
}

void EskfCore::inject(const StateVec& dx) {
  const Earth& earth = Earth::wgs84();
  const Vec3 dr = dx.segment<3>(kPos), dv = dx.segment<3>(kVel);
  const Quat dq = quat_from_rotvec(dx.segment<3>(kAtt));
  // dr in metres becomes one geodetic increment, taken at the present and applied to every
  // stored state of the latency window too: those lie within metres of the present, where the
  // radii of curvature differ by < 1e-6 relative (10 m of height over 6.4e6 m) and cos L by
  // tan L * 5e-7 (3 m north; 3e-5 at 89 deg), i.e. < 30 um on a metre-sized correction, and the
  // window (~150 states) needs no trigonometry per state.
  const Geodetic& now = current_.nav.position;
  const Geodetic moved = earth.displace(now, dr);
  const double dlat_rad = moved.lat_rad - now.lat_rad, dh_m = moved.h_m - now.h_m;
  const double dlon_rad = wrap_pi(moved.lon_rad - now.lon_rad);
  HistoryCorrection c;
  c.dlat_rad = dlat_rad;
  c.dlon_rad = dlon_rad;
  c.dh_m = dh_m;
  c.dv_n_mps = dv;
  c.dq = dq;
  c.newest = current_.nav.t;  // the newest entry is the present before this correction
  c.apply(current_.nav);
  ins_.mutable_state() = current_.nav;
  current_.gyro_bias_radps += dx.segment<3>(kGyroBias);
  current_.accel_bias_mps2 += dx.segment<3>(kAccelBias);
  current_.dvl_misalignment_rad += dx.segment<3>(kDvlMis);
  current_.dvl_scale_factor += dx(kDvlScale);
  current_.gnss_bias_ned_m += dx.segment<3>(kGnssBias);
  current_.dvl_time_offset_s += dx(kDvlTime);
  current_.dvl_bias_d_mps += dx.segment<3>(kDvlBias);
  current_.dvl_lever_correction_b_m += dx.segment<3>(kDvlLever);
  current_.dvl_sound_speed_scale += dx(kDvlSoundSpeed);
  current_.water_current_n_mps.head<2>() += dx.segment<2>(kCurrent);
  // Keep the stored states of the latency window consistent with the corrected present.
  const std::size_t window = std::min<std::size_t>(
      history_.size, static_cast<std::size_t>(cfg_.max_latency_s / std::max(last_dt_s_, 1e-4)) + 2);
  c.end = history_.pushed;
  c.begin = c.end - window;
  // Beyond reach: older than max_latency_s plus the nearest-entry search's one interval (a
  // generous second more, for intervals that change).
  history_.add(c, cfg_.max_latency_s + std::max(last_dt_s_, 1.0), current_.nav.t);
}

void EskfCore::HistoryCorrection::apply(NavState& s) const {
  s.position.lat_rad += dlat_rad;
  s.position.lon_rad = wrap_pi(s.position.lon_rad + dlon_rad);
  s.position.h_m += dh_m;
  s.v_n_mps += dv_n_mps;
  s.q_n_b = (dq * s.q_n_b).normalized();
}

NavState EskfCore::HistoryRing::corrected(std::size_t i) const {
  NavState s = newest(i).nav;
  const std::uint64_t number = pushed - 1 - i;
  for (std::size_t k = 0; k < pending_count; ++k)
    if (number >= pending[k].begin && number < pending[k].end) pending[k].apply(s);
  return s;
}

void EskfCore::HistoryRing::add(const HistoryCorrection& c, double reach_s, Time now) {
  // Those whose entries no measurement can reach go (in order: the oldest cover the oldest).
  std::size_t gone = 0;
  while (gone < pending_count && seconds_between(pending[gone].newest, now) > reach_s) ++gone;
  if (gone == 0 && pending_count == kPending) {
    // Full: the oldest is applied to its entries now (before every later one, as reading would).
    const HistoryCorrection& old = pending[0];
    for (std::size_t i = 0; i < size; ++i) {
      const std::uint64_t number = pushed - 1 - i;
      if (number < old.begin) break;
      if (number < old.end) old.apply(newest(i).nav);
    }
    gone = 1;
  }
  if (gone > 0) {
    for (std::size_t k = gone; k < pending_count; ++k) pending[k - gone] = pending[k];
    pending_count -= gone;
  }
  if (c.end > c.begin) pending[pending_count++] = c;
}

void EskfCore::set_calibration(const DvlCalibration& cal) {
  projected_valid_ = false;
  current_.dvl_misalignment_rad = cal.misalignment_rad;
  current_.dvl_scale_factor = cal.scale_factor;
  P_.block<4, kN>(kDvlMis, 0).setZero();
  P_.block<kN, 4>(0, kDvlMis).setZero();
  P_.diagonal().segment<3>(kDvlMis) = cal.sigma_misalignment_rad.cwiseAbs2().cwiseMax(1e-14);
  P_(kDvlScale, kDvlScale) = std::max(cal.sigma_scale_factor * cal.sigma_scale_factor, 1e-14);
  if (observer_) {  // the calibration's error starts afresh
    StateMat J = StateMat::Identity();
    J.block<4, 4>(kDvlMis, kDvlMis).setZero();
    observer_->on_linear_map(current_, P_, J);
  }
}

DvlCalibration EskfCore::calibration() const {
  DvlCalibration c;
  c.misalignment_rad = current_.dvl_misalignment_rad;
  c.scale_factor = current_.dvl_scale_factor;
  c.sigma_misalignment_rad = P_.diagonal().segment<3>(kDvlMis).cwiseSqrt();
  c.sigma_scale_factor = std::sqrt(P_(kDvlScale, kDvlScale));
  return c;
}

void EskfCore::set_calibration_estimated(bool estimated) {
  mask_.segment<4>(kDvlMis).setConstant(estimated ? 1.0 : 0.0);
}

}  // namespace nav
