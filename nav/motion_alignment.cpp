// SPDX-License-Identifier: Apache-2.0
#include "nav/motion_alignment.hpp"

#include <algorithm>
#include <cmath>

#include "nav/imu_sample_check.hpp"

namespace nav {

MotionAligner::MotionAligner(const Geodetic& approximate_position, const AlignmentConfig& config,
                             const ImuNoise& imu, const MotionAlignerOptions& options)
    : position_(approximate_position), config_(config), imu_(imu), opt_(options) {}

void MotionAligner::reset() {
  const std::uint64_t rej = rejected_, rst = restarts_;
  *this = MotionAligner(position_, config_, imu_, opt_);
  rejected_ = rej;
  restarts_ = rst;
}

bool MotionAligner::add(const ImuSample& s) {
  if (check_imu_sample(s) != ImuSampleFault::None || (started_ && s.t <= cur_.t)) {
    ++rejected_;
    return false;
  }
  if (started_ && std::abs(seconds_between(cur_.t, s.t) - s.dt_s) > 0.5 * s.dt_s) {
    const std::uint64_t rst = restarts_ + 1;  // gap: the rotation of the lost interval is unknown
    reset();
    restarts_ = rst;
  }
  if (!started_) {
    started_ = true;
    t_a0_ = Time{s.t.ns - static_cast<std::int64_t>(std::llround(s.dt_s * 1e9))};
    cur_ = Snapshot{};
    cur_.t = t_a0_;
  }
  const CorrectedIncrement c = corrector_.next(s.dtheta_b_rad, s.dvel_b_mps);
  const Vec3 dV = cur_.q_a_b * c.dvel_b_mps;
  const double t_mid = seconds_between(t_a0_, s.t) - 0.5 * s.dt_s;
  cur_.w_a += t_mid * dV;
  cur_.v_a += dV;
  cur_.q_a_b = (cur_.q_a_b * quat_from_rotvec(c.rotation_b_rad)).normalized();
  cur_.rate_b = s.dtheta_b_rad / s.dt_s;
  cur_.t = s.t;
  ring_[ring_head_] = cur_;
  ring_head_ = (ring_head_ + 1) % kRing;
  if (ring_size_ < kRing) ++ring_size_;
  return true;
}

const MotionAligner::Snapshot* MotionAligner::find(Time t) const {
  const Snapshot* best = nullptr;
  double best_dt = 1e300;
  for (std::size_t i = 0; i < ring_size_; ++i) {
    const Snapshot& s = ring_[(ring_head_ + kRing - 1 - i) % kRing];
    const double d = std::abs(seconds_between(s.t, t));
    if (d < best_dt) {
      best_dt = d;
      best = &s;
    } else if (s.t < t) {
      break;  // going further back only gets worse
    }
  }
  // accept the nearest sample only if t lies within about one IMU interval of it
  if (best == nullptr || ring_size_ < 2) return nullptr;
  const Snapshot& newest = ring_[(ring_head_ + kRing - 1) % kRing];
  const Snapshot& before = ring_[(ring_head_ + kRing - 2) % kRing];
  const double dt = seconds_between(before.t, newest.t);
  return best_dt <= 0.75 * dt ? best : nullptr;
}

void MotionAligner::open_window(const Snapshot& s, const Vec3& v_ant, double sigma) {
  open_ = true;
  start_ = end_ = s;
  v_start_ = v_end_ = v_prev_ = v_ant;
  t_prev_gnss_ = s.t;
  vertical_ = true;
  const double speed = v_ant.head<2>().norm();
  sum_x_a_ = speed * (s.q_a_b * Vec3::UnitX());
  sum_v_n_ = Vec3(v_ant.x(), v_ant.y(), 0.0);
  sum_tv_n_ = Vec3::Zero();
  sum_u_n_ = sum_v_n_ / speed;
  int_v_n_ = Vec3::Zero();
  sum_speed_ = speed;
  max_sigma_ = sigma;
  epochs_ = 1;
}

bool MotionAligner::add_gnss_velocity(const GnssVelocity& v) {
  return add_gnss_velocity(v.t_valid, v.v_n_mps, std::max(v.sigma_ned_mps.x(), v.sigma_ned_mps.y()),
                           v.has_vertical);
}

bool MotionAligner::add_gnss_velocity(Time t_valid, const Vec3& v_in, double sigma_h_mps,
                                      bool has_vertical) {
  if (!v_in.allFinite() || !std::isfinite(sigma_h_mps)) {
    ++rejected_;
    return false;
  }
  const Snapshot* snap = find(t_valid);
  if (snap == nullptr) {
    ++rejected_;
    return false;
  }
  Vec3 v = v_in;
  if (!has_vertical) v.z() = 0.0;
  const double sigma = sigma_h_mps > 0.0 ? sigma_h_mps : opt_.default_velocity_sigma_mps;
  const double speed = v.head<2>().norm();
  if (speed < config_.moving_speed_mps) {
    if (open_) ++restarts_;
    open_ = false;  // not under way: the course is meaningless
    return true;
  }
  const Vec3 s_n(v.x() / speed, v.y() / speed, 0.0);
  if (open_ && std::acos(std::clamp(sum_u_n_.normalized().dot(s_n), -1.0, 1.0)) >
                   opt_.max_course_spread_rad) {
    ++restarts_;
    open_ = false;
  }
  if (!open_) {
    open_window(*snap, v, sigma);
    vertical_ = has_vertical;
    return true;
  }
  const double dt = seconds_between(t_prev_gnss_, snap->t);
  if (!(dt > 0.0)) {
    ++rejected_;  // not after the previous epoch
    return false;
  }
  int_v_n_ += 0.5 * (v_prev_ + v) * dt;
  sum_x_a_ += speed * (snap->q_a_b * Vec3::UnitX());
  sum_v_n_ += speed * s_n;
  sum_tv_n_ += seconds_between(start_.t, snap->t) * speed * s_n;
  sum_u_n_ += s_n;
  sum_speed_ += speed;
  max_sigma_ = std::max(max_sigma_, sigma);
  ++epochs_;
  end_ = *snap;
  v_end_ = v_prev_ = v;
  t_prev_gnss_ = snap->t;
  vertical_ = vertical_ && has_vertical;
  return true;
}

double MotionAligner::window_elapsed_s() const {
  return open_ ? seconds_between(start_.t, end_.t) : 0.0;
}

// TRIAD: the primary pair (b1 -> n1) is matched exactly, the secondary only fixes the rotation
// about it (Shuster & Oh 1981, JGCD 4(1)).
std::optional<Mat3> MotionAligner::solve(const Vec3& b1, const Vec3& n1, const Vec3& b2,
                                         const Vec3& n2) const {
  const Vec3 cb = b1.cross(b2), cn = n1.cross(n2);
  if (!(cb.norm() > 1e-6 * b1.norm() * b2.norm()) || !(cn.norm() > 1e-6 * n1.norm() * n2.norm()))
    return std::nullopt;
  Mat3 Mb, Mn;
  Mb.col(0) = b1.normalized();
  Mb.col(1) = cb.normalized();
  Mb.col(2) = Mb.col(0).cross(Mb.col(1));
  Mn.col(0) = n1.normalized();
  Mn.col(1) = cn.normalized();
  Mn.col(2) = Mn.col(0).cross(Mn.col(1));
  const Mat3 C = Mn * Mb.transpose();
  if (!C.allFinite()) return std::nullopt;
  return C;
}

std::optional<MotionAligner::Result> MotionAligner::result() const {
  if (!open_ || epochs_ < 2) return std::nullopt;
  const double T = seconds_between(start_.t, end_.t);
  if (T < opt_.window_s) return std::nullopt;

  const Earth& earth = Earth::wgs84();
  const double lat = position_.lat_rad, h = position_.h_m;
  const Vec3 g_n = earth.gravity_n(lat, h);
  const Vec3 w_ie = earth.omega_ie_n(lat);
  const Vec3 w_en = earth.omega_en_n(lat, h, int_v_n_ / T);
  const Vec3 w_in = w_ie + w_en;

  // window quantities in the start body frame bs
  const Mat3 C_bs_a = start_.q_a_b.conjugate().toRotationMatrix();
  const double ts_a = seconds_between(t_a0_, start_.t);
  const Vec3 dV_a = end_.v_a - start_.v_a;
  const Vec3 f_bs = C_bs_a * dV_a;                                           // int C_bs_b f
  const Vec3 w_bs = C_bs_a * ((end_.w_a - start_.w_a) - ts_a * dV_a);        // int (t-ts) C_bs_b f
  const Vec3 x_bs = C_bs_a * sum_x_a_;
  const Vec3 s_n = sum_v_n_ + w_in.cross(sum_tv_n_);  // velocities mapped into n(ts)
  const Mat3 C_bs_be = C_bs_a * end_.q_a_b.toRotationMatrix();

  // right-hand side: int C_n_b f dt = dv - int g dt + int (2 w_ie + w_en) x v dt
  // (the NED velocity equation, Groves 2013 ch. 5)
  const Vec3 u0 = (v_end_ - v_start_) - g_n * T + (2.0 * w_ie + w_en).cross(int_v_n_);
  const auto C0 = solve(f_bs, u0, x_bs, s_n);
  if (!C0) return std::nullopt;

  // second pass with the first attitude: antenna lever arm (v_imu = v_ant - C_n_b (w_nb x l))
  // and the rotation of n during the window (first order: C_n(t)_n(ts) = I - [w_in (t - ts) x]).
  const Mat3 C_n_be = (Mat3::Identity() - skew(w_in * T)) * (*C0) * C_bs_be;
  const Vec3 w_nb_s = start_.rate_b - C0->transpose() * w_in;
  const Vec3 w_nb_e = end_.rate_b - C_n_be.transpose() * w_in;
  const Vec3& l = opt_.gnss_lever_b_m;
  const Vec3 dv_lever = -(C_n_be * w_nb_e.cross(l) - (*C0) * w_nb_s.cross(l));
  const Vec3 u1 = u0 + dv_lever + w_in.cross((*C0) * w_bs);
  const auto C1 = solve(f_bs, u1, x_bs, s_n);
  if (!C1) return std::nullopt;

  // attitude at the latest IMU sample
  const double tl = seconds_between(start_.t, cur_.t);
  const double wn = w_in.norm();
  const Mat3 C_nl_ns = wn > 0.0 ? Mat3(Eigen::AngleAxisd(-wn * tl, w_in / wn).toRotationMatrix())
                                : Mat3::Identity();
  Result r;
  r.t = cur_.t;
  r.C_n_b = C_nl_ns * (*C1) * C_bs_a * cur_.q_a_b.toRotationMatrix();
  r.v_n_mps = v_end_;
  r.window_s = T;
  if (!r.C_n_b.allFinite()) return std::nullopt;

  r.sigma_attitude_rad = sigma_attitude_rad(T, g_n, w_in, w_nb_s, w_nb_e);
  return r;
}

// 1-sigma. Heading: the course-to-heading allowance (sideslip, leeway, current), the course
// noise sigma_v / speed (no sqrt(N) credit: GNSS velocity errors are correlated over seconds),
// the residual of averaging the wave-induced course swing, and the gyro drift over the window
// (ARW sqrt(T) + bias T). Level (each axis): accelerometer bias b/g; the GNSS velocity error
// at both ends sqrt(2) sigma_v / (g T); VRW N_a sqrt(T) / (g T); gyro drift; and second-order
// terms of the heading error sigma_psi: through a horizontal velocity change |dv_h| / (g T),
// through the Earth-rate correction |w_in| T / 2 and through the lever-arm correction
// |w x l| / (g T) at each end.
Vec3 MotionAligner::sigma_attitude_rad(double T, const Vec3& g_n, const Vec3& w_in, const Vec3& w_nb_s,
                                       const Vec3& w_nb_e) const {
  const double gmag = g_n.norm();
  const double wn = w_in.norm();
  const double speed = sum_speed_ / epochs_;
  const double eps = std::hypot(imu_.gyro_bias_initial_sigma_radps, imu_.gyro_bias_instability_radps);
  const double ba = std::hypot(imu_.accel_bias_initial_sigma_mps2, imu_.accel_bias_instability_mps2);
  const double gyro = imu_.gyro_arw_rad_per_sqrt_s * std::sqrt(T) + eps * T;
  const double sig_course = max_sigma_ / speed;
  // Wave orbital velocity swings the course by several degrees at the wave period; the window
  // average keeps a residual of at most amplitude * P / (pi T) for a sinusoid, i.e. about
  // scatter_rms * P / (pi T) (rms over phases). The scatter comes from the data: the mean
  // resultant length Rbar of the course unit vectors gives the circular variance 2 (1 - Rbar).
  const double rbar = std::min(1.0, sum_u_n_.norm() / epochs_);
  const double scatter = std::sqrt(2.0 * (1.0 - rbar));
  const double sig_avg = scatter * opt_.wave_period_s / (M_PI * T);
  const double sig_h = std::sqrt(opt_.course_to_heading_sigma_rad * opt_.course_to_heading_sigma_rad +
                                 sig_course * sig_course + sig_avg * sig_avg + gyro * gyro);
  const double dvh = (v_end_ - v_start_).head<2>().norm();
  const Vec3& l = opt_.gnss_lever_b_m;
  const double lever = (w_nb_s.cross(l).norm() + w_nb_e.cross(l).norm()) / (gmag * T);
  const double terms[] = {ba / gmag,
                          std::sqrt(2.0) * max_sigma_ / (gmag * T),
                          imu_.accel_vrw_mps_per_sqrt_s / (gmag * std::sqrt(T)),
                          gyro,
                          sig_h * dvh / (gmag * T),
                          sig_h * wn * T / 2.0,
                          sig_h * lever};
  double level2 = 0.0;
  for (double x : terms) level2 += x * x;
  const double level = std::sqrt(level2);
  return Vec3(level, level, sig_h);
}

}  // namespace nav
