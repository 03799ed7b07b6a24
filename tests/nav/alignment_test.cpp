// SPDX-License-Identifier: Apache-2.0
// Alignment tests with an exact-truth generator written here (no simulator dependency).
//
// Truth: a body whose position relative to an Earth-fixed NED tangent frame at the mooring is
// r_n(t) = v0 t + sinusoidal surge/sway/heave, with ZYX Euler angles = constant + sinusoids.
//   w_ib_b = w_nb_b + C_b_n w_ie_n                      (ZYX Euler-rate kinematics, Groves 2013 ch. 2)
//   f_b    = C_b_n (r'' + 2 w_ie_n x r' - g_n(L, h - r_D))  (Earth-fixed tangent frame: Coriolis, normal gravity)
// exact apart from the tangent-plane approximation (NED at the displaced point differs from the
// mooring's by |r| / R_earth: 5e-8 rad for 0.3 m, 3e-5 rad after 200 m under way).
// Increments are integrated over each 10 ms interval by 4-point Gauss-Legendre quadrature
// (error ~ dt^9 f^(8): far below double precision for wave periods of seconds).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "nav/config.hpp"
#include "nav/earth.hpp"
#include "nav/inertial_alignment.hpp"
#include "nav/measurements.hpp"
#include "nav/motion_alignment.hpp"
#include "nav/rotation.hpp"

namespace nav {
namespace {

constexpr double kDt = 0.01;

struct Sinus {
  double amp = 0.0, period_s = 1.0, phase_rad = 0.0;
  double w() const { return 2.0 * M_PI / period_s; }
  double x(double t) const { return amp * std::sin(w() * t + phase_rad); }
  double d1(double t) const { return amp * w() * std::cos(w() * t + phase_rad); }
  double d2(double t) const { return -amp * w() * w() * std::sin(w() * t + phase_rad); }
};

struct Motion {
  double lat_rad = 45.0 * kDegToRad;
  double h_m = 0.0;
  double yaw0_rad = 123.0 * kDegToRad;
  Vec3 v0_n_mps = Vec3::Zero();  // constant velocity (in-motion runs)
  Sinus roll, pitch, yaw;        // rad
  Sinus north, east, down;       // m (surge/sway/heave in NED)
};

Motion moored_waves(double lat_deg, double yaw_deg) {
  Motion m;
  m.lat_rad = lat_deg * kDegToRad;
  m.yaw0_rad = yaw_deg * kDegToRad;
  m.roll = {4.0 * kDegToRad, 7.0, 0.3};
  m.pitch = {2.0 * kDegToRad, 9.0, 1.1};
  m.yaw = {0.7 * kDegToRad, 13.0, 2.0};
  m.north = {0.25, 8.0, 0.5};
  m.east = {0.35, 6.5, 2.5};
  m.down = {0.5, 8.0, 0.0};
  return m;
}

struct Truth {
  Mat3 C_n_b;
  Vec3 w_ib_b;
  Vec3 f_b;
  Vec3 v_n;
  Vec3 w_nb_b;
};

Truth truth(const Motion& m, double t) {
  const Earth& e = Earth::wgs84();
  const double r = m.roll.x(t), p = m.pitch.x(t), y = m.yaw0_rad + m.yaw.x(t);
  const double rd = m.roll.d1(t), pd = m.pitch.d1(t), yd = m.yaw.d1(t);
  Truth out;
  out.C_n_b = dcm_from_euler(r, p, y);
  const Vec3 w_nb_b(rd - std::sin(p) * yd, std::cos(r) * pd + std::sin(r) * std::cos(p) * yd,
                    -std::sin(r) * pd + std::cos(r) * std::cos(p) * yd);
  const Vec3 w_ie_n = e.omega_ie_n(m.lat_rad);
  out.w_ib_b = w_nb_b + out.C_n_b.transpose() * w_ie_n;
  const Vec3 pos(m.north.x(t), m.east.x(t), m.down.x(t));
  const Vec3 vel = m.v0_n_mps + Vec3(m.north.d1(t), m.east.d1(t), m.down.d1(t));
  const Vec3 acc(m.north.d2(t), m.east.d2(t), m.down.d2(t));
  const Vec3 g = e.gravity_n(m.lat_rad, m.h_m - (pos.z() + m.v0_n_mps.z() * t));
  out.f_b = out.C_n_b.transpose() * (acc + 2.0 * w_ie_n.cross(vel) - g);
  out.v_n = vel;
  out.w_nb_b = w_nb_b;
  return out;
}

/// Exact increments over (t - dt, t] by 4-point Gauss-Legendre quadrature.
ImuSample exact_sample(const Motion& m, double t, double dt) {
  static constexpr double kX[4] = {-0.8611363115940526, -0.3399810435848563, 0.3399810435848563,
                                   0.8611363115940526};
  static constexpr double kW[4] = {0.3478548451374538, 0.6521451548625461, 0.6521451548625461,
                                   0.3478548451374538};
  ImuSample s;
  s.t = Time::from_s(t);
  s.dt_s = dt;
  const double mid = t - 0.5 * dt;
  for (int i = 0; i < 4; ++i) {
    const Truth tr = truth(m, mid + 0.5 * dt * kX[i]);
    s.dtheta_b_rad += 0.5 * dt * kW[i] * tr.w_ib_b;
    s.dvel_b_mps += 0.5 * dt * kW[i] * tr.f_b;
  }
  return s;
}

/// FOG-100-like errors: constant biases (fixed seed, +-magnitude per axis), white ARW/VRW.
struct SensorErrors {
  Vec3 gyro_bias_radps = Vec3::Zero();
  Vec3 accel_bias_mps2 = Vec3::Zero();
  double arw = 0.0, vrw = 0.0;
  std::mt19937_64 rng{1};

