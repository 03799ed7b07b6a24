// SPDX-License-Identifier: Apache-2.0
#include "sim/trajectory.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/smooth_step.hpp"

namespace sim {

double Segment::heading_change_rad() const {
  if (turn_rate_radps == 0.0) return 0.0;
  return turn_rate_radps * (duration_s - turn_blend_s);
}

Segment straight(double length_m, double speed_mps) {
  if (!(speed_mps > 0.0) || !(length_m >= 0.0)) throw std::invalid_argument("straight: speed must be > 0, length >= 0");
  return Segment{"straight", length_m / speed_mps, speed_mps, speed_mps, 0.0, 0.0};
}

Segment speed_change(double u0, double u1, double duration_s) {
  if (!(duration_s > 0.0)) throw std::invalid_argument("speed_change: duration must be > 0");
  return Segment{"speed", duration_s, u0, u1, 0.0, 0.0};
}

Segment turn(double angle_rad, double radius_m, double speed_mps, double blend_s) {
  if (!(radius_m > 0.0) || !(speed_mps > 0.0) || !(blend_s > 0.0))
    throw std::invalid_argument("turn: radius, speed and blend must be > 0");
  const double rate = std::copysign(speed_mps / radius_m, angle_rad);
  const double duration = std::abs(angle_rad) / std::abs(rate) + blend_s;
  if (duration < 2.0 * blend_s) throw std::invalid_argument("turn: angle too small for its entry/exit blend");
  return Segment{"turn", duration, speed_mps, speed_mps, rate, blend_s};
}

Segment hold(double duration_s) { return Segment{"hold", duration_s, 0.0, 0.0, 0.0, 0.0}; }

Trajectory::Trajectory(std::string name, std::vector<Segment> segments)
    : name_(std::move(name)), segments_(std::move(segments)) {
  double t = 0.0;
  start_s_.push_back(0.0);
  for (const Segment& s : segments_) {
    if (!(s.duration_s > 0.0)) throw std::invalid_argument("trajectory " + name_ + ": segment with non-positive duration");
    t += s.duration_s;
    start_s_.push_back(t);
  }
  for (std::size_t i = 1; i < segments_.size(); ++i) {
    if (std::abs(segments_[i].speed_start_mps - segments_[i - 1].speed_end_mps) > 1e-9)
      throw std::invalid_argument("trajectory " + name_ + ": speed jumps between segments " + std::to_string(i - 1) +
                                  " and " + std::to_string(i));
  }
}

double Trajectory::length_m() const {
  double l = 0.0;
  for (const Segment& s : segments_) l += s.length_m();
  return l;
}

HorizontalKinematics Trajectory::kinematics(double t) const {
  HorizontalKinematics k;
  if (segments_.empty()) return k;
  if (t <= 0.0) {
    k.speed_mps = segments_.front().speed_start_mps;
    return k;
  }
  if (t >= start_s_.back()) {
    k.speed_mps = segments_.back().speed_end_mps;
    return k;
  }
  const auto it = std::upper_bound(start_s_.begin(), start_s_.end(), t);
  const std::size_t i = static_cast<std::size_t>(it - start_s_.begin()) - 1;
  const Segment& s = segments_[i];
  const double tau = t - start_s_[i];
  // Speed: u = u0 + (u1 - u0) S(tau / T).
  const double du = s.speed_end_mps - s.speed_start_mps;
  k.speed_mps = s.speed_start_mps;
  if (du != 0.0) {
    const SmoothStep sp = smooth_step(tau / s.duration_s);
    k.speed_mps += du * sp.value;
    k.accel_mps2 = du * sp.d1 / s.duration_s;
  }
  // Yaw rate: r S(tau / b) S((T - tau) / b).
  if (s.turn_rate_radps != 0.0) {
    const double b = s.turn_blend_s;
    const SmoothStep in = smooth_step(tau / b);
    const SmoothStep out = smooth_step((s.duration_s - tau) / b);
    k.yaw_rate_radps = s.turn_rate_radps * in.value * out.value;
    k.yaw_accel_radps2 = s.turn_rate_radps * (in.d1 * out.value - in.value * out.d1) / b;
  }
  return k;
}

}  // namespace sim
