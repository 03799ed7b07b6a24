// SPDX-License-Identifier: Apache-2.0
#include "nav/alignment.hpp"

#include "nav/eskf.hpp"
#include "nav/imu_sample_check.hpp"

namespace nav {

Aligner::Aligner(const NavigatorConfig& cfg) : cfg_(cfg) {}

void Aligner::start(Time t, const Geodetic& approximate_position) {
  position_ = approximate_position;
  MotionAlignerOptions opt;
  opt.gnss_lever_b_m = cfg_.gnss.lever_b_m;
  moored_ = std::make_unique<InertialFrameAligner>(position_, cfg_.alignment, 60.0);
  motion_ = std::make_unique<MotionAligner>(position_, cfg_.alignment, cfg_.imu, opt);
  active_ = true;
  moving_ = false;
  have_gnss_position_ = false;
  last_imu_ = t;
  last_pseudo_ = t;
}

void Aligner::stop() { active_ = false; }

StepStatus Aligner::add_imu(const ImuSample& s) {
  if (!active_) return StepStatus::RejectedInvalid;
  if (check_imu_sample(s) != ImuSampleFault::None) return StepStatus::RejectedInvalid;
  if (s.t <= last_imu_ && moored_->samples() > 0) return StepStatus::RejectedTimeOrder;
  const bool ok_moored = moored_->add(s);
  const bool ok_motion = motion_->add(s);
  last_imu_ = s.t;
  return (ok_moored || ok_motion) ? StepStatus::Ok : StepStatus::RejectedInvalid;
}

void Aligner::add_gnss_position(const GnssPosition& m) {
  last_gnss_ = m;
  have_gnss_position_ = true;
  motion_->set_position(m.antenna);
}

void Aligner::add_gnss_velocity(const GnssVelocity& m) {
  last_gnss_velocity_ = m;
  motion_->add_gnss_velocity(m);
  const bool moving = m.v_n_mps.head<2>().norm() > cfg_.alignment.moving_speed_mps;
  if (moving && !moving_) moored_->reset();  // gyrocompassing assumes a fixed position
  moving_ = moving;
}

bool Aligner::coarse_ready() const {
  if (!active_) return false;
  if (moving_) return motion_->result().has_value();
  return moored_->complete() && moored_->C_n_b().has_value();
}

Aligner::Result Aligner::coarse_result() const {
  Result r;
  r.state.t = last_imu_;
  r.state.position = have_gnss_position_ ? last_gnss_.antenna : position_;
  r.sigma_position_ned_m = have_gnss_position_ ? Vec3(last_gnss_.sigma_ned_m)
                                               : Vec3::Constant(cfg_.alignment.moored_position_sigma_m);
  r.position_from_gnss = have_gnss_position_;
  // A floor on each attitude sigma keeps the filter from over-trusting a coarse solution whose
  // error budget leaves out wave residuals and unmodelled sensor errors.
  const Vec3 floor(0.02 * kDegToRad, 0.02 * kDegToRad, 0.1 * kDegToRad);
  if (moving_) {
    const auto m = motion_->result();
    r.state.q_n_b = Quat(m->C_n_b);
    r.state.v_n_mps = m->v_n_mps;
    r.sigma_velocity_ned_mps = last_gnss_velocity_.sigma_ned_mps.cwiseMax(0.05);
    r.sigma_attitude_rad = m->sigma_attitude_rad.cwiseMax(floor);
  } else {
    r.state.q_n_b = Quat(*moored_->C_n_b());
    r.state.v_n_mps.setZero();
    r.sigma_velocity_ned_mps = Vec3::Constant(cfg_.alignment.zero_velocity_sigma_mps);
    r.sigma_attitude_rad = moored_->sigma_attitude_rad(cfg_.imu).cwiseMax(floor);
  }
  r.state.q_n_b.normalize();
  return r;
}

bool Aligner::pseudo_measurement_due(Time t) {
  if (moving_ || seconds_between(last_pseudo_, t) < 1.0) return false;
  last_pseudo_ = t;
  return true;
}

bool Aligner::fine_done(const EskfCore& eskf) const {
  const Vec3 s = eskf.P().diagonal().segment<3>(sx::kAtt).cwiseSqrt();
  return s.z() < cfg_.alignment.fine_attitude_sigma_rad && s.x() < cfg_.alignment.level_sigma_rad &&
         s.y() < cfg_.alignment.level_sigma_rad;
}

}  // namespace nav