  static SensorErrors none() { return SensorErrors{}; }
  static SensorErrors fog100(std::uint64_t seed) {
    SensorErrors e;
    e.rng.seed(seed);
    std::bernoulli_distribution coin(0.5);
    const ImuNoise n = ImuNoise::fog100();
    for (int i = 0; i < 3; ++i) {
      e.gyro_bias_radps(i) = (coin(e.rng) ? 1.0 : -1.0) * n.gyro_bias_instability_radps;  // 0.005 deg/h
      e.accel_bias_mps2(i) = (coin(e.rng) ? 1.0 : -1.0) * n.accel_bias_initial_sigma_mps2;  // 50 ug
    }
    e.arw = n.gyro_arw_rad_per_sqrt_s;
    e.vrw = n.accel_vrw_mps_per_sqrt_s;
    return e;
  }
  /// The spec that describes exactly these errors (for the sigma the aligner predicts).
  static ImuNoise spec_of_fog100_test() {
    ImuNoise n = ImuNoise::fog100();
    n.gyro_bias_initial_sigma_radps = n.gyro_bias_instability_radps;  // |bias| per axis
    n.gyro_bias_instability_radps = 0.0;
    n.gyro_rrw_radps_per_sqrt_s = 0.0;
    n.accel_bias_instability_mps2 = 0.0;  // initial sigma 50 ug = |bias| per axis
    return n;
  }
  void apply(ImuSample& s) {
    std::normal_distribution<double> nd(0.0, 1.0);
    const double sd = std::sqrt(s.dt_s);
    for (int i = 0; i < 3; ++i) {
      s.dtheta_b_rad(i) += gyro_bias_radps(i) * s.dt_s + arw * sd * nd(rng);
      s.dvel_b_mps(i) += accel_bias_mps2(i) * s.dt_s + vrw * sd * nd(rng);
    }
  }
};

/// Small rotation d (n frame) with C_est = exp([d x]) C_true: (north tilt, east tilt, heading).
Vec3 attitude_error(const Mat3& C_est, const Mat3& C_true) {
  return rotvec_from_quat(Quat(Mat3(C_est * C_true.transpose())));
}

struct MooredRun {
  Vec3 err_300 = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  Vec3 err_600 = err_300;
  Vec3 sig_300 = Vec3::Zero(), sig_600 = Vec3::Zero();
  Vec3 bias_n_300 = Vec3::Zero();  // accel bias in NED at 300 s (for the levelling check)
};

MooredRun run_moored(const Motion& m, SensorErrors err, const ImuNoise& spec, double t_end = 600.0) {
  InertialFrameAligner al(Geodetic{m.lat_rad, 0.3, m.h_m});
  MooredRun out;
  const int n = static_cast<int>(std::lround(t_end / kDt));
  for (int k = 1; k <= n; ++k) {
    const double t = 1000.0 + k * kDt;  // arbitrary time origin
    ImuSample s = exact_sample(m, t - 1000.0, kDt);
    s.t = Time::from_s(t);
    err.apply(s);
    EXPECT_TRUE(al.add(s));
    if (k == 30000 || k == 60000) {
      const Truth tr = truth(m, t - 1000.0);
      const auto C = al.C_n_b();
      EXPECT_TRUE(C.has_value());
      if (!C) continue;
      const Vec3 e = attitude_error(*C, tr.C_n_b);
      if (k == 30000) {
        out.err_300 = e;
        out.sig_300 = al.sigma_attitude_rad(spec);
        out.bias_n_300 = tr.C_n_b * err.accel_bias_mps2;
      } else {
        out.err_600 = e;
        out.sig_600 = al.sigma_attitude_rad(spec);
      }
    }
  }
  return out;
}

void print(const char* what, const Vec3& e, const Vec3& s) {
  std::printf("%-28s err N %.5f E %.5f D %.5f deg | sigma N %.5f E %.5f D %.5f deg\n", what,
              e.x() * kRadToDeg, e.y() * kRadToDeg, e.z() * kRadToDeg, s.x() * kRadToDeg,
              s.y() * kRadToDeg, s.z() * kRadToDeg);
}


double horizontal_earth_rate(double lat_rad) {
  return Earth::wgs84().omega_ie_radps() * std::abs(std::cos(lat_rad));
}
double gravity(double lat_rad) { return Earth::wgs84().gravity_n(lat_rad, 0.0).norm(); }

/// Worst-case heading leak of a north displacement A sin(w t + phase) with the tapered fit
/// (derived in inertial_alignment.cpp): 3e4 A / (w^2 g W T^5), valid for w T >= 15.
double wave_heading_bound(const Motion& m, double T) {
  const double a = m.north.amp + m.east.amp;  // either can project on north
  const double w = std::min(m.north.w(), m.east.w());
  return 3e4 * a / (w * w * gravity(m.lat_rad) * horizontal_earth_rate(m.lat_rad) * std::pow(T, 5));
}

ImuNoise random_only(ImuNoise n) {
  n.gyro_bias_initial_sigma_radps = n.gyro_bias_instability_radps = n.gyro_rrw_radps_per_sqrt_s = 0.0;
  n.accel_bias_initial_sigma_mps2 = n.accel_bias_instability_mps2 = 0.0;
  return n;
}

// ---------------------------------------------------------------------------------------------
// Perfect sensors, no motion: only numerics remain (trapezoid second integral, quaternion
// rounding, the running sums in double). Bound 1e-8 rad, i.e. 1000x below anything physical.
TEST(InertialFrameAligner, PerfectSensorsStaticIsNumericallyExact) {
  Motion m;  // 45 N, yaw 123 deg, no motion
  const MooredRun r = run_moored(m, SensorErrors::none(), SensorErrors::spec_of_fog100_test());
  std::printf("static perfect: 300 s %.2e %.2e %.2e rad, 600 s %.2e %.2e %.2e rad\n", r.err_300.x(),
              r.err_300.y(), r.err_300.z(), r.err_600.x(), r.err_600.y(), r.err_600.z());
  EXPECT_LT(r.err_300.cwiseAbs().maxCoeff(), 1e-8);
  EXPECT_LT(r.err_600.cwiseAbs().maxCoeff(), 1e-8);
}

// Perfect sensors with waves (roll 4 deg / 7 s, pitch 2 deg / 9 s, yaw 0.7 deg / 13 s, heave
// 0.5 m, surge 0.25 m, sway 0.35 m). What is left is the wave leak of the fit, which is physics
// of the estimator, not numerics: bounded by 3e4 A / (w^2 g W T^5) (see inertial_alignment.cpp),
// plus 1e-6 rad of numerics (two-sample coning/sculling residual of the wave motion, tangent
// plane of the truth |r|/R ~ 1e-7). Tilt: 2e-6 rad.
TEST(InertialFrameAligner, PerfectSensorsMooredWavesOnlyTheBoundedWaveLeak) {
  const Motion m = moored_waves(45.0, 123.0);
  const MooredRun r = run_moored(m, SensorErrors::none(), SensorErrors::spec_of_fog100_test());
  const double b300 = wave_heading_bound(m, 300.0) + 1e-6, b600 = wave_heading_bound(m, 600.0) + 1e-6;
  std::printf("waves perfect: heading 300 s %.2e (bound %.2e), 600 s %.2e (bound %.2e) rad; tilt %.1e %.1e\n",
              r.err_300.z(), b300, r.err_600.z(), b600, r.err_600.x(), r.err_600.y());
  EXPECT_LT(std::abs(r.err_300.z()), b300);
  EXPECT_LT(std::abs(r.err_600.z()), b600);
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(std::abs(r.err_300(i)), 2e-6) << i;
    EXPECT_LT(std::abs(r.err_600(i)), 2e-6) << i;
  }
}

// Heavier weather at the mooring: roll 10 deg / 8 s, pitch 5 deg / 10 s, yaw 3 deg / 15 s,
// heave 2 m / 9 s, surge 1 m / 12 s, sway 1 m / 10 s, FOG-100 errors. The heading must stay inside
// 3 sigma of the sensor bound plus the wave-leak bound (comparable to the sensor bound at 300 s,
// negligible at 600 s), the tilt inside 3 sigma plus 1e-5 rad (larger two-sample coning/sculling
// residual of the 10 deg roll).
TEST(InertialFrameAligner, HeavyWeatherAtTheMooring) {
  Motion m = moored_waves(45.0, 123.0);
  m.roll = {10.0 * kDegToRad, 8.0, 0.2};
  m.pitch = {5.0 * kDegToRad, 10.0, 1.0};
  m.yaw = {3.0 * kDegToRad, 15.0, 2.2};
  m.down = {2.0, 9.0, 0.4};
  m.north = {1.0, 12.0, 0.9};
  m.east = {1.0, 10.0, 2.9};
  const MooredRun p = run_moored(m, SensorErrors::none(), SensorErrors::spec_of_fog100_test());
  std::printf("heavy weather perfect: heading %.2e (leak bound %.2e) / %.2e (%.2e) rad, tilt %.1e %.1e\n",
              p.err_300.z(), wave_heading_bound(m, 300.0), p.err_600.z(), wave_heading_bound(m, 600.0),
              p.err_600.x(), p.err_600.y());
  EXPECT_LT(std::abs(p.err_300.z()), wave_heading_bound(m, 300.0) + 1e-6);
  EXPECT_LT(std::abs(p.err_600.z()), wave_heading_bound(m, 600.0) + 1e-6);
  const MooredRun r = run_moored(m, SensorErrors::fog100(13), SensorErrors::spec_of_fog100_test());
  print("heavy weather 300 s", r.err_300, r.sig_300);
  print("heavy weather 600 s", r.err_600, r.sig_600);
  EXPECT_LT(std::abs(r.err_300.z()), 3.0 * r.sig_300.z() + wave_heading_bound(m, 300.0));
  EXPECT_LT(std::abs(r.err_600.z()), 3.0 * r.sig_600.z() + wave_heading_bound(m, 600.0));
  for (int i = 0; i < 2; ++i) {
    EXPECT_LT(std::abs(r.err_300(i)), 3.0 * r.sig_300(i) + 1e-5) << i;
    EXPECT_LT(std::abs(r.err_600(i)), 3.0 * r.sig_600(i) + 1e-5) << i;
  }
}

// FOG-100 at a mooring, 45 N, heading 123 deg, with the waves above: gyro bias 0.005 deg/h and
// accelerometer bias 50 ug per axis (signs from the seed), ARW 0.003 deg/sqrt(h), VRW
// 0.02 m/s/sqrt(h). The errors must lie within 3 sigma of the bound derived in
// inertial_alignment.cpp, which here is (heading) sqrt((eps/W)^2 + (1.35 ARW/(W sqrt T))^2 +
// (5.94 VRW/(g W T^1.5))^2 + ...) = 0.091 deg at 300 s, 0.062 deg at 600 s, and (tilt)
// accelerometer bias / g = 0.003 deg. The sigma is computed for a spec that describes exactly the
// injected errors (bias 1-sigma = the per-axis magnitude).
TEST(InertialFrameAligner, Fog100MooredWithinDerivedBound) {
  const Motion m = moored_waves(45.0, 123.0);
  for (std::uint64_t seed : {11u, 13u, 21u, 34u}) {
    const SensorErrors err = SensorErrors::fog100(seed);
    const MooredRun r = run_moored(m, err, SensorErrors::spec_of_fog100_test());
    print("fog100 300 s", r.err_300, r.sig_300);
    print("fog100 600 s", r.err_600, r.sig_600);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT(std::abs(r.err_300(i)), 3.0 * r.sig_300(i)) << "seed " << seed << " axis " << i;
      EXPECT_LT(std::abs(r.err_600(i)), 3.0 * r.sig_600(i)) << "seed " << seed << " axis " << i;
    }
    // the sigma is the physical one, not a loose number: heading 0.05..0.1 deg, level ~0.003 deg
    EXPECT_LT(r.sig_600.z(), 0.07 * kDegToRad);
    EXPECT_LT(r.sig_600.x(), 0.005 * kDegToRad);
  }
}

