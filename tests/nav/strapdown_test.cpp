// SPDX-License-Identifier: Apache-2.0
// Strapdown mechanization against cases that can be done by hand.
#include <gtest/gtest.h>

#include "nav/config.hpp"
#include "nav/earth.hpp"
#include "nav/strapdown.hpp"

using namespace nav;

namespace {

Geodetic at_deg(double lat, double lon, double h) { return Geodetic{lat * kDegToRad, lon * kDegToRad, h}; }

/// Exact increments of a vehicle at rest on the Earth: w_ib_b = C_b_n w_ie_n, f_b = -C_b_n g_n.
Increments stationary_increments(const Geodetic& p, const Mat3& C_n_b, double dt) {
  const Earth& e = Earth::wgs84();
  Increments inc;
  inc.dt_s = dt;
  inc.dtheta_b_rad = C_n_b.transpose() * e.omega_ie_n(p.lat_rad) * dt;
  inc.dvel_b_mps = -(C_n_b.transpose() * e.gravity_n(p.lat_rad, p.h_m)) * dt;
  return inc;
}

}  // namespace

TEST(Earth, GravityAndRateMatchTextbookValues) {
  const Earth& e = Earth::wgs84();
  // Somigliana normal gravity at 45 deg on the ellipsoid, NIMA TR8350.2 eq. 4-1 evaluated by hand
  // (gamma_e = 9.7803253359, k = 0.00193185265241, e^2 = 0.00669437999013): 9.8061977694 m/s^2.
  EXPECT_NEAR(e.gravity_n(45.0 * kDegToRad, 0.0).z(), 9.8061977694, 1e-9);
  // Normal gravity is perpendicular to the ellipsoid at h = 0: no north component.
  EXPECT_NEAR(e.gravity_n(45.0 * kDegToRad, 0.0).x(), 0.0, 1e-9);
  EXPECT_NEAR(e.omega_ie_radps(), 7.292115e-5, 1e-12);  // WGS84 defining constant
  // Free-air gradient ~ -3.086e-6 1/s^2.
  EXPECT_NEAR(e.gravity_height_gradient(45.0 * kDegToRad, 0.0), -3.086e-6, 0.005e-6);
  // Radii at 45 deg (Groves 2013 eq. 2.105/2.106 evaluated by hand).
  const Radii r = e.radii(45.0 * kDegToRad);
  EXPECT_NEAR(r.meridian_m, 6367381.8156, 1e-3);
  EXPECT_NEAR(r.prime_vertical_m, 6388838.2901, 1e-3);
}

TEST(Earth, NedRoundTripAcrossTheAntimeridian) {
  const Earth& e = Earth::wgs84();
  const Geodetic o = at_deg(-33.0, 179.999, 10.0);
  const Vec3 d(1234.5, 987.6, -3.2);
  const Geodetic p = e.geodetic_from_ned(o, d);
  EXPECT_LT(p.lon_rad, 0.0);  // crossed to the western hemisphere
  EXPECT_NEAR((e.ned_from_geodetic(o, p) - d).norm(), 0.0, 1e-6);
}

TEST(Strapdown, StationaryOneHourAt45North) {
  const Geodetic p0 = at_deg(45.0, 7.0, 0.0);
  const Mat3 C = dcm_from_euler(2.0 * kDegToRad, -1.0 * kDegToRad, 123.0 * kDegToRad);
  const double dt = 0.01;
  const Increments inc = stationary_increments(p0, C, dt);
  Strapdown ins;
  NavState s0;
  s0.position = p0;
  s0.q_n_b = Quat(C);
  ins.reset(s0);
  const int n = 360000;  // 1 h at 100 Hz
  for (int k = 1; k <= n; ++k) ins.step(Time{static_cast<std::int64_t>(k) * 10'000'000}, inc);
  const NavState& s = ins.state();
  const Vec3 err = Earth::wgs84().ned_from_geodetic(p0, s.position);
  // With exact increments the two-sample algorithm is exact for a vehicle at rest (the body and
  // n frames rotate together, so the coning/sculling and n-frame terms cancel identically): what
  // remains is rounding in the quaternion update, ~1e-17..1e-16 rad per step. Accumulated
  // systematically over 3.6e5 steps that is a tilt of ~4e-11 rad, which excites a Schuler
  // oscillation of amplitude up to R * tilt ~ 2.5e-4 m; the unstable vertical channel
  // (time constant sqrt(R / 2g) ~ 570 s, growth ~550x in 1 h) amplifies vertical rounding alike.
  // Measured: 1.6e-5 m east, 4.7e-5 m down. We assert 1e-3 m: a sign error in Earth rate,
  // transport rate or gravity gives kilometres (see the next test).
  EXPECT_LT(err.head<2>().norm(), 1e-3) << err.transpose();
  EXPECT_LT(std::fabs(err.z()), 1e-3) << err.transpose();
  EXPECT_LT(s.v_n_mps.norm(), 1e-6);
  const Vec3 phi = rotvec_from_quat(s.q_n_b * Quat(C).conjugate());
  EXPECT_LT(phi.norm(), 1e-10);
}

