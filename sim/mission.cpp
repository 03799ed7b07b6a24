// SPDX-License-Identifier: Apache-2.0
#include "sim/mission.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "nav/angle_units.hpp"
#include "sim/builtin_trajectories.hpp"

namespace sim {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDeg = nav::kDegToRad;
constexpr double kMinClearance_m = 1.0;

Segment tagged(Segment s, const char* kind) {
  s.kind = kind;
  return s;
}
/// A segment below the waves' reach.
Segment submerged(Segment s, const char* kind) {
  s.kind = kind;
  s.wave_start = s.wave_end = 0.0;
  return s;
}

/// Depth rate 0 -> w -> 0 at constant pitch blends, wave factor wave0 -> wave1 over the first
/// (dive, wave0 = 1) or the last (ascent, wave1 = 1) blend, covering |depth_change_m|.
void add_vertical(std::vector<Segment>& segs, const char* kind, double u, double w, double pitch, double b,
                  double depth_change_m, bool leaving_surface) {
  const double steady_s = std::abs(depth_change_m) / std::abs(w) - b;
  if (!(steady_s > 0.0))
    throw std::invalid_argument(std::string("mission: ") + kind + " of " + std::to_string(std::abs(depth_change_m)) +
                                " m is too short for vertical_blend_s at this rate");
  const double f0 = leaving_surface ? 1.0 : 0.0;  // wave factor at the start of the first blend
  const double f1 = leaving_surface ? 0.0 : 1.0;  // and at the end of the last
  segs.push_back(vertical(kind, b, u, 0.0, w, 0.0, pitch, f0, 0.0));
  segs.push_back(vertical(kind, steady_s, u, w, w, pitch, pitch, 0.0, 0.0));
  segs.push_back(vertical(kind, b, u, w, 0.0, pitch, 0.0, 0.0, f1));
}

/// Everything up to the start of the first survey leg, diving to depth_m.
std::vector<Segment> to_survey(const TrajectoryOptions& o, const MissionOptions& m, double depth_m, Rng* rng) {
  const double u = o.speed_mps;
  std::vector<Segment> segs;
  if (m.surface_calibration) {
    TrajectoryOptions eight = o;
    eight.name = "traj03";
    eight.length_m = m.calibration_length_m;
    std::vector<Segment> e = make_trajectory(eight, rng).segments();
    e.pop_back();  // its stop: the mission goes on at cruise speed
    segs = std::move(e);
  } else {
    segs.push_back(speed_change(0.0, u, o.accel_time_s));
  }
  if (m.surface_transit_m > 0.0) segs.push_back(tagged(straight(m.surface_transit_m, u), "surface-transit"));
  add_vertical(segs, "dive", u, m.descent_rate_mps, -m.descent_pitch_deg * kDeg, m.vertical_blend_s, depth_m, true);
  if (m.transit_m > 0.0) segs.push_back(submerged(straight(m.transit_m, u), "transit"));
  if (m.survey_turn_deg != 0.0)
    segs.push_back(submerged(turn(m.survey_turn_deg * kDeg, 0.5 * m.line_spacing_m, u, o.turn_blend_s), "survey"));
  return segs;
}

double duration_of(const std::vector<Segment>& segs) {
  double t = 0.0;
  for (const Segment& s : segs) t += s.duration_s;
  return t;
}

}  // namespace

namespace {
/// Midpoint rule on heading, position and depth at 0.1 s (smooth profiles: centimetres over hours).
void advance(const Trajectory& t, PlanarState& p, double from_s, double to_s) {
  constexpr double h = 0.1;
  for (double tau = from_s; tau < to_s - 1e-12; tau += h) {
    const double step = std::min(h, to_s - tau);
    const HorizontalKinematics k = t.kinematics(tau + 0.5 * step);
    const double psi = p.heading_rad + 0.5 * step * k.yaw_rate_radps;
    p.north_m += step * k.speed_mps * std::cos(psi);
    p.east_m += step * k.speed_mps * std::sin(psi);
    p.depth_m += step * k.depth_rate_mps;
    p.heading_rad += step * k.yaw_rate_radps;
  }
}
}  // namespace

PlanarState planar_state(const Trajectory& t, double heading0_rad, double t_s) {
  PlanarState p;
  p.heading_rad = heading0_rad;
  advance(t, p, 0.0, t_s);
  return p;
}

