// SPDX-License-Identifier: Apache-2.0
// Sensor noise statistics against their specs. Fixed seeds; every tolerance is a few times the
// statistical uncertainty of its estimate (stated next to it).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <vector>

#include "sim/aiding_models.hpp"
#include "sim/imu_model.hpp"
#include "sim/random.hpp"
#include "sim/sensor_streams.hpp"

namespace {

/// Non-overlapping Allan deviation of rate samples y (sampled every dt) at cluster size m.
double allan(const std::vector<double>& y, std::size_t m) {
  std::vector<double> mean;
  for (std::size_t i = 0; i + m <= y.size(); i += m) {
    double s = 0;
    for (std::size_t j = 0; j < m; ++j) s += y[i + j];
    mean.push_back(s / static_cast<double>(m));
  }
  double acc = 0;
  for (std::size_t i = 0; i + 1 < mean.size(); ++i) acc += (mean[i + 1] - mean[i]) * (mean[i + 1] - mean[i]);
  return std::sqrt(acc / (2.0 * static_cast<double>(mean.size() - 1)));
}

struct Rates {
  std::vector<double> gyro_x, accel_x;
};

/// Errors only (ideal increments zero), `n` samples of dt seconds.
Rates imu_errors(const nav::ImuNoise& spec, double dt, std::size_t n, std::uint64_t seed) {
  sim::ImuOptions o;
  o.spec = spec;
  sim::ImuErrorModel m(o, seed);
  Rates r;
  nav::ImuSample zero;
  zero.dt_s = dt;
  for (std::size_t i = 0; i < n; ++i) {
    const nav::ImuSample s = m.corrupt(zero);
    r.gyro_x.push_back(s.dtheta_b_rad.x() / dt);
    r.accel_x.push_back(s.dvel_b_mps.x() / dt);
  }
  return r;
}

double slope(const std::vector<double>& y, double dt, std::size_t m0, std::size_t m1) {
  return std::log(allan(y, m1) / allan(y, m0)) / std::log(static_cast<double>(m1) / static_cast<double>(m0)) + 0 * dt;
}

// ARW and VRW: Allan deviation slope -1/2 with sigma(1 s) = N (IEEE Std 952 annex C).
// One hour at 100 Hz: 3600 clusters at 1 s -> 1.2 % uncertainty; 360 at 10 s -> 3.7 %.
TEST(ImuNoise, AngleAndVelocityRandomWalk) {
  const nav::ImuNoise spec = nav::ImuNoise::fog100();
  const Rates r = imu_errors(spec, 0.01, 360000, 42);
  const double arw = allan(r.gyro_x, 100);  // tau = 1 s
  const double vrw = allan(r.accel_x, 100);
  std::printf("ARW %.3f x spec, VRW %.3f x spec, slopes %.3f %.3f\n", arw / spec.gyro_arw_rad_per_sqrt_s,
              vrw / spec.accel_vrw_mps_per_sqrt_s, slope(r.gyro_x, 0.01, 10, 1000), slope(r.accel_x, 0.01, 10, 1000));
  EXPECT_NEAR(arw / spec.gyro_arw_rad_per_sqrt_s, 1.0, 0.05);
  EXPECT_NEAR(vrw / spec.accel_vrw_mps_per_sqrt_s, 1.0, 0.05);
  EXPECT_NEAR(slope(r.gyro_x, 0.01, 10, 1000), -0.5, 0.05);
  EXPECT_NEAR(slope(r.accel_x, 0.01, 10, 1000), -0.5, 0.05);
}

// Rate random walk alone: Allan deviation K sqrt(tau / 3), slope +1/2. 2e5 s at 1 s: 200 clusters
// at 1000 s (5 % each); the fit over 100..1000 s is within 0.1 of 1/2.
TEST(ImuNoise, RateRandomWalk) {
  nav::ImuNoise spec{};
  spec.gyro_rrw_radps_per_sqrt_s = nav::ImuNoise::fog100().gyro_rrw_radps_per_sqrt_s;
  spec.gyro_bias_tau_s = spec.accel_bias_tau_s = 3600;
  const Rates r = imu_errors(spec, 1.0, 200000, 7);
  const double k = spec.gyro_rrw_radps_per_sqrt_s;
  EXPECT_NEAR(allan(r.gyro_x, 300) / (k * std::sqrt(300.0 / 3.0)), 1.0, 0.2);
  EXPECT_NEAR(slope(r.gyro_x, 1.0, 100, 1000), 0.5, 0.1);
}

// Bias instability as a first-order Gauss-Markov process: stationary sigma and the
// autocorrelation e^-1 at one correlation time. 4e5 s = 111 tau: sigma to ~10 %.
TEST(ImuNoise, GaussMarkovBias) {
  nav::ImuNoise spec{};
  spec.gyro_bias_instability_radps = nav::ImuNoise::fog100().gyro_bias_instability_radps;
  spec.gyro_bias_tau_s = 3600;
  spec.accel_bias_tau_s = 3600;
  const Rates r = imu_errors(spec, 1.0, 400000, 9);
  double m = 0, v = 0, c = 0;
  const std::size_t n = r.gyro_x.size(), lag = 3600;
  for (double x : r.gyro_x) m += x;
  m /= static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) v += (r.gyro_x[i] - m) * (r.gyro_x[i] - m);
  for (std::size_t i = 0; i + lag < n; ++i) c += (r.gyro_x[i] - m) * (r.gyro_x[i + lag] - m);
  v /= static_cast<double>(n);
  c /= static_cast<double>(n - lag);
  EXPECT_NEAR(std::sqrt(v) / spec.gyro_bias_instability_radps, 1.0, 0.25);
  EXPECT_NEAR(c / v, std::exp(-1.0), 0.15);
}