TEST(Strapdown, EarthRateSignMattersStationary) {
  // Feeding zero angular rate to a vehicle at rest must make it drift (gyrocompass physics):
  // this proves the test above exercises Earth rate and is not vacuous.
  const Geodetic p0 = at_deg(45.0, 7.0, 0.0);
  const Mat3 C = Mat3::Identity();
  Increments inc = stationary_increments(p0, C, 0.01);
  inc.dtheta_b_rad.setZero();
  Strapdown ins;
  NavState s0;
  s0.position = p0;
  ins.reset(s0);
  for (int k = 1; k <= 60000; ++k) ins.step(Time{static_cast<std::int64_t>(k) * 10'000'000}, inc);
  EXPECT_GT(Earth::wgs84().ned_from_geodetic(p0, ins.state().position).head<2>().norm(), 100.0);
}

namespace {

/// Coning motion about the body z axis with half-angle beta at rate wc:
/// C_n_b(t) = C0 * Rz(wc t) Rx(beta) Rz(-wc t). Its body rate is known in closed form:
/// w_nb_b = Rz(wc t) [.] ... computed here by differentiating the DCM numerically to 1e-12
/// with a 4th-order central difference (independent of the mechanization).
struct Coning {
  Mat3 C0;
  double beta, wc;
  Mat3 C(double t) const {
    return C0 * (Eigen::AngleAxisd(wc * t, Vec3::UnitZ()) * Eigen::AngleAxisd(beta, Vec3::UnitX()) *
                 Eigen::AngleAxisd(-wc * t, Vec3::UnitZ()))
                    .toRotationMatrix();
  }
  Vec3 w_nb_b(double t) const {
    const double h = 1e-4;
    const Mat3 dC = (-C(t + 2 * h) + 8 * C(t + h) - 8 * C(t - h) + C(t - 2 * h)) / (12 * h);
    const Mat3 W = C(t).transpose() * dC;  // = [w_nb_b x]
    return Vec3(W(2, 1) - W(1, 2), W(0, 2) - W(2, 0), W(1, 0) - W(0, 1)) * 0.5;
  }
};

/// Gauss-Legendre 5-point quadrature of a vector function on [a, b].
template <class F>
Vec3 integrate(F f, double a, double b) {
  static const double x[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
  static const double w[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665,
                              0.2369268850561891};
  Vec3 s = Vec3::Zero();
  for (int i = 0; i < 5; ++i) s += w[i] * f(0.5 * (b - a) * x[i] + 0.5 * (a + b));
  return 0.5 * (b - a) * s;
}

struct ConingErrors {
  double attitude_rad, velocity_mps;
};

ConingErrors run_coning(bool corrections) {
  const Earth& e = Earth::wgs84();
  const Geodetic p0 = at_deg(45.0, 0.0, 0.0);
  const Coning cone{dcm_from_euler(0, 0, 0.3), 2.0 * kDegToRad, 2.0 * M_PI * 2.0};  // 2 deg, 2 Hz
  const Vec3 w_ie = e.omega_ie_n(p0.lat_rad);
  const Vec3 g = e.gravity_n(p0.lat_rad, p0.h_m);
  Strapdown ins;
  ins.set_increment_corrections(corrections);
  NavState s0;
  s0.position = p0;
  s0.q_n_b = Quat(cone.C(0.0));
  ins.reset(s0);
  const double dt = 0.01;
  const int n = 6000;  // 60 s
  for (int k = 1; k <= n; ++k) {
    const double t0 = (k - 1) * dt, t1 = k * dt;
    Increments inc;
    inc.dt_s = dt;
    inc.dtheta_b_rad = integrate([&](double t) { return Vec3(cone.w_nb_b(t) + cone.C(t).transpose() * w_ie); }, t0, t1);
    inc.dvel_b_mps = integrate([&](double t) { return Vec3(-(cone.C(t).transpose() * g)); }, t0, t1);
    ins.step(Time{static_cast<std::int64_t>(k) * 10'000'000}, inc);
  }
  const Vec3 phi = rotvec_from_quat(ins.state().q_n_b * Quat(cone.C(n * dt)).conjugate());
  return ConingErrors{phi.norm(), ins.state().v_n_mps.norm()};
}

}  // namespace

TEST(Strapdown, ConingAndScullingCorrectionsBeatPlainIntegration) {
  const ConingErrors with = run_coning(true);
  const ConingErrors without = run_coning(false);
  // Uncorrected (one-sample) integration drifts about the cone axis at 0.5 wc beta^2 (wc dt)^2 / 6
  // ~ 2e-5 rad/s: 1.2e-3 rad in 60 s (measured 1.2e-3). The two-sample correction leaves a drift
  // of order (wc dt)^4: measured 4e-6 rad. Without the rotation/sculling terms the velocity
  // picks up the rectified specific force (~(w dt)^2 g dt / 6 per step, 1.9e-3 m/s in 60 s);
  // with them it stays ~1e-5 m/s.
  EXPECT_LT(with.attitude_rad, without.attitude_rad / 100.0) << with.attitude_rad << " vs " << without.attitude_rad;
  EXPECT_LT(with.velocity_mps, without.velocity_mps / 50.0) << with.velocity_mps << " vs " << without.velocity_mps;
  EXPECT_LT(with.attitude_rad, 1e-5);
}