// The same FOG-100 errors on a perfectly still platform (alongside, on land): same bound.
TEST(InertialFrameAligner, Fog100StaticWithinDerivedBound) {
  Motion m;  // 45 N, yaw 123 deg, no motion
  for (std::uint64_t seed : {11u, 21u}) {
    const MooredRun r = run_moored(m, SensorErrors::fog100(seed), SensorErrors::spec_of_fog100_test());
    print("fog100 static 300 s", r.err_300, r.sig_300);
    print("fog100 static 600 s", r.err_600, r.sig_600);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT(std::abs(r.err_300(i)), 3.0 * r.sig_300(i)) << seed << " axis " << i;
      EXPECT_LT(std::abs(r.err_600(i)), 3.0 * r.sig_600(i)) << seed << " axis " << i;
    }
  }
}

// A vessel swinging at a single-point mooring: heading +-20 deg over 150 s on top of the waves.
// All rotation is measured by the gyros, so the bound is the same as for a steady heading.
TEST(InertialFrameAligner, SwingingAtTheMooringWithinDerivedBound) {
  Motion m = moored_waves(45.0, 123.0);
  m.yaw = {20.0 * kDegToRad, 150.0, 0.3};
  for (std::uint64_t seed : {13u, 34u}) {
    const MooredRun r = run_moored(m, SensorErrors::fog100(seed), SensorErrors::spec_of_fog100_test());
    print("swinging 600 s", r.err_600, r.sig_600);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT(std::abs(r.err_300(i)), 3.0 * r.sig_300(i)) << seed << " axis " << i;
      EXPECT_LT(std::abs(r.err_600(i)), 3.0 * r.sig_600(i)) << seed << " axis " << i;
    }
  }
}

