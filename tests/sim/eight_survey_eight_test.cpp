// SPDX-License-Identifier: Apache-2.0
// traj03x2, the calibration twice on one recording: traj03's figure-eight, an hour of survey
// lines, the same figure-eight again. Its length and duration, both eights (the same shape as
// traj03, each closing on itself), the survey's geometry, and a continuous truth throughout.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "sim/builtin_trajectories.hpp"
#include "sim/scenario.hpp"
#include "sim/sensor_streams.hpp"
#include "sim/truth.hpp"

namespace {

constexpr double kPi = 3.14159265358979323846;

sim::Truth calm_truth(const std::string& name) {
  sim::Scenario sc;
  sc.trajectory.name = name;
  sc.waves.enabled = false;
  return sim::make_truth(sc);
}

sim::Vec3 ned(const sim::TruthState& from, const sim::TruthState& to) {
  return nav::Earth::wgs84().ned_from_geodetic(from.position, to.position);
}

double wrap_rad(double a) { return std::remainder(a, 2 * kPi); }

struct EightSurveyEight : ::testing::Test {
  // Both built once: integrating the 1.9 h truth is the expensive part.
  static const sim::Truth& x2() {
    static const sim::Truth t = calm_truth("traj03x2");
    return t;
  }
  static const sim::Truth& eight() {
    static const sim::Truth t = calm_truth("traj03");
    return t;
  }
  static double accel_s() { return sim::TrajectoryOptions{}.accel_time_s; }
  /// traj03x2's second eight starts where the survey ends: after traj03 without its stop and 1 h.
  static double second_eight_start_s() { return eight().duration_s() - accel_s() + 3600.0; }
};

TEST_F(EightSurveyEight, LengthAndDuration) {
  const double eight_m = eight().trajectory().length_m();
  const double start_stop_m = sim::TrajectoryOptions{}.speed_mps * accel_s() / 2;
  ASSERT_NEAR(eight_m, 2400.0, 1.0);
  // Two eights without the stop of the first and the start of the second, 5400 m of survey.
  EXPECT_NEAR(x2().trajectory().length_m(), 2 * eight_m - 2 * start_stop_m + 3600.0 * 1.5, 1e-6);
  EXPECT_NEAR(x2().duration_s(), 2 * eight().duration_s() - 2 * accel_s() + 3600.0, 1e-6);
  EXPECT_GT(x2().duration_s(), 6700.0);
  EXPECT_LT(x2().duration_s(), 7000.0);
  // Accepted by name wherever a scenario's trajectory is resolved.
  const auto& names = sim::builtin_trajectory_names();
  EXPECT_NE(std::find(names.begin(), names.end(), "traj03x2"), names.end());
  sim::Scenario sc;
  sc.trajectory.name = "traj03x2";
  EXPECT_NO_THROW(sim::validate(sc));
}

TEST_F(EightSurveyEight, TurnsOfBothEightsAndTheSurvey) {
  int turns270 = 0, turns180 = 0, other = 0;
  double turned = 0;
  for (const sim::Segment& s : x2().trajectory().segments()) {
    if (s.kind != "turn") continue;
    const double deg = std::abs(s.heading_change_rad()) * 180 / kPi;
    turned += s.heading_change_rad();
    if (std::abs(deg - 270) < 1e-9) ++turns270;
    else if (std::abs(deg - 180) < 1e-9) ++turns180;
    else ++other;
  }
  EXPECT_EQ(turns270, 8);  // traj03 is two eights of two 270-degree turns each, twice
  EXPECT_EQ(turns180, 4);  // five survey lines
  EXPECT_EQ(other, 0);
  EXPECT_NEAR(turned, 0.0, 1e-9);
}

// The first eight is traj03 itself up to traj03's stop; the second has traj03's shape, from
// wherever the survey ends, and both close on themselves.
TEST_F(EightSurveyEight, BothEightsHaveTraj03sShape) {
  const double a = accel_s(), end_eight = eight().duration_s() - a;
  const double t2 = second_eight_start_s() - a;  // traj03's time t maps to t2 + t in the second
  double worst1 = 0, worst2 = 0, worst_heading = 0;
  for (double t = a; t <= end_eight; t += 5.0) {
    worst1 = std::max(worst1, ned(eight().at(t), x2().at(t)).norm());
    // The second eight's displacement from its own start against traj03's from its start.
    const sim::Vec3 d_ref = ned(eight().at(a), eight().at(t));
    const sim::Vec3 d_x2 = ned(x2().at(t2 + a), x2().at(t2 + t));
    worst2 = std::max(worst2, (d_ref - d_x2).norm());
    worst_heading = std::max(worst_heading, std::abs(wrap_rad(eight().at(t).rpy_rad.z() - x2().at(t2 + t).rpy_rad.z())));
  }
  EXPECT_LT(worst1, 1e-6);
  EXPECT_LT(worst2, 0.05);  // the same segments a few km away: only the Earth's curvature differs
  EXPECT_LT(worst_heading, 1e-9);
  // Each eight comes back on the heading it began with, near where it began (the blended turns
  // leave traj03's eight open by some tens of metres), having turned 4 x 270 degrees.
  for (const double t0 : {0.0, t2}) {
    EXPECT_NEAR(wrap_rad(x2().at(t0 + a).rpy_rad.z() - x2().at(t0 + end_eight).rpy_rad.z()), 0.0, 1e-9);
    EXPECT_LT(ned(x2().at(t0 + a), x2().at(t0 + end_eight)).norm(), 60.0);
    double t = 0;
    int turns270 = 0;
    for (const sim::Segment& s : x2().trajectory().segments()) {
      if (t >= t0 && t < t0 + end_eight && std::abs(std::abs(s.heading_change_rad()) - 1.5 * kPi) < 1e-9) ++turns270;
      t += s.duration_s;
    }
    EXPECT_EQ(turns270, 4) << "eight starting at " << t0 << " s";
  }
  // An hour apart: the second eight starts after the hour of survey.
  EXPECT_NEAR(t2 + a - end_eight, 3600.0, 1e-6);
}

TEST_F(EightSurveyEight, SurveyLinesAreParallelAndSpaced) {
  const double s0 = eight().duration_s() - accel_s();
  std::vector<const sim::Segment*> legs;
  double t = 0, first_leg_t = -1;
  for (const sim::Segment& s : x2().trajectory().segments()) {
    if (t >= s0 - 1e-9 && t < s0 + 3600.0 - 1e-9) {
      if (s.kind == "straight") {
        if (first_leg_t < 0) first_leg_t = t;
        legs.push_back(&s);
      }
    }
    t += s.duration_s;
  }
  ASSERT_EQ(legs.size(), 5u);
  EXPECT_NEAR(first_leg_t, s0, 1e-9);
  const double leg_s = legs[0]->duration_s;
  EXPECT_GT(leg_s * 1.5, 900.0);  // ~940 m lines
  // Consecutive lines on reciprocal headings, 100 m apart across the line (the 50 m turns' diameter;
  // the yaw-rate blends widen them by centimetres).
  const double turn_s = 50.0 * kPi / 1.5 + 10.0;
  for (int i = 0; i + 1 < 5; ++i) {
    const double m0 = s0 + i * (leg_s + turn_s) + 0.5 * leg_s, m1 = m0 + leg_s + turn_s;
    const sim::TruthState p = x2().at(m0), q = x2().at(m1);
    EXPECT_NEAR(std::abs(wrap_rad(p.rpy_rad.z() - q.rpy_rad.z())), kPi, 1e-9);
    const double psi = p.rpy_rad.z();
    const sim::Vec3 d = ned(p, q);
    EXPECT_NEAR(std::abs(-std::sin(psi) * d.x() + std::cos(psi) * d.y()), 100.0, 0.5) << "lines " << i << ", " << i + 1;
  }
}

// Sampled at 0.5 s, the position moves by speed x dt, the velocity and the heading change by at
// most what the largest acceleration and yaw rate allow: no jump anywhere, in particular where
// the eights and the survey join.
TEST_F(EightSurveyEight, ContinuousPositionVelocityHeading) {
  const double dt = 0.5;
  sim::TruthState prev = x2().at(0.0);
  double worst_step = 0, worst_dv = 0, worst_dpsi = 0;
  for (double t = dt; t <= x2().duration_s() + 1e-9; t += dt) {
    const sim::TruthState now = x2().at(t);
    worst_step = std::max(worst_step, ned(prev, now).norm() - 1.5 * dt);
    worst_dv = std::max(worst_dv, (now.v_n_mps - prev.v_n_mps).norm());
    worst_dpsi = std::max(worst_dpsi, std::abs(wrap_rad(now.rpy_rad.z() - prev.rpy_rad.z())));
    prev = now;
  }
  EXPECT_LT(worst_step, 1e-6);
  // Start-up and stop: 1.5 m/s in 30 s, the smooth step's peak slope twice the mean (0.1 m/s^2);
  // turns: at most 1.5 m/s x 1.5 m/s / 50 m (the survey's; the eight's radius is ~85 m).
  EXPECT_LT(worst_dv, 0.06);
  EXPECT_LT(worst_dpsi, 0.5 * 1.5 / 50.0 + 1e-9);
  // At every segment boundary speed and yaw rate agree from both sides.
  double b = 0;
  for (const sim::Segment& s : x2().trajectory().segments()) {
    b += s.duration_s;
    const sim::HorizontalKinematics l = x2().trajectory().kinematics(b - 1e-7), r = x2().trajectory().kinematics(b + 1e-7);
    EXPECT_NEAR(l.speed_mps, r.speed_mps, 1e-6) << "boundary at " << b << " s";
    EXPECT_NEAR(l.yaw_rate_radps, r.yaw_rate_radps, 1e-6) << "boundary at " << b << " s";
  }
  EXPECT_NEAR(x2().at(x2().duration_s()).v_n_mps.norm(), 0.0, 1e-9);
}

}  // namespace