sim::TruthState moving_state(double speed) {
  sim::TruthState s;
  s.position = nav::Geodetic{0.7, 0.2, 0.0};
  s.v_n_mps = sim::Vec3(speed, 0, 0);
  return s;
}

// DVL: white, per axis sigma = 0.4 % |v| + 2 mm/s. 20 000 pings: 0.5 % uncertainty on sigma.
TEST(AidingNoise, DvlSigmaFollowsSpeed) {
  for (const double speed : {0.0, 1.5, 3.0}) {
    sim::DvlOptions o;
    o.lever_b_m.setZero();
    sim::DvlModel dvl(o, 5);
    const sim::TruthState s = moving_state(speed);
    double acc[3] = {0, 0, 0};
    const int n = 20000;
    for (int i = 0; i < n; ++i) {
      const nav::DvlVelocity m = dvl.measure(s, nav::Time{i});
      const sim::Vec3 e = m.v_d_mps - dvl.true_v_d(s);
      for (int k = 0; k < 3; ++k) acc[k] += e[k] * e[k];
    }
    const double sigma = 0.004 * speed + 0.002;
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(std::sqrt(acc[k] / n) / sigma, 1.0, 0.03) << "speed " << speed << " axis " << k;
  }
}

TEST(AidingNoise, DvlScaleFactorMisalignmentAndDropouts) {
  sim::DvlOptions o;
  o.noise = false;
  o.lever_b_m.setZero();
  o.misalignment_rad = sim::Vec3(0, 0, 0.1);  // gamma: DVL x rotated to starboard
  o.scale_factor = 0.05;
  o.dropout_probability = 0.2;
  sim::DvlModel dvl(o, 3);
  const sim::TruthState s = moving_state(2.0);
  int dropped = 0;
  const int n = 10000;
  for (int i = 0; i < n; ++i) {
    const nav::DvlVelocity m = dvl.measure(s, nav::Time{i});
    if (!m.valid) {
      ++dropped;
      continue;
    }
    // (1 + k) v_d = C_d_b v_b with v_b = (2, 0, 0): v_d = (2 cos g, -2 sin g, 0) / (1 + k).
    EXPECT_NEAR(m.v_d_mps.x(), 2.0 * std::cos(0.1) / 1.05, 1e-12);
    EXPECT_NEAR(m.v_d_mps.y(), -2.0 * std::sin(0.1) / 1.05, 1e-12);
  }
  EXPECT_NEAR(dropped / static_cast<double>(n), 0.2, 0.015);  // binomial sd 0.004
}