// Biases only (no ARW/VRW): the estimator must reach the classical limits, not just stay inside
// a loose bound. Gyrocompass (Titterton & Weston ch. 10): heading error = -eps_E / (Omega cos L)
// + tan(L) b_E / g, with eps_E, b_E the east components of the gyro and accelerometer biases (the
// gyro-bias ramp is indistinguishable from the Earth-rate signature; a body-fixed horizontal
// accelerometer bias is turned by the vertical Earth rate Omega sin L in the inertial frame);
// levelling: tilt (north, east) = (-b_E, b_N) / g. Tolerances: the wave leak bound plus 20 % of
// the tan(L) term (second-order effects of the roll/pitch on the bias projection) and the
// end-epoch gyro drift |eps| T for the heading; |eps| T for the tilt. Both hemispheres (tan L changes sign).
TEST(InertialFrameAligner, BiasesOnlyReachTheClassicalGyrocompassLimits) {
  for (double lat : {45.0, -45.0}) {
    const Motion m = moored_waves(lat, 123.0);
    const double W = horizontal_earth_rate(m.lat_rad), g = gravity(m.lat_rad);
    for (std::uint64_t seed : {11u, 13u, 21u, 34u}) {
      SensorErrors err = SensorErrors::fog100(seed);
      err.arw = err.vrw = 0.0;
      const MooredRun r = run_moored(m, err, SensorErrors::spec_of_fog100_test());
      const Mat3 C_mean = dcm_from_euler(0.0, 0.0, m.yaw0_rad);  // level on average
      const Vec3 eps_n = C_mean * err.gyro_bias_radps;
      const Vec3 ba_n = C_mean * err.accel_bias_mps2;
      const double T = 600.0;
      const double acc_term = std::tan(m.lat_rad) * ba_n.y() / g;
      const double predicted = -eps_n.y() / W + acc_term;
      const double tol_h = 0.2 * std::abs(acc_term) + wave_heading_bound(m, T) +
                           err.gyro_bias_radps.norm() * T + 1e-6;
      const double tol_l = err.gyro_bias_radps.norm() * T + 1e-6;
      std::printf("bias only lat %.0f seed %llu: heading %.5f deg (predicted %.5f +- %.5f), tilt N %.5f (%.5f) E %.5f (%.5f) deg\n",
                  lat, static_cast<unsigned long long>(seed), r.err_600.z() * kRadToDeg,
                  predicted * kRadToDeg, tol_h * kRadToDeg, r.err_600.x() * kRadToDeg,
                  -ba_n.y() / g * kRadToDeg, r.err_600.y() * kRadToDeg, ba_n.x() / g * kRadToDeg);
      EXPECT_NEAR(r.err_600.z(), predicted, tol_h) << lat << " " << seed;
      EXPECT_NEAR(r.err_600.x(), -ba_n.y() / g, tol_l) << lat << " " << seed;
      EXPECT_NEAR(r.err_600.y(), ba_n.x() / g, tol_l) << lat << " " << seed;
    }
  }
}

