// SPDX-License-Identifier: Apache-2.0
// Trajectory generator and truth: lengths and speeds, smoothness, and the consistency of the
// analytic derivatives with the integrated position (checked by finite differences).
#include <gtest/gtest.h>

#include <cmath>

#include "nav/rotation.hpp"
#include "sim/builtin_trajectories.hpp"
#include "sim/sensor_streams.hpp"
#include "sim/smooth_step.hpp"
#include "sim/truth.hpp"
#include "sim/waves.hpp"

namespace {

sim::Truth calm_truth(const std::string& name, double lat = 43.5, double lon = 10.2) {
  sim::Scenario sc;
  sc.trajectory.name = name;
  sc.waves.enabled = false;
  sc.start.lat_deg = lat;
  sc.start.lon_deg = lon;
  return sim::make_truth(sc);
}

TEST(SmoothStep, SymmetryAndDerivatives) {
  for (double x = 0.01; x < 1.0; x += 0.01) {
    const sim::SmoothStep a = sim::smooth_step(x), b = sim::smooth_step(1.0 - x);
    EXPECT_NEAR(a.value + b.value, 1.0, 1e-15);
    const double h = 1e-5;
    const sim::SmoothStep p = sim::smooth_step(x + h), m = sim::smooth_step(x - h);
    EXPECT_NEAR(a.d1, (p.value - m.value) / (2 * h), 1e-7 * (1 + std::abs(a.d1)));
    EXPECT_NEAR(a.d2, (p.d1 - m.d1) / (2 * h), 1e-6 * (1 + std::abs(a.d2)));
  }
  EXPECT_EQ(sim::smooth_step(0.0).value, 0.0);
  EXPECT_EQ(sim::smooth_step(1.0).value, 1.0);
}

class Builtin : public ::testing::TestWithParam<const char*> {};

// The paper: same length (~2400 m), same speed (3 kn ~ 1.5 m/s); the shapes come back to their
// initial heading (snake and figure-eight) or turn once around (rectangle).
TEST_P(Builtin, LengthSpeedDuration) {
  const sim::Truth t = calm_truth(GetParam());
  EXPECT_NEAR(t.trajectory().length_m(), 2400.0, 1.0);
  EXPECT_GT(t.duration_s(), 1550.0);
  EXPECT_LT(t.duration_s(), 1700.0);
  double max_speed = 0, path = 0;
  sim::TruthState prev = t.at(0.0);
  for (double s = 1.0; s <= t.duration_s(); s += 1.0) {
    const sim::TruthState now = t.at(s);
    max_speed = std::max(max_speed, now.v_n_mps.head<2>().norm());
    path += nav::Earth::wgs84().ned_from_geodetic(prev.position, now.position).head<2>().norm();
    prev = now;
  }
  EXPECT_NEAR(max_speed, 1.5, 1e-9);
  EXPECT_NEAR(path, 2400.0, 2.0);  // chords of 1 s arcs of radius >= 50 m: shorter by < 1e-4
  double turned = 0;
  for (const sim::Segment& s : t.trajectory().segments()) turned += s.heading_change_rad();
  const double expected = std::string(GetParam()) == "traj02" ? 2 * M_PI : 0.0;
  EXPECT_NEAR(turned, expected, 1e-9);
}

// Smoothness across every segment boundary: the n-th finite difference of w_ib_b and f_b over a
// window around the boundary must scale as h^n when the step h halves (a jump in the function
// or in one of its first n-1 derivatives would make it scale as h^0 ... h^(n-1)). Ratios within
// 15 % of 2^n; windows where the difference is at round-off level (< 1e-13) are skipped.
TEST_P(Builtin, RatesAndSpecificForceSmoothAcrossSegments) {
  const sim::Truth t = calm_truth(GetParam());
  double start = 0.0;
  int checked = 0;
  for (const sim::Segment& seg : t.trajectory().segments()) {
    start += seg.duration_s;
    for (int order = 1; order <= 3; ++order) {
      double diff[2] = {0, 0};
      for (int k = 0; k < 2; ++k) {
        const double h = 0.02 / (1 << k);
        std::vector<Eigen::Matrix<double, 6, 1>> v;
        for (int j = -4; j <= 4; ++j) {
          sim::Vec3 w, f;
          t.rate_and_force(start + j * h, w, f);
          Eigen::Matrix<double, 6, 1> x;
          x << w * 1e3, f;  // rad/s scaled so both count
          v.push_back(x);
        }
        for (int n = 0; n < order; ++n)
          for (std::size_t i = 0; i + 1 < v.size() - static_cast<std::size_t>(n); ++i) v[i] = v[i + 1] - v[i];
        for (std::size_t i = 0; i + static_cast<std::size_t>(order) < v.size(); ++i)
          diff[k] = std::max(diff[k], v[i].cwiseAbs().maxCoeff());
      }
      if (diff[0] < 1e-13) continue;
      ++checked;
      EXPECT_GT(diff[0] / diff[1], 0.85 * (1 << order)) << GetParam() << " boundary at " << start << " s, order " << order;
    }
  }
  EXPECT_GT(checked, 3);
}

// Analytic derivatives against finite differences of the integrated truth (with waves).
TEST_P(Builtin, DerivativesConsistentWithPosition) {
  sim::Scenario sc;
  sc.trajectory.name = GetParam();
  const sim::Truth t = sim::make_truth(sc);
  const nav::Earth& e = nav::Earth::wgs84();
  const double h = 1e-3;  // position round-off ~1e-9 m / 2h = 5e-7 m/s; truncation h^2 |a''| / 6 < 1e-6
  for (double s = 5.0; s < t.duration_s(); s += 37.3) {
    const sim::TruthState a = t.at(s - h), b = t.at(s + h), c = t.at(s);
    const sim::Vec3 v_fd = e.ned_from_geodetic(a.position, b.position) / (2 * h);
    EXPECT_LT((v_fd - c.v_n_mps).norm(), 2e-5) << "t=" << s;
    EXPECT_LT(((b.v_n_mps - a.v_n_mps) / (2 * h) - c.a_n_mps2).norm(), 1e-6) << "t=" << s;
    // Attitude: a finer step (the central difference is off by ~h^2 |w''| / 6, |w''| ~ 3 rad/s^3).
    const double ha = 1e-4;
    const nav::Quat dq(t.at(s - ha).C_n_b.transpose() * t.at(s + ha).C_n_b);
    EXPECT_LT((nav::rotvec_from_quat(dq) / (2 * ha) - c.w_nb_b_radps).norm(), 1e-8) << "t=" << s;
  }
}

INSTANTIATE_TEST_SUITE_P(Shapes, Builtin, ::testing::Values("traj01", "traj02", "traj03"));

TEST(Trajectory, EulerConventionMatchesNav) {
  for (double r : {-0.3, 0.1}) {
    for (double p : {-0.2, 0.4}) {
      for (double y : {-2.0, 0.5, 3.0}) {
        EXPECT_LT((sim::sim_dcm_from_euler(r, p, y) - nav::dcm_from_euler(r, p, y)).norm(), 1e-15);
      }
    }
  }
}

TEST(Trajectory, StationaryHasOnlyEarthRateAndGravity) {
  sim::Scenario sc;
  sc.trajectory.name = "stationary";
  sc.waves.enabled = false;
  sc.start.lat_deg = -33.0;
  const sim::Truth t = sim::make_truth(sc);
  const sim::TruthState s = t.at(100.0);
  const nav::Earth& e = nav::Earth::wgs84();
  EXPECT_LT((s.w_ib_b_radps - e.omega_ie_n(s.position.lat_rad)).norm(), 1e-15);
  EXPECT_LT((s.f_b_mps2 + e.gravity_n(s.position.lat_rad, s.position.h_m)).norm(), 1e-12);
}

TEST(Trajectory, PerturbationIsSeededAndBounded) {
  sim::TrajectoryOptions o;
  o.name = "traj01";
  o.perturb_fraction = 0.1;
  sim::Rng r1(5), r2(5), r3(6);
  const double l1 = sim::make_trajectory(o, &r1).length_m(), l2 = sim::make_trajectory(o, &r2).length_m();
  const double l3 = sim::make_trajectory(o, &r3).length_m();
  EXPECT_EQ(l1, l2);
  EXPECT_NE(l1, l3);
  EXPECT_NEAR(l1, 2400.0, 600.0);
}

TEST(Trajectory, AntimeridianLongitudeWraps) {
  const sim::Truth t = calm_truth("straight", 10.0, 179.99);
  sim::Scenario sc;
  // Heading east along a 2400 m line from 179.99 E crosses 180 (about 0.022 deg of longitude).
  sc.trajectory.name = "straight";
  sc.waves.enabled = false;
  sc.start = {10.0, 179.99, 0.0, 90.0};
  const sim::Truth te = sim::make_truth(sc);
  const sim::TruthState end = te.at(te.duration_s());
  EXPECT_LT(end.position.lon_rad, 0.0);
  EXPECT_GT(end.position.lon_rad * 180 / M_PI, -179.995);
  EXPECT_NEAR(nav::Earth::wgs84().ned_from_geodetic(te.at(0).position, end.position).y(), 2400.0, 0.01);
  EXPECT_GT(t.duration_s(), 0.0);
}

TEST(Waves, SpectrumAndSynthesis) {
  // JONSWAP integrates to Hs^2 / 16 (the spectrum's zeroth moment).
  double m0 = 0;
  for (double w = 0.05; w < 20.0; w += 1e-4) m0 += sim::Waves::jonswap(w, 1.0, 6.0, 3.3) * 1e-4;
  EXPECT_NEAR(4 * std::sqrt(m0), 1.0, 0.03);  // the gamma normalisation is a fit (DNV: good to ~2 %)
  sim::WaveOptions o;
  sim::Rng rng(3);
  const sim::Waves w(o, rng);
  EXPECT_NEAR(w.synthesised_hs_m(), o.significant_height_m, 0.1 * o.significant_height_m);
  // Derivatives of the analytic sum against finite differences.
  const double h = 1e-4;
  for (double t = 0; t < 60; t += 3.7) {
    const sim::WaveMotion a = w.motion(t - h), b = w.motion(t + h), c = w.motion(t);
    EXPECT_NEAR((b.heave - a.heave) / (2 * h), c.heave_rate, 1e-7);
    EXPECT_NEAR((b.roll_rate - a.roll_rate) / (2 * h), c.roll_accel, 1e-7);
    EXPECT_NEAR((b.pitch - a.pitch) / (2 * h), c.pitch_rate, 1e-7);
  }
}

TEST(Waves, MediumCalmSeaAmplitudes) {
  sim::WaveOptions o;
  sim::Rng rng(11);
  const sim::Waves w(o, rng);
  double roll2 = 0, pitch2 = 0, heave2 = 0;
  int n = 0;
  for (double t = 0; t < 3600; t += 0.1, ++n) {
    const sim::WaveMotion m = w.motion(t);
    roll2 += m.roll * m.roll;
    pitch2 += m.pitch * m.pitch;
    heave2 += m.heave * m.heave;
  }
  const double deg = 180 / M_PI;
  // Hs 0.5 m, Tp 5 s: heave rms Hs/4 ~ 0.12 m; roll a few degrees at most.
  EXPECT_NEAR(std::sqrt(heave2 / n), 0.125, 0.03);
  EXPECT_GT(std::sqrt(roll2 / n) * deg, 0.3);
  EXPECT_LT(std::sqrt(roll2 / n) * deg, 3.0);
  EXPECT_LT(std::sqrt(pitch2 / n) * deg, 2.0);
}

}  // namespace

TEST(Trajectory, FigureEightThenTransitIsTheEightPlusAStraightLeg) {
  sim::TrajectoryOptions o;
  o.name = "traj03-transit";
  o.length_m = 6000.0;
  const sim::Trajectory t = sim::make_trajectory(o, nullptr);
  EXPECT_NEAR(t.length_m(), 6000.0, 1.0);
  o.name = "traj03";
  o.length_m = 2400.0;
  const sim::Trajectory eight = sim::make_trajectory(o, nullptr);
  // The calibration part is the paper's figure-eight: the transit adds only straight running at
  // the cruise speed (3600 m at 1.5 m/s = 2400 s).
  EXPECT_NEAR(t.duration_s() - eight.duration_s(), 3600.0 / o.speed_mps, 1.0);
  o.name = "traj03-transit";
  o.length_m = 2000.0;  // too short for the eight
  EXPECT_THROW(sim::make_trajectory(o, nullptr), std::invalid_argument);
}
