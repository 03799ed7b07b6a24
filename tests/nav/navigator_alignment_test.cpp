// SPDX-License-Identifier: Apache-2.0
// The Navigator's alignment phases end to end: moored self-alignment (Coarse -> Fine ->
// Navigating) and in-motion alignment from GNSS, each reaching an attitude inside the sigma
// it reports.
#include <gtest/gtest.h>

#include "nav/eskf.hpp"
#include "simple_scenario.hpp"

using namespace nav;
using namespace navtest;

TEST(NavigatorAlignment, MooredSelfAlignmentReachesNavigatingWithinItsSigma) {
  SimpleScenario sc;
  sc.speed_mps = 0.0;
  sc.turn_rate_radps = 0.0;
  sc.start_yaw_rad = 2.5;
  NavigatorConfig cfg = simple_config(sc);
  SimpleGenerator gen(sc, cfg.imu, 21);
  Navigator nav(cfg);
  // The operator's approximate position (100 m off): only latitude matters for gyrocompassing.
  nav.start_alignment(gen.truth().t, Earth::wgs84().displace(sc.start, Vec3(100, -50, 0)));
  EXPECT_EQ(nav.solution().phase, AlignPhase::Coarse);
  DvlVelocity d;
  d.t_valid = gen.truth().t;
  EXPECT_EQ(nav.update(d).status, UpdateStatus::RejectedNotReady);  // no filter yet
  double t_fine = -1, t_nav = -1;
  for (int k = 1; k <= 60000 && t_nav < 0; ++k) {
    ASSERT_EQ(nav.propagate(gen.step()), StepStatus::Ok);
    const double t = k * sc.dt_s;
    if (t_fine < 0 && nav.solution().phase == AlignPhase::Fine) t_fine = t;
    if (t_nav < 0 && nav.solution().phase == AlignPhase::Navigating) t_nav = t;
  }
  // Coarse ends after AlignmentConfig::coarse_duration_s (300 s); with the FOG-100 the
  // gyrocompass heading sigma is ~0.1 deg there (below the 0.2 deg fine threshold).
  EXPECT_NEAR(t_fine, cfg.alignment.coarse_duration_s, 0.02);
  ASSERT_GT(t_nav, 0.0);
  const Solution& s = nav.solution();
  const auto e = nav_error(gen.truth(), nav.filter().nominal());
  EXPECT_LT(std::fabs(e(8)), 3.0 * s.sigma_attitude_rad.z()) << "heading error " << e(8) * kRadToDeg << " deg";
  EXPECT_LT(std::fabs(e(6)), 3.0 * s.sigma_attitude_rad.x());
  EXPECT_LT(std::fabs(e(7)), 3.0 * s.sigma_attitude_rad.y());
  EXPECT_LT(s.sigma_attitude_rad.z(), cfg.alignment.fine_attitude_sigma_rad);
  EXPECT_GT(s.counters.count(MeasurementKind::ZeroVelocity, UpdateStatus::Accepted), 0u);
}

TEST(NavigatorAlignment, InMotionAlignmentFromGnssConvergesInTurns) {
  SimpleScenario sc;  // circling at 1.5 m/s, one turn per 5 min
  NavigatorConfig cfg = simple_config(sc);
  cfg.alignment.moving_speed_mps = 0.8;
  SimpleGenerator gen(sc, cfg.imu, 22);
  Navigator nav(cfg);
  nav.start_alignment(gen.truth().t, sc.start);
  bool reached = false;
  for (int k = 1; k <= 90000 && !reached; ++k) {
    ASSERT_EQ(nav.propagate(gen.step()), StepStatus::Ok);
    if (k % 20 == 0) {
      // GNSS Doppler velocity of the antenna at 5 Hz, 5 cm/s.
      GnssVelocity v;
      v.t_valid = gen.truth().t;
      const Earth& e = Earth::wgs84();
      const NavState& tr = gen.truth();
      const Vec3 w_in = e.omega_ie_n(tr.position.lat_rad) + e.omega_en_n(tr.position.lat_rad, tr.position.h_m, tr.v_n_mps);
      const Vec3 w_nb = gen.truth_rate_b() - tr.q_n_b.conjugate() * w_in;
      v.v_n_mps = tr.v_n_mps + tr.q_n_b * w_nb.cross(sc.gnss_lever_b_m) + gen.gauss3(0.05);
      v.sigma_ned_mps = Vec3::Constant(0.05);
      nav.update(v);
    }
    if (k % 100 == 0) nav.update(gen.gnss());
    reached = nav.solution().phase == AlignPhase::Navigating;
  }
  ASSERT_TRUE(reached) << "phase " << to_string(nav.solution().phase) << " heading sigma "
                       << nav.solution().sigma_attitude_rad.z() * kRadToDeg << " deg";
  const auto err = nav_error(gen.truth(), nav.filter().nominal());
  EXPECT_LT(std::fabs(err(8)), 3.0 * nav.solution().sigma_attitude_rad.z()) << err(8) * kRadToDeg;
}