// The random part of the derived sigma is consistent (not merely an upper bound): over 30 seeded
// runs with ARW and VRW only, the RMS heading error is within [0.7, 1.35] of the predicted sigma
// (the 95 % range of an RMS of 30 Gaussian samples is about [0.75, 1.25]).
TEST(InertialFrameAligner, RandomPartOfTheSigmaIsConsistentMonteCarlo) {
  const Motion m = moored_waves(45.0, 123.0);
  double s300 = 0.0, s600 = 0.0;
  Vec3 sig300 = Vec3::Zero(), sig600 = Vec3::Zero();
  const int n = 30;
  for (int i = 0; i < n; ++i) {
    SensorErrors err = SensorErrors::fog100(1000 + i);
    err.gyro_bias_radps.setZero();
    err.accel_bias_mps2.setZero();
    const MooredRun r = run_moored(m, err, random_only(ImuNoise::fog100()));
    s300 += r.err_300.z() * r.err_300.z();
    s600 += r.err_600.z() * r.err_600.z();
    sig300 = r.sig_300;
    sig600 = r.sig_600;
  }
  const double q300 = std::sqrt(s300 / n) / sig300.z(), q600 = std::sqrt(s600 / n) / sig600.z();
  std::printf("MC heading rms / sigma: 300 s %.3f (sigma %.4f deg), 600 s %.3f (sigma %.4f deg)\n", q300,
              sig300.z() * kRadToDeg, q600, sig600.z() * kRadToDeg);
  EXPECT_GT(q300, 0.7);
  EXPECT_LT(q300, 1.35);
  EXPECT_GT(q600, 0.7);
  EXPECT_LT(q600, 1.35);
}

// Southern hemisphere and other latitudes: the Earth-rate model (w_ie_n with negative down
// component in the south) and the tan(L) term must be right everywhere; 70 N has a smaller
// horizontal Earth rate, hence a larger (but still honoured) bound.
TEST(InertialFrameAligner, SouthernHemisphereAndOtherLatitudes) {
  for (double lat : {-45.0, -10.0, 70.0}) {
    const Motion m = moored_waves(lat, 123.0);
    const MooredRun p = run_moored(m, SensorErrors::none(), SensorErrors::spec_of_fog100_test());
    EXPECT_LT(std::abs(p.err_600.z()), wave_heading_bound(m, 600.0) + 1e-6) << lat;
    EXPECT_LT(std::abs(p.err_600.x()) + std::abs(p.err_600.y()), 4e-6) << lat;
    const MooredRun r = run_moored(m, SensorErrors::fog100(5), SensorErrors::spec_of_fog100_test());
    std::printf("lat %.0f: ", lat);
    print("fog100 600 s", r.err_600, r.sig_600);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT(std::abs(r.err_300(i)), 3.0 * r.sig_300(i)) << lat << " axis " << i;
      EXPECT_LT(std::abs(r.err_600(i)), 3.0 * r.sig_600(i)) << lat << " axis " << i;
    }
  }
}

