// SPDX-License-Identifier: Apache-2.0
// Whether the GNSS antenna is under water, washing over or in the air, from the depth sensor
// and the lever arms, and which GNSS fixes may be used around the surface (docs/navigation.md,
// "GNSS around the surface"). Plain data, copyable (the Navigator's replay checkpoints copy it).
#pragma once
#include <algorithm>
#include <cmath>

#include "nav/config.hpp"
#include "nav/solution.hpp"

namespace nav {

class SurfaceWatch {
 public:
  friend struct StateAccess;  // a recording's checkpoint (nav/navigator_state.cpp)
  enum class Verdict : std::uint8_t {
    Use,        ///< surfaced: the normal gate decides
    Submerged,  ///< the antenna is under water: refuse
    Washover,   ///< just surfaced, poor or inconsistent: refuse
    Held,       ///< good and consistent so far, but not yet enough of them: refuse for now
    Reacquire,  ///< the last of the good fixes: use it, with a covariance reset if the gate refuses
  };

  explicit SurfaceWatch(const NavigatorConfig& cfg)
      : spec_(cfg.surface), offset_b_m_(cfg.gnss.lever_b_m - cfg.depth.lever_b_m) {}

  SurfaceState state() const { return state_; }

  /// A depth measurement with the attitude at its time: the antenna's depth is the sensor's
  /// plus the antenna's offset from it, rotated into NED (positive down).
  void on_depth(Time t, double depth_m, const Quat& q_n_b) {
    const double antenna_depth_m = depth_m + (q_n_b * offset_b_m_).z();
    last_depth_t_ = t;
    const bool under = antenna_depth_m > spec_.antenna_submerged_depth_m;
    if (under) {
      state_ = SurfaceState::Submerged;
      good_ = 0;
    } else if (state_ == SurfaceState::Submerged) {
      state_ = SurfaceState::Surfacing;
      surfaced_at_ = t;
      good_ = 0;
      first_good_valid_ = false;
    }
  }

  /// A GNSS velocity or heading: refused while the antenna is under water or washing over.
  bool refuse_other(Time t) {
    age(t);
    return state_ == SurfaceState::Submerged || in_washover(t);
  }

  /// Classifies a GNSS position; `y_ned_m` is its innovation (z - h) and `sigma_h_m` its
  /// horizontal 1-sigma, for the agreement of consecutive fixes.
  Verdict classify(Time t, int fix_quality, int satellites, double hdop, const Vec3& y_ned_m, double sigma_h_m) {
    age(t);
    if (state_ == SurfaceState::Submerged) return Verdict::Submerged;
    if (state_ != SurfaceState::Surfacing) return Verdict::Use;
    if (in_washover(t)) return Verdict::Washover;
    const bool quality = fix_quality > 0 && !(satellites >= 0 && satellites < spec_.min_satellites) &&
                         !(hdop >= 0 && hdop > spec_.max_hdop);
    if (!quality) {
      good_ = 0;
      return Verdict::Washover;
    }
    if (!first_good_valid_) {
      first_good_ = t;
      first_good_valid_ = true;
    }
    // Over the second between fixes the INS drifts by millimetres: two good fixes have
    // innovations that differ by their noise only, a wash-over one jumps by tens of metres.
    const bool agrees = good_ > 0 && (y_ned_m - last_y_).head<2>().norm() <=
                                         spec_.consistency_sigmas * std::hypot(sigma_h_m, last_sigma_h_m_);
    good_ = agrees ? good_ + 1 : 1;
    last_y_ = y_ned_m;
    last_sigma_h_m_ = sigma_h_m;
    if (good_ < std::max(spec_.good_fixes, 1)) return Verdict::Held;
    return Verdict::Reacquire;
  }

  /// The Reacquire fix was used: the antenna is in the air.
  void reacquired(Time t) {
    state_ = SurfaceState::Surfaced;
    after_surfacing_s_ = seconds_between(surfaced_at_, t);
    after_first_good_s_ = first_good_valid_ ? seconds_between(first_good_, t) : 0.0;
    good_ = 0;
  }
  double reaccepted_after_surfacing_s() const { return after_surfacing_s_; }
  double reaccepted_after_first_good_s() const { return after_first_good_s_; }

 private:
  /// Submerged on a depth that has gone stale (the sensor stopped): the antenna may be out, so
  /// fixes are checked as after a surfacing rather than refused for ever.
  void age(Time t) {
    if (state_ == SurfaceState::Submerged && seconds_between(last_depth_t_, t) > spec_.max_depth_age_s) {
      state_ = SurfaceState::Surfacing;
      surfaced_at_ = last_depth_t_;
      good_ = 0;
      first_good_valid_ = false;
    }
  }
  bool in_washover(Time t) const {
    return state_ == SurfaceState::Surfacing && seconds_between(surfaced_at_, t) < spec_.washover_s;
  }

  SurfaceSpec spec_;
  Vec3 offset_b_m_;
  SurfaceState state_ = SurfaceState::Surfaced;
  Time last_depth_t_, surfaced_at_, first_good_;
  bool first_good_valid_ = false;
  int good_ = 0;
  Vec3 last_y_ = Vec3::Zero();
  double last_sigma_h_m_ = 0.0;
  double after_surfacing_s_ = -1.0, after_first_good_s_ = -1.0;
};

}  // namespace nav