Trajectory make_mission_trajectory(const TrajectoryOptions& o, const MissionOptions& m, const Seabed& seabed,
                                   double heading0_rad, Rng* rng) {
  if (!(o.speed_mps > 0.0)) throw std::invalid_argument("mission: speed must be > 0");
  if (m.legs < 1) throw std::invalid_argument("mission: legs must be >= 1");
  if (m.first_turn != "left" && m.first_turn != "right")
    throw std::invalid_argument("mission: first_turn must be \"left\" or \"right\"");
  // The figure-eight's perturbation draws from rng: replay the same draws for every trial.
  const Rng rng0 = rng != nullptr ? *rng : Rng(0);
  auto fresh = [&]() -> Rng* {
    if (rng == nullptr) return nullptr;
    *rng = rng0;
    return rng;
  };
  double depth = m.survey_depth_m;
  if (!(depth > 0.0)) {
    // The dive's length depends on the depth and the depth on where the dive ends: a fixed point
    // that converges at once (depth changes move the survey start by u / w per m, times the slope).
    depth = seabed.depth_m(0.0, 0.0) - m.survey_altitude_m;
    for (int i = 0; i < 8; ++i) {
      if (!(depth > 0.0)) break;
      const std::vector<Segment> segs = to_survey(o, m, depth, fresh());
      const PlanarState p = planar_state(Trajectory("mission", segs), heading0_rad, duration_of(segs));
      depth = seabed.depth_m(p.north_m, p.east_m) - m.survey_altitude_m;
    }
    if (!(depth > 2.0 * m.vertical_blend_s * m.descent_rate_mps))
      throw std::invalid_argument("mission: the water under the survey (" + std::to_string(depth + m.survey_altitude_m) +
                                  " m) is too shallow for survey_altitude_m and the dive's blends");
  }
  const double u = o.speed_mps;
  std::vector<Segment> segs = to_survey(o, m, depth, fresh());
  const double radius = 0.5 * m.line_spacing_m;
  double sign = m.first_turn == "right" ? 1.0 : -1.0;
  for (int i = 0; i < m.legs; ++i) {
    segs.push_back(submerged(straight(m.leg_length_m, u), "survey"));
    if (i + 1 < m.legs) {
      segs.push_back(submerged(turn(sign * kPi, radius, u, o.turn_blend_s), "survey"));
      sign = -sign;
    }
  }
  add_vertical(segs, "ascent", u, -m.ascent_rate_mps, m.ascent_pitch_deg * kDeg, m.vertical_blend_s, depth, false);
  if (m.surface_m > 0.0) segs.push_back(tagged(straight(m.surface_m, u), "surface"));
  segs.push_back(speed_change(u, 0.0, o.accel_time_s));
  Trajectory t("mission", std::move(segs));

  // Clearance along the submerged part.
  const MissionTimes mt = mission_times(t);
  constexpr double h = 1.0;
  PlanarState p = planar_state(t, heading0_rad, mt.dive_s);
  for (double tau = mt.dive_s; tau < mt.surface_s; tau += h) {
    const double clearance = seabed.depth_m(p.north_m, p.east_m) - p.depth_m;
    if (clearance < kMinClearance_m)
      throw std::invalid_argument("mission: the vehicle would be " + std::to_string(clearance) +
                                  " m above the seabed at t = " + std::to_string(tau) +
                                  " s; raise survey_altitude_m or change [seabed]");
    advance(t, p, tau, tau + h);
  }
  return t;
}

MissionTimes mission_times(const Trajectory& t) {
  MissionTimes mt;
  double start = 0.0;
  bool dive = false, transit = false, survey = false, ascent = false, surface = false;
  for (const Segment& s : t.segments()) {
    if (s.kind == "dive" && !dive) { mt.dive_s = start; dive = true; }
    if (s.kind == "dive") mt.survey_depth_m += s.depth_change_m();
    if (s.kind == "transit" && !transit) { mt.transit_s = start; transit = true; }
    if (s.kind == "survey" && !survey) { mt.survey_s = start; survey = true; }
    if (s.kind == "ascent" && !ascent) { mt.ascent_s = start; ascent = true; }
    if (s.kind == "surface" && !surface) { mt.surface_s = start; surface = true; }
    start += s.duration_s;
  }
  mt.end_s = start;
  if (!transit) mt.transit_s = mt.survey_s;
  if (!surface) mt.surface_s = mt.end_s - t.segments().back().duration_s;
  return mt;
}

}  // namespace sim
