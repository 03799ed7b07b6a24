// SPDX-License-Identifier: Apache-2.0
// A small, self-contained scenario for filter tests: a vehicle circling at constant speed and
// turn rate. Truth is defined as the strapdown mechanization of the perfect increments (the
// mechanization itself is validated in strapdown_test.cpp); sensors add seeded noise.
#pragma once
#include <random>

#include "nav/config.hpp"
#include "nav/measurement_models.hpp"
#include "nav/navigator.hpp"
#include "nav/strapdown.hpp"

namespace navtest {

using namespace nav;

struct SimpleScenario {
  double speed_mps = 1.5;
  double turn_rate_radps = 2.0 * M_PI / 300.0;  // one circle every 5 min
  double dt_s = 0.01;
  Geodetic start{45.0 * kDegToRad, 7.0 * kDegToRad, 0.0};
  double start_yaw_rad = 0.3;
  Vec3 gyro_bias_radps = Vec3(1, -1, 0.5) * 0.005 * kDegToRad / 3600.0;
  Vec3 accel_bias_mps2 = Vec3(30e-6, -20e-6, 40e-6) * 9.80665;
  Vec3 dvl_misalignment_rad = Vec3(0.5, -1.0, 2.0) * kDegToRad;
  double dvl_scale_factor = 0.02;
  Vec3 dvl_lever_b_m = Vec3(1.0, 0.2, 0.8);
  Vec3 gnss_lever_b_m = Vec3(-1.0, 0.0, -2.0);
  double gnss_sigma_m = 2.0;
};

/// Generates truth and noisy sensors step by step.
class SimpleGenerator {
 public:
  SimpleGenerator(const SimpleScenario& sc, const ImuNoise& noise, std::uint64_t seed)
      : sc_(sc), noise_(noise), rng_(seed) {
    NavState s;
    s.position = sc.start;
    s.q_n_b = Quat(dcm_from_euler(0, 0, sc.start_yaw_rad));
    s.v_n_mps = s.q_n_b * Vec3(sc.speed_mps, 0, 0);
    truth_.reset(s);
  }

  const NavState& truth() const { return truth_.state(); }
  Vec3 truth_rate_b() const { return rate_b_; }

  /// Advances truth by one interval and returns the noisy IMU sample for it.
  ImuSample step() {
    const Earth& e = Earth::wgs84();
    const NavState& s = truth_.state();
    const Mat3 C = s.q_n_b.toRotationMatrix();
    const Vec3 w_ie = e.omega_ie_n(s.position.lat_rad);
    const Vec3 w_en = e.omega_en_n(s.position.lat_rad, s.position.h_m, s.v_n_mps);
    const Vec3 w_nb(0, 0, sc_.turn_rate_radps);
    const Vec3 dvdt = (C * w_nb).cross(s.v_n_mps);
    const double dt = sc_.dt_s;
    Increments inc;
    inc.dt_s = dt;
    inc.dtheta_b_rad = (w_nb + C.transpose() * (w_ie + w_en)) * dt;
    inc.dvel_b_mps = C.transpose() * (dvdt + (2 * w_ie + w_en).cross(s.v_n_mps) - e.gravity_n(s.position.lat_rad, s.position.h_m)) * dt;
    t_ = Time{t_.ns + static_cast<std::int64_t>(dt * 1e9 + 0.5)};
    truth_.step(t_, inc);
    rate_b_ = inc.dtheta_b_rad / dt;
    ImuSample out;
    out.t = t_;
    out.dt_s = dt;
    out.dtheta_b_rad = inc.dtheta_b_rad + sc_.gyro_bias_radps * dt + gauss3(noise_.gyro_arw_rad_per_sqrt_s * std::sqrt(dt));
    out.dvel_b_mps = inc.dvel_b_mps + sc_.accel_bias_mps2 * dt + gauss3(noise_.accel_vrw_mps_per_sqrt_s * std::sqrt(dt));
    return out;
  }

  GnssPosition gnss() {
    GnssPosition g;
    g.t_valid = t_;
    const Vec3 lever_n = truth_.state().q_n_b * sc_.gnss_lever_b_m;
    g.antenna = Earth::wgs84().displace(truth_.state().position, lever_n + gauss3(sc_.gnss_sigma_m));
    g.sigma_ned_m = Vec3::Constant(sc_.gnss_sigma_m);
    return g;
  }