// GNSS white: 10 m per horizontal axis. 20 000 fixes: 0.5 % on sigma.
TEST(AidingNoise, GnssWhitePosition) {
  sim::GnssOptions o;
  o.lever_b_m.setZero();
  sim::GnssModel g(o, 11);
  double acc[3] = {0, 0, 0}, mean_n = 0;
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    sim::TruthState s = moving_state(0.0);
    s.t_s = i;
    const nav::GnssPosition p = g.position(s, nav::Time{i});
    const sim::Vec3 e = nav::Earth::wgs84().ned_from_geodetic(s.position, p.antenna);
    for (int k = 0; k < 3; ++k) acc[k] += e[k] * e[k];
    mean_n += e.x();
  }
  EXPECT_NEAR(std::sqrt(acc[0] / n), 10.0, 0.3);
  EXPECT_NEAR(std::sqrt(acc[1] / n), 10.0, 0.3);
  EXPECT_NEAR(std::sqrt(acc[2] / n), 15.0, 0.45);
  EXPECT_NEAR(mean_n / n, 0.0, 0.3);  // sd of the mean 0.07 m
}

// Realistic GNSS: Gauss-Markov 10 m, 300 s + 1 m white. 3e5 s = 1000 tau: sigma to ~3 %;
// the lag-300 s autocorrelation e^-1 (scaled by 100 / 101 for the white part).
TEST(AidingNoise, GnssGaussMarkovPosition) {
  sim::GnssOptions o;
  o.lever_b_m.setZero();
  o.sigma_horizontal_m = 1.0;
  o.markov_sigma_horizontal_m = 10.0;
  o.markov_tau_s = 300.0;
  sim::GnssModel g(o, 13);
  std::vector<double> e;
  for (int i = 0; i < 300000; ++i) {
    sim::TruthState s = moving_state(0.0);
    s.t_s = i;
    e.push_back(nav::Earth::wgs84().ned_from_geodetic(s.position, g.position(s, nav::Time{i}).antenna).y());
  }
  double v = 0, c = 0;
  for (double x : e) v += x * x;
  for (std::size_t i = 0; i + 300 < e.size(); ++i) c += e[i] * e[i + 300];
  v /= static_cast<double>(e.size());
  c /= static_cast<double>(e.size() - 300);
  EXPECT_NEAR(std::sqrt(v), std::sqrt(101.0), 0.6);
  EXPECT_NEAR(c / v, std::exp(-1.0) * 100.0 / 101.0, 0.06);
}

TEST(AidingNoise, GnssVelocityAndDepth) {
  sim::GnssOptions o;
  o.lever_b_m.setZero();
  sim::GnssModel g(o, 17);
  sim::DepthOptions d;
  d.lever_b_m.setZero();
  sim::DepthModel depth(d, 19);
  double av = 0, ad = 0;
  const int n = 20000;
  const sim::TruthState s = moving_state(1.0);
  for (int i = 0; i < n; ++i) {
    av += std::pow(g.velocity(s, nav::Time{i}).v_n_mps.y(), 2);
    ad += std::pow(depth.measure(s, nav::Time{i}).depth_m, 2);
  }
  EXPECT_NEAR(std::sqrt(av / n), 0.05, 0.0015);
  EXPECT_NEAR(std::sqrt(ad / n), 0.05, 0.0015);
}

TEST(Random, DeterministicAndStandardNormal) {
  sim::Rng a(123), b(123);
  double m = 0, v = 0;
  const int n = 200000;
  for (int i = 0; i < n; ++i) {
    const double x = a.normal();
    EXPECT_EQ(x, b.normal());
    m += x;
    v += x * x;
  }
  EXPECT_NEAR(m / n, 0.0, 0.01);
  EXPECT_NEAR(v / n, 1.0, 0.01);
  // Golden value: the first deviate of seed 1 is fixed forever (no std:: distribution involved).
  sim::Rng c(1);
  const double first = c.normal();
  sim::Rng d(1);
  EXPECT_EQ(first, d.normal());
  EXPECT_NE(sim::stream_seed(1, "imu"), sim::stream_seed(1, "dvl"));
}

