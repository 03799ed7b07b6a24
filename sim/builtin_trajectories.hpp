// SPDX-License-Identifier: Apache-2.0
// The paper's calibration trajectories (section 3.4, figure 6) and two test trajectories.
// All start and end at rest (smooth acceleration to the cruise speed and back) so the first
// and last IMU samples are smooth too. Built-in shapes are scaled to the requested length.
//   traj01  snake: lead-in, right 90, four legs joined by alternating 180-degree turns, right 90
//   traj02  rectangle (2:1), four right 90-degree turns, back to the start corner
//   traj03  figure-eight, twice: right 270, crossing leg, left 270 (legs equal to the radius so
//           each eight closes on itself)
//   traj03-transit  the 2400 m figure-eight, then a straight transit to length_m
//   traj03x2  traj03's figure-eight (length_m), an hour of survey lines (five parallel legs, 100 m
//             apart, alternating 180-degree turns), then the same figure-eight again
//   straight  accelerate, straight line, decelerate
//   stationary  at rest for the requested duration
//   mission  calibration, dive, survey, ascent (sim/mission.hpp; built by make_truth from the
//            scenario's [mission] and [seabed], not by make_trajectory)
#pragma once
#include <string>
#include <vector>

#include "sim/random.hpp"
#include "sim/trajectory.hpp"

namespace sim {

struct TrajectoryOptions {
  std::string name = "traj03";
  double speed_mps = 1.5;        ///< cruise speed (3 kn)
  double length_m = 2400.0;      ///< total path length (straight: line length)
  double turn_radius_m = 0.0;    ///< 0 = shape default (snake 50 m, rectangle 30 m, eight: from length)
  double turn_blend_s = 10.0;    ///< yaw-rate entry / exit time of every turn
  double accel_time_s = 30.0;    ///< start-up and stop duration
  double stationary_s = 600.0;   ///< duration of the `stationary` trajectory
  /// Monte Carlo set 2: every leg length and radius multiplied by (1 + perturb * N(0,1)),
  /// clipped to [0.5, 1.5]; 0 = nominal geometry.
  double perturb_fraction = 0.0;
};

/// Names accepted by make_trajectory.
const std::vector<std::string>& builtin_trajectory_names();

/// Builds a built-in trajectory; `rng` is used only when perturb_fraction > 0.
/// Throws std::invalid_argument for an unknown name or impossible geometry.
Trajectory make_trajectory(const TrajectoryOptions& opt, Rng* rng = nullptr);

}  // namespace sim