// Heading near +-180 deg with a yaw oscillation that crosses the wrap: nothing in the method uses
// Euler angles, so the error is as small as anywhere; the Euler yaw of the result wraps correctly.
TEST(InertialFrameAligner, HeadingAcrossPlusMinus180) {
  for (double yaw : {179.8, -179.8, 180.0}) {
    const Motion m = moored_waves(45.0, yaw);
    InertialFrameAligner al(Geodetic{m.lat_rad, 0.0, 0.0});
    for (int k = 1; k <= 30000; ++k) al.add(exact_sample(m, k * kDt, kDt));
    const auto C = al.C_n_b();
    ASSERT_TRUE(C.has_value());
    const Truth tr = truth(m, 300.0);
    const Vec3 e = attitude_error(*C, tr.C_n_b);
    EXPECT_LT(e.norm(), wave_heading_bound(m, 300.0) + 2e-6) << yaw;
    const double dyaw = wrap_pi(euler_from_dcm(*C).z() - euler_from_dcm(tr.C_n_b).z());
    EXPECT_LT(std::abs(dyaw), wave_heading_bound(m, 300.0) + 2e-6) << yaw;
  }
}

// Refuses to solve too early, with degenerate data, and refuses non-finite or inconsistent input
// without touching its state; never returns NaN.
TEST(InertialFrameAligner, RefusesEarlyDegenerateAndBadInput) {
  const Motion m = moored_waves(45.0, 123.0);
  InertialFrameAligner al(Geodetic{m.lat_rad, 0.0, 0.0}, AlignmentConfig{}, 120.0);
  EXPECT_FALSE(al.C_n_b().has_value());
  int k = 1;
  for (; k <= 11999; ++k) ASSERT_TRUE(al.add(exact_sample(m, k * kDt, kDt)));
  EXPECT_FALSE(al.C_n_b().has_value()) << "solved before min_duration_s";
  ASSERT_TRUE(al.add(exact_sample(m, k * kDt, kDt)));
  ++k;
  ASSERT_TRUE(al.C_n_b().has_value());
  const Mat3 before = *al.C_n_b();
  const double elapsed = al.elapsed_s();

  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double inf = std::numeric_limits<double>::infinity();
  ImuSample bad = exact_sample(m, k * kDt, kDt);
  bad.dtheta_b_rad.x() = nan;
  EXPECT_FALSE(al.add(bad));
  EXPECT_EQ(al.last_reject(), InertialFrameAligner::Reject::NonFinite);
  bad = exact_sample(m, k * kDt, kDt);
  bad.dvel_b_mps.z() = inf;
  EXPECT_FALSE(al.add(bad));
  bad = exact_sample(m, k * kDt, kDt);
  bad.dt_s = -0.01;
  EXPECT_FALSE(al.add(bad));
  EXPECT_EQ(al.last_reject(), InertialFrameAligner::Reject::BadInterval);
  bad = exact_sample(m, (k - 1) * kDt, kDt);  // repeats the last time
  EXPECT_FALSE(al.add(bad));
  EXPECT_EQ(al.last_reject(), InertialFrameAligner::Reject::TimeNotIncreasing);
  EXPECT_EQ(al.rejected(), 4u);
  EXPECT_EQ(al.elapsed_s(), elapsed);
  ASSERT_TRUE(al.C_n_b().has_value());
  EXPECT_TRUE(al.C_n_b()->isApprox(before, 0.0)) << "a refused sample changed the state";

  // a gap (lost samples) restarts: the rotation during the gap is unknown
  EXPECT_TRUE(al.add(exact_sample(m, (k + 5) * kDt, kDt)));
  EXPECT_EQ(al.restarts(), 1u);
  EXPECT_NEAR(al.elapsed_s(), kDt, 1e-9);
  EXPECT_FALSE(al.C_n_b().has_value());

  // no gravity and no rotation (free-fall-like or a dead IMU): never solvable, never NaN
  InertialFrameAligner dead(Geodetic{m.lat_rad, 0.0, 0.0});
  for (int j = 1; j <= 30000; ++j) {
    ImuSample s;
    s.t = Time::from_s(j * kDt);
    dead.add(s);
  }
  EXPECT_FALSE(dead.C_n_b().has_value());
  EXPECT_TRUE(dead.sigma_attitude_rad(ImuNoise::fog100()).allFinite());
}

// =============================================================================================
// In-motion alignment from GNSS velocity.