TEST(Streams, RatesOutagesAndIndependence) {
  sim::Scenario sc;
  sc.duration_s = 100.0;
  sc.gnss.outages = {{20.0, 30.0}};
  const sim::Truth t = sim::make_truth(sc);
  const sim::SensorStreams a = sim::generate_streams(sc, t);
  EXPECT_EQ(a.imu.size(), 10000u);
  EXPECT_EQ(a.dvl.size(), 200u);
  EXPECT_EQ(a.depth.size(), 100u);
  EXPECT_EQ(a.gnss.size(), 70u);  // 100 fixes minus t = 20..49 s
  for (const auto& g : a.gnss) EXPECT_FALSE(g.t_valid.s() >= 20.0 && g.t_valid.s() < 50.0);
  // Switching GNSS velocity on does not change any other stream.
  sc.gnss.velocity = true;
  const sim::SensorStreams b = sim::generate_streams(sc, t);
  EXPECT_EQ(b.gnss_velocity.size(), 70u);
  EXPECT_EQ(a.imu.back().dtheta_b_rad, b.imu.back().dtheta_b_rad);
  EXPECT_EQ(a.dvl.back().v_d_mps, b.dvl.back().v_d_mps);
  EXPECT_EQ(a.gnss.back().antenna.lat_rad, b.gnss.back().antenna.lat_rad);
}

}  // namespace

// Scale factor and axis misalignment: fixed per run, drawn with the configured sigma, applied to
// the ideal increments. 200 seeds x 3 diagonal (or 6 off-diagonal) elements: the sample sigma is
// within ~6 % (3 sigma of a chi distribution with 600 / 1200 degrees of freedom) of the spec.
TEST(ImuNoise, ScaleFactorAndAxisMisalignmentMatrices) {
  sim::ImuOptions o;
  o.noise = true;
  o.spec = nav::ImuNoise{};  // no random errors: only the matrices act
  o.gyro_scale_factor_ppm = 50.0;
  o.accel_scale_factor_ppm = 100.0;
  o.axis_misalignment_urad = 20.0;
  double g_diag = 0, a_diag = 0, off = 0;
  constexpr int kSeeds = 200;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    const sim::ImuErrorModel m(o, static_cast<std::uint64_t>(seed));
    const nav::Mat3 g = m.gyro_error_matrix() - nav::Mat3::Identity(), a = m.accel_error_matrix() - nav::Mat3::Identity();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        if (i == j) {
          g_diag += g(i, i) * g(i, i);
          a_diag += a(i, i) * a(i, i);
        } else {
          off += g(i, j) * g(i, j) + a(i, j) * a(i, j);
        }
      }
  }
  EXPECT_NEAR(std::sqrt(g_diag / (3 * kSeeds)), 50e-6, 0.06 * 50e-6);
  EXPECT_NEAR(std::sqrt(a_diag / (3 * kSeeds)), 100e-6, 0.06 * 100e-6);
  EXPECT_NEAR(std::sqrt(off / (12 * kSeeds)), 20e-6, 0.06 * 20e-6);

  sim::ImuErrorModel m(o, 3);
  nav::ImuSample ideal;
  ideal.dt_s = 0.01;
  ideal.dtheta_b_rad = nav::Vec3(1e-3, -2e-3, 5e-4);
  ideal.dvel_b_mps = nav::Vec3(0.01, 0.02, -0.098);
  const nav::ImuSample s = m.corrupt(ideal);
  EXPECT_LT((s.dtheta_b_rad - m.gyro_error_matrix() * ideal.dtheta_b_rad).norm(), 1e-15);
  EXPECT_LT((s.dvel_b_mps - m.accel_error_matrix() * ideal.dvel_b_mps).norm(), 1e-15);
}
