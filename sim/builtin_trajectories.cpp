// SPDX-License-Identifier: Apache-2.0
#include "sim/builtin_trajectories.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace sim {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Builder {
  const TrajectoryOptions& opt;
  Rng* rng;
  std::vector<Segment> segs;

  double perturb(double x) {
    if (opt.perturb_fraction <= 0.0 || rng == nullptr) return x;
    return x * std::clamp(1.0 + opt.perturb_fraction * rng->normal(), 0.5, 1.5);
  }
  void start() { segs.push_back(speed_change(0.0, opt.speed_mps, opt.accel_time_s)); }
  void stop() { segs.push_back(speed_change(opt.speed_mps, 0.0, opt.accel_time_s)); }
  void leg(double length_m) { segs.push_back(straight(perturb(length_m), opt.speed_mps)); }
  void arc(double angle_deg, double radius_m) {
    segs.push_back(turn(angle_deg * kPi / 180.0, perturb(radius_m), opt.speed_mps, opt.turn_blend_s));
  }
  /// Length of the start + stop segments and of a turn (R |angle| + u * blend, see trajectory.hpp).
  double start_stop_m() const { return opt.speed_mps * opt.accel_time_s; }
  double turn_m(double angle_deg, double radius_m) const {
    return radius_m * std::abs(angle_deg) * kPi / 180.0 + opt.speed_mps * opt.turn_blend_s;
  }
};

double positive(double x, const char* what) {
  if (!(x > 0.0)) throw std::invalid_argument(std::string("trajectory too short for its turns: ") + what);
  return x;
}

Trajectory snake(const TrajectoryOptions& o, Rng* rng) {
  Builder b{o, rng, {}};
  const double r = o.turn_radius_m > 0.0 ? o.turn_radius_m : 50.0;
  const double turns = 2 * b.turn_m(90, r) + 3 * b.turn_m(180, r);
  const double a = positive((o.length_m - b.start_stop_m() - turns) / 5.0, "traj01");  // 0.5a + 4a + 0.5a
  b.start();
  b.leg(0.5 * a);
  b.arc(90, r);
  b.leg(a);
  b.arc(-180, r);
  b.leg(a);
  b.arc(180, r);
  b.leg(a);
  b.arc(-180, r);
  b.leg(a);
  b.arc(90, r);
  b.leg(0.5 * a);
  b.stop();
  return Trajectory("traj01", std::move(b.segs));
}

Trajectory rectangle(const TrajectoryOptions& o, Rng* rng) {
  Builder b{o, rng, {}};
  const double r = o.turn_radius_m > 0.0 ? o.turn_radius_m : 30.0;
  const double a = positive((o.length_m - b.start_stop_m() - 4 * b.turn_m(90, r)) / 3.0, "traj02");  // 2(a + a/2)
  b.start();
  for (int i = 0; i < 4; ++i) {
    b.leg(i % 2 == 0 ? a : 0.5 * a);
    b.arc(90, r);
  }
  b.stop();
  return Trajectory("traj02", std::move(b.segs));
}

/// Start and the two eights of TRAJ03 (without the final stop).
void add_figure_eight(Builder& b, const TrajectoryOptions& o) {
  // Two eights: 8 legs' worth of straight (L = R closes the eight) and four 270-degree turns.
  const double blend_m = 4 * o.speed_mps * o.turn_blend_s;
  double r = o.turn_radius_m;
  if (r <= 0.0) r = positive((o.length_m - b.start_stop_m() - blend_m) / (8.0 + 6.0 * kPi), "traj03");
  const double l = positive((o.length_m - b.start_stop_m() - 4 * b.turn_m(270, r)) / 8.0, "traj03");
  b.start();
  b.leg(l);
  for (int i = 0; i < 2; ++i) {
    b.arc(270, r);
    b.leg(2 * l);
    b.arc(-270, r);
    b.leg(i == 0 ? 2 * l : l);
  }
}