Motion under_way(double course_deg, double crab_deg, double speed_mps) {
  Motion m = moored_waves(45.0, course_deg + crab_deg);
  const double c = course_deg * kDegToRad;
  m.v0_n_mps = Vec3(speed_mps * std::cos(c), speed_mps * std::sin(c), 0.0);
  m.yaw = {1.0 * kDegToRad, 11.0, 0.4};  // yaw-ing in the waves
  return m;
}

struct MotionRun {
  std::optional<MotionAligner::Result> res;
  Vec3 err = Vec3::Constant(std::numeric_limits<double>::quiet_NaN());
  double window_s = 0.0;
};

/// IMU at 100 Hz, GNSS velocity of the antenna (lever l_b) at 5 Hz with white noise sigma_v.
MotionRun run_motion(const Motion& m, SensorErrors err, const MotionAlignerOptions& opt,
                     const Vec3& lever_true_b_m, double sigma_v, double t_end, std::uint64_t seed) {
  MotionAligner al(Geodetic{m.lat_rad, 0.1, m.h_m}, AlignmentConfig{},
                   SensorErrors::spec_of_fog100_test(), opt);
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> nd(0.0, 1.0);
  const int n = static_cast<int>(std::lround(t_end / kDt));
  for (int k = 1; k <= n; ++k) {
    const double t = k * kDt;
    ImuSample s = exact_sample(m, t, kDt);
    err.apply(s);
    EXPECT_TRUE(al.add(s));
    if (k % 20 == 0) {
      const Truth tr = truth(m, t);
      Vec3 v = tr.v_n + tr.C_n_b * tr.w_nb_b.cross(lever_true_b_m);
      v += Vec3(sigma_v * nd(rng), sigma_v * nd(rng), 2.0 * sigma_v * nd(rng));
      EXPECT_TRUE(al.add_gnss_velocity(Time::from_s(t), v, sigma_v));
    }
  }
  MotionRun out;
  out.res = al.result();
  if (out.res) {
    const Truth tr = truth(m, out.res->t.s());
    out.err = attitude_error(out.res->C_n_b, tr.C_n_b);
    out.window_s = out.res->window_s;
  }
  return out;
}

// A straight run at 3 m/s on course 060 through waves (roll 4 deg / 7 s, pitch 2 deg / 9 s, yaw
// 1 deg / 11 s, heave 0.5 m, orbital surge/sway 0.25/0.35 m), FOG-100 errors, GNSS velocity at
// 5 Hz with 3 cm/s noise, 30 s window. No current/sideslip in this run, so with the default 5 deg
// course-to-heading allowance the error must be far inside 1 sigma, and with that allowance
// shrunk to 0.2 deg the heading must still be within 3 of the (then course-noise dominated)
// sigma. Level: within 3 sigma, the sigma being dominated by the GNSS velocity error at the two
// window ends, sqrt(2) 0.03 / (g 30 s) = 1.4e-4 rad. (The truth's tangent plane differs from the
// local NED after 100 m by 1.6e-5 rad: negligible here.)
TEST(MotionAligner, StraightRunWithWavesRecoversHeadingAndLevelWithinSigma) {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const Motion m = under_way(60.0, 0.0, 3.0);
    MotionAlignerOptions opt;
    const MotionRun r = run_motion(m, SensorErrors::fog100(seed), opt, Vec3::Zero(), 0.03, 40.0, seed);
    ASSERT_TRUE(r.res.has_value());
    print("in-motion default", r.err, r.res->sigma_attitude_rad);
    EXPECT_GE(r.window_s, 30.0);
    EXPECT_LT(std::abs(r.err.z()), r.res->sigma_attitude_rad.z());
    EXPECT_LT(std::abs(r.err.x()), 3.0 * r.res->sigma_attitude_rad.x());
    EXPECT_LT(std::abs(r.err.y()), 3.0 * r.res->sigma_attitude_rad.y());
    EXPECT_LT(r.res->sigma_attitude_rad.x(), 0.03 * kDegToRad);  // a real levelling, not a guess

    opt.course_to_heading_sigma_rad = 0.2 * kDegToRad;
    const MotionRun t = run_motion(m, SensorErrors::fog100(seed), opt, Vec3::Zero(), 0.03, 40.0, seed);
    ASSERT_TRUE(t.res.has_value());
    print("in-motion tight allowance", t.err, t.res->sigma_attitude_rad);
    EXPECT_LT(std::abs(t.err.z()), 3.0 * t.res->sigma_attitude_rad.z());
  }
}

// Current/sideslip: the vessel crabs 3 deg (heading = course + 3 deg). The course cannot see this
// -- the documented limit -- so the heading error equals the crab angle, inside the default
// 5 deg allowance; the level is unaffected.
TEST(MotionAligner, CrabAngleIsTheDocumentedLimit) {
  const Motion m = under_way(60.0, 3.0, 3.0);
  const MotionRun r = run_motion(m, SensorErrors::fog100(4), MotionAlignerOptions{}, Vec3::Zero(), 0.03, 40.0, 4);
  ASSERT_TRUE(r.res.has_value());
  print("in-motion crab 3 deg", r.err, r.res->sigma_attitude_rad);
  EXPECT_NEAR(r.err.z(), -3.0 * kDegToRad, 0.5 * kDegToRad);
  EXPECT_LT(std::abs(r.err.z()), r.res->sigma_attitude_rad.z());
  EXPECT_LT(std::abs(r.err.x()), 3.0 * r.res->sigma_attitude_rad.x());
  EXPECT_LT(std::abs(r.err.y()), 3.0 * r.res->sigma_attitude_rad.y());
}