  DvlVelocity dvl(const DvlSpec& spec) {
    const NavState& s = truth_.state();
    const Earth& e = Earth::wgs84();
    const Vec3 w_in = e.omega_ie_n(s.position.lat_rad) + e.omega_en_n(s.position.lat_rad, s.position.h_m, s.v_n_mps);
    const Vec3 w_nb = rate_b_ - s.q_n_b.conjugate() * w_in;
    const Mat3 C_d_b = dvl_to_body(sc_.dvl_misalignment_rad).transpose();
    const Vec3 v_d = C_d_b * (s.q_n_b.conjugate() * s.v_n_mps + w_nb.cross(sc_.dvl_lever_b_m)) / (1 + sc_.dvl_scale_factor);
    const double sigma = spec.sigma_fraction_of_speed * v_d.norm() + spec.sigma_floor_mps;
    DvlVelocity d;
    d.t_valid = t_;
    d.v_d_mps = v_d + gauss3(sigma);
    return d;
  }

  Vec3 gauss3(double sigma) { return Vec3(n_(rng_), n_(rng_), n_(rng_)) * sigma; }

 private:
  SimpleScenario sc_;
  ImuNoise noise_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> n_{0.0, 1.0};
  Strapdown truth_;
  Time t_{0};
  Vec3 rate_b_ = Vec3::Zero();
};

inline NavigatorConfig simple_config(const SimpleScenario& sc) {
  NavigatorConfig cfg;
  cfg.dvl.lever_b_m = sc.dvl_lever_b_m;
  cfg.gnss.lever_b_m = sc.gnss_lever_b_m;
  // No Gauss-Markov drift in the generator's biases: model them as (nearly) constant.
  cfg.imu.gyro_bias_tau_s = 0.0;
  cfg.imu.accel_bias_tau_s = 0.0;
  cfg.imu.gyro_bias_instability_radps = 0.0;
  cfg.imu.accel_bias_instability_mps2 = 0.0;
  // The generator's DVL is exact apart from white noise: no latency, bias, sound-speed drift,
  // jitter or ping averaging, and the lever arm it uses is the configured one. The filter is
  // told so (the core's defaults are a real DVL's).
  cfg.dvl.estimate_time_offset = false;
  cfg.dvl.bias_sigma_mps = 0.0;
  cfg.dvl.scale_drift_sigma = 0.0;
  cfg.dvl.time_offset_jitter_s = 0.0;
  cfg.dvl.ping_duration_s = 0.0;
  cfg.dvl.lever_arm_sigma_m = 0.0;
  return cfg;
}

/// Initial state = truth perturbed by draws from the initial sigmas (so NEES starts consistent).
inline InitialState perturbed_start(const NavState& truth, SimpleGenerator& gen) {
  InitialState init;
  init.t = truth.t;
  const Vec3 dr = gen.gauss3(1.0).cwiseProduct(init.sigma_position_ned_m);
  init.position = Earth::wgs84().displace(truth.position, -dr);
  init.velocity_n_mps = truth.v_n_mps - gen.gauss3(1.0).cwiseProduct(init.sigma_velocity_ned_mps);
  const Vec3 phi = gen.gauss3(1.0).cwiseProduct(init.sigma_attitude_rad);
  const Mat3 C_est = quat_from_rotvec(-phi).toRotationMatrix() * truth.q_n_b.toRotationMatrix();
  init.rpy_rad = euler_from_dcm(C_est);
  return init;
}

/// Error state (true - estimate) of the navigation part: position, velocity, attitude.
inline Eigen::Matrix<double, 9, 1> nav_error(const NavState& truth, const Nominal& est) {
  Eigen::Matrix<double, 9, 1> e;
  const Radii r = Earth::wgs84().radii(est.nav.position.lat_rad);
  e(0) = (truth.position.lat_rad - est.nav.position.lat_rad) * (r.meridian_m + est.nav.position.h_m);
  e(1) = wrap_pi(truth.position.lon_rad - est.nav.position.lon_rad) * (r.prime_vertical_m + est.nav.position.h_m) *
         std::cos(est.nav.position.lat_rad);
  e(2) = -(truth.position.h_m - est.nav.position.h_m);
  e.segment<3>(3) = truth.v_n_mps - est.nav.v_n_mps;
  e.segment<3>(6) = rotvec_from_quat(truth.q_n_b * est.nav.q_n_b.conjugate());
  return e;
}

}  // namespace navtest