Trajectory figure_eight(const TrajectoryOptions& o, Rng* rng) {
  Builder b{o, rng, {}};
  add_figure_eight(b, o);
  b.stop();
  return Trajectory("traj03", std::move(b.segs));
}

/// The calibration-ux validation: the paper's 2400 m figure-eight, then a straight transit of
/// length_m - 2400 m on which GNSS can be withheld (reciprocal legs would hide heading errors).
Trajectory figure_eight_then_transit(const TrajectoryOptions& o, Rng* rng) {
  constexpr double kEight_m = 2400.0;
  TrajectoryOptions eight = o;
  eight.length_m = kEight_m;
  Builder b{eight, rng, {}};
  add_figure_eight(b, eight);
  b.leg(positive(o.length_m - kEight_m, "traj03-transit (length_m must exceed 2400 m)"));
  b.stop();
  return Trajectory("traj03-transit", std::move(b.segs));
}

/// Survey lines between the two calibrations of traj03x2: parallel legs joined by alternating
/// 180-degree turns (100 m line spacing), sized so the lines last kSurvey_s at the cruise speed.
/// An odd number of legs ends on the heading it started with.
void add_survey_lines(Builder& b, const TrajectoryOptions& o) {
  constexpr double kSurvey_s = 3600.0;
  constexpr int kLegs = 5;
  constexpr double kLineTurnRadius_m = 50.0;
  const double turns_m = (kLegs - 1) * b.turn_m(180, kLineTurnRadius_m);
  const double leg_m = positive((kSurvey_s * o.speed_mps - turns_m) / kLegs, "traj03x2 survey (speed too low for its turns)");
  for (int i = 0; i < kLegs; ++i) {
    b.leg(leg_m);
    if (i + 1 < kLegs) b.arc(i % 2 == 0 ? 180 : -180, kLineTurnRadius_m);
  }
}

/// A calibration on a recording twice, an hour apart: traj03's figure-eight (length_m, default
/// the paper's 2400 m), an hour of survey lines, and the same figure-eight again.
Trajectory eight_survey_eight(const TrajectoryOptions& o, Rng* rng) {
  Builder b{o, rng, {}};
  add_figure_eight(b, o);
  add_survey_lines(b, o);
  // The second eight without a second start from rest: its first segment is traj03's start-up.
  Builder second{o, rng, {}};
  add_figure_eight(second, o);
  b.segs.insert(b.segs.end(), second.segs.begin() + 1, second.segs.end());
  b.stop();
  return Trajectory("traj03x2", std::move(b.segs));
}

Trajectory straight_line(const TrajectoryOptions& o) {
  Builder b{o, nullptr, {}};
  b.start();
  b.leg(positive(o.length_m - b.start_stop_m(), "straight"));
  b.stop();
  return Trajectory("straight", std::move(b.segs));
}

}  // namespace

const std::vector<std::string>& builtin_trajectory_names() {
  static const std::vector<std::string> names{"traj01", "traj02", "traj03", "traj03-transit", "traj03x2", "straight", "stationary", "mission"};
  return names;
}

Trajectory make_trajectory(const TrajectoryOptions& o, Rng* rng) {
  if (!(o.speed_mps > 0.0)) throw std::invalid_argument("trajectory speed must be > 0");
  if (o.name == "traj01") return snake(o, rng);
  if (o.name == "traj02") return rectangle(o, rng);
  if (o.name == "traj03") return figure_eight(o, rng);
  if (o.name == "traj03-transit") return figure_eight_then_transit(o, rng);
  if (o.name == "traj03x2") return eight_survey_eight(o, rng);
  if (o.name == "straight") return straight_line(o);
  if (o.name == "stationary") return Trajectory("stationary", {hold(o.stationary_s)});
  if (o.name == "mission")
    throw std::invalid_argument("trajectory 'mission' is built from the scenario's [mission] and [seabed] (make_truth)");
  throw std::invalid_argument("unknown trajectory '" + o.name + "' (traj01, traj02, traj03, traj03-transit, traj03x2, straight, stationary, mission)");
}

}  // namespace sim