// GNSS antenna on a 4 m mast: the rolling moves it at ~0.25 m/s, which uncorrected would tilt the
// levelling by up to sqrt(2) 0.25 / (g T) ~ 1e-3 rad. With the lever arm given, the level stays
// within its sigma; course 179.5 deg with the yaw oscillation crossing +-180 on the way.
TEST(MotionAligner, LeverArmAndHeadingAcrossTheWrap) {
  const Vec3 lever(1.0, 0.3, -4.0);
  const Motion m = under_way(179.5, 0.0, 2.5);
  MotionAlignerOptions opt;
  opt.gnss_lever_b_m = lever;
  const MotionRun r = run_motion(m, SensorErrors::fog100(5), opt, lever, 0.03, 45.0, 5);
  ASSERT_TRUE(r.res.has_value());
  print("in-motion lever + wrap", r.err, r.res->sigma_attitude_rad);
  for (int i = 0; i < 3; ++i) EXPECT_LT(std::abs(r.err(i)), 3.0 * r.res->sigma_attitude_rad(i)) << i;
  EXPECT_LT(std::abs(r.err.z()), r.res->sigma_attitude_rad.z());
  const MotionRun u = run_motion(m, SensorErrors::fog100(5), MotionAlignerOptions{}, lever, 0.03, 45.0, 5);
  ASSERT_TRUE(u.res.has_value());
  print("  same, lever not given", u.err, u.res->sigma_attitude_rad);
  EXPECT_GT(u.err.head<2>().norm(), 2.0 * r.err.head<2>().norm()) << "the lever-arm term matters";
}

// Refusals: too slow (course meaningless), too early, non-finite input, GNSS times the IMU has
// not covered, and a turn beyond the allowed course spread restarts the window.
TEST(MotionAligner, RefusesSlowEarlyAndBadInput) {
  {
    const Motion slow = under_way(60.0, 0.0, 0.5);  // below moving_speed_mps = 0.8
    const MotionRun r = run_motion(slow, SensorErrors::none(), MotionAlignerOptions{}, Vec3::Zero(), 0.0, 60.0, 1);
    EXPECT_FALSE(r.res.has_value());
  }
  const Motion m = under_way(60.0, 0.0, 3.0);
  MotionAligner al(Geodetic{m.lat_rad, 0.0, 0.0}, AlignmentConfig{}, ImuNoise::fog100());
  EXPECT_FALSE(al.result().has_value());
  EXPECT_FALSE(al.add_gnss_velocity(Time::from_s(0.5), Vec3(1.5, 2.6, 0.0)));  // no IMU yet
  int k = 1;
  for (; k <= 2000; ++k) {
    ASSERT_TRUE(al.add(exact_sample(m, k * kDt, kDt)));
    if (k % 20 == 0) {
      ASSERT_TRUE(al.add_gnss_velocity(Time::from_s(k * kDt), truth(m, k * kDt).v_n, 0.03));
    }
  }
  EXPECT_FALSE(al.result().has_value()) << "result before the 30 s window";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(al.add_gnss_velocity(Time::from_s(k * kDt), Vec3(nan, 0.0, 0.0)));
  EXPECT_FALSE(al.add_gnss_velocity(Time::from_s(k * kDt + 10.0), Vec3(1.5, 2.6, 0.0)));  // future
  EXPECT_FALSE(al.add_gnss_velocity(Time::from_s(k * kDt - 10.0), Vec3(1.5, 2.6, 0.0)));  // too old
  ImuSample bad = exact_sample(m, k * kDt, kDt);
  bad.dvel_b_mps.y() = nan;
  EXPECT_FALSE(al.add(bad));
  EXPECT_EQ(al.rejected(), 5u);
  for (; k <= 4000; ++k) {
    ASSERT_TRUE(al.add(exact_sample(m, k * kDt, kDt)));
    if (k % 20 == 0) {
      ASSERT_TRUE(al.add_gnss_velocity(Time::from_s(k * kDt), truth(m, k * kDt).v_n, 0.03));
    }
  }
  ASSERT_TRUE(al.result().has_value());
  EXPECT_TRUE(al.result()->C_n_b.allFinite());
  // a course 90 deg off (a hard turn) restarts the window
  const std::uint64_t restarts = al.restarts();
  ASSERT_TRUE(al.add(exact_sample(m, k * kDt, kDt)));
  ASSERT_TRUE(al.add_gnss_velocity(Time::from_s(k * kDt), Vec3(-2.6, 1.5, 0.0), 0.03));
  EXPECT_EQ(al.restarts(), restarts + 1);
  EXPECT_FALSE(al.result().has_value());
}

}  // namespace
}  // namespace nav
