// Alignment tests with an exact-truth generator written here (no simulator dependency).
//
// Truth: a body whose position relative to an Earth-fixed NED tangent frame at the mooring is
// r_n(t) = v0 t + sinusoidal surge/sway/heave, with ZYX Euler angles = constant + sinusoids.
//   w_ib_b = w_nb_b + C_b_n w_ie_n                      (Euler-rate kinematics; Groves eq. 2.58)
//   f_b    = C_b_n (r'' + 2 w_ie_n x r' - g_n(L, h - r_D))  (Groves eq. 5.32 in the tangent frame)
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

// ---------------------------------------------------------------------------------------------
// Perfect sensors: what is left is numerics -- the trapezoid second integral, the two-sample
// coning/sculling residual of the few-degree wave motion, and the tangent-plane approximation of
// the truth (|r|/R ~ 1e-7 rad). Bound: 2e-6 rad (0.0001 deg), >100x below the FOG limits.
TEST(InertialFrameAligner, PerfectSensorsMooredWavesAreNumericallyExact) {
  const MooredRun r = run_moored(moored_waves(45.0, 123.0), SensorErrors::none(),
                                 SensorErrors::spec_of_fog100_test());
  print("perfect 300 s", r.err_300, r.sig_300);
  print("perfect 600 s", r.err_600, r.sig_600);
  for (int i = 0; i < 3; ++i) {
    EXPECT_LT(std::abs(r.err_300(i)), 2e-6) << i;
    EXPECT_LT(std::abs(r.err_600(i)), 2e-6) << i;
  }
}

// FOG-100 at a mooring, 45 N, heading 123 deg, 4/2 deg roll/pitch at 7/9 s, 0.5 m heave,
// 0.25/0.35 m surge/sway. The heading error must be what the gyrocompass physics allows:
// within 3 sigma of the bound derived in inertial_alignment.cpp (east gyro bias / (W), ARW /
// (W sqrt T), VRW / (g W T^1.5), ...), and the tilt within 3 sigma of accelerometer bias / g.
// Beyond "inside the bound", check the deterministic part: with the injected biases known, the
// heading error is -eps_E / (Omega cos L) and the tilt is (-b_E, b_N) / g, up to the random
// (ARW, VRW) part -- this is the classical result (Titterton & Weston sec. 10.3) and shows the
// estimator reaches it rather than being merely loose.
TEST(InertialFrameAligner, Fog100MooredWithinDerivedBound) {
  const Motion m = moored_waves(45.0, 123.0);
  for (std::uint64_t seed : {11u, 12u, 13u}) {
    SensorErrors err = SensorErrors::fog100(seed);
    const ImuNoise spec = SensorErrors::spec_of_fog100_test();
    const MooredRun r = run_moored(m, err, spec);
    print("fog100 300 s", r.err_300, r.sig_300);
    print("fog100 600 s", r.err_600, r.sig_600);
    for (int i = 0; i < 3; ++i) {
      EXPECT_LT(std::abs(r.err_300(i)), 3.0 * r.sig_300(i)) << "seed " << seed << " axis " << i;
      EXPECT_LT(std::abs(r.err_600(i)), 3.0 * r.sig_600(i)) << "seed " << seed << " axis " << i;
    }
    // Deterministic part (biases known here). The body is level on average; the east component
    // of the gyro bias in NED at the mean attitude:
    const Mat3 C_mean = dcm_from_euler(0.0, 0.0, m.yaw0_rad);
    const Vec3 eps_n = C_mean * err.gyro_bias_radps;
    const double W = Earth::wgs84().omega_ie_radps() * std::cos(m.lat_rad);
    const double predicted_heading = -eps_n.y() / W;
    const Vec3 ba_n = C_mean * err.accel_bias_mps2;
    const double g = Earth::wgs84().gravity_n(m.lat_rad, 0.0).norm();
    // random part of the heading at 600 s: ARW + VRW terms of the derivation (1.28, 5.05) plus
    // the tan L accel-bias term (deterministic but left in the tolerance).
    const double T = 600.0;
    const double rnd_h = std::sqrt(std::pow(1.28 * err.arw / (W * std::sqrt(T)), 2) +
                                   std::pow(5.05 * err.vrw / (g * W * std::pow(T, 1.5)), 2)) +
                         std::abs(std::tan(m.lat_rad)) * 50e-6 * 9.80665 * std::sqrt(2.0) / g;
    EXPECT_NEAR(r.err_600.z(), predicted_heading, 3.0 * rnd_h) << "seed " << seed;
    EXPECT_NEAR(r.err_600.x(), -ba_n.y() / g, 1e-5) << "seed " << seed;
    EXPECT_NEAR(r.err_600.y(), ba_n.x() / g, 1e-5) << "seed " << seed;
    std::printf("  predicted heading %.5f deg, tilt N %.5f E %.5f deg\n", predicted_heading * kRadToDeg,
                -ba_n.y() / g * kRadToDeg, ba_n.x() / g * kRadToDeg);
  }
}

}  // namespace
}  // namespace nav
