// SPDX-License-Identifier: Apache-2.0
#include "daemon/control/calibration_history.hpp"

#include <algorithm>
#include <cmath>

#include "daemon/control/units.hpp"
#include "nav/earth.hpp"

namespace navd {

namespace {
constexpr std::size_t kMinCapacity = 60;
constexpr std::size_t kMaxCapacity = 1'000'000;

double wrap_pi(double a) { return std::remainder(a, 2.0 * M_PI); }
}  // namespace

CalibrationHistory::CalibrationHistory(double period_s, std::size_t capacity)
    : period_s_(std::isfinite(period_s) && period_s > 0.0 ? period_s : 1.0) {
  if (capacity == 0) capacity = static_cast<std::size_t>(std::ceil(kDefaultSpan_s / period_s_));
  ring_.resize(std::clamp(capacity, kMinCapacity, kMaxCapacity));
}

void CalibrationHistory::restart(const NavSnapshot& snap) {
  const nav::CalibrationStatus& cal = snap.calibration;
  active_ = true;
  ever_ = true;
  generation_ = cal.generation;
  started_ = cal.started;
  head_ = size_ = 0;
  ++revision_;
  truncated_ = false;
  have_sample_ = false;
  restored_ = false;
  restored_rows_ = 0;
  resumed_t_s_.reset();
  if (cal.resumed && pending_restore_) {
    adopt_restored(snap);
    return;
  }
  pending_restore_.reset();  // a fresh calibration: the checkpointed one is not continued
  set_origin(snap.solution.position);
}

void CalibrationHistory::restore(protocol::History h) { pending_restore_ = std::move(h); }

void CalibrationHistory::adopt_restored(const NavSnapshot& snap) {
  const protocol::History h = std::move(*pending_restore_);
  pending_restore_.reset();
  restored_ = true;
  if (std::isfinite(h.origin.lat_deg) && std::isfinite(h.origin.lon_deg))
    set_origin({h.origin.lat_deg * nav::kDegToRad, h.origin.lon_deg * nav::kDegToRad, std::isfinite(h.origin.h_m) ? h.origin.h_m : 0.0});
  else
    set_origin(snap.solution.position);
  truncated_ = h.truncated;
  // The newest rows when the ring is smaller than what was checkpointed.
  const std::size_t n = std::min({h.samples.size(), h.track.size()});
  const std::size_t first = n > ring_.size() ? n - ring_.size() : 0;
  truncated_ = truncated_ || first > 0;
  for (std::size_t i = first; i < n; ++i) {
    Row row;
    row.t_s = h.samples[i].t_s;
    row.params = h.samples[i].params;
    row.north_m = h.track[i].north_m;
    row.east_m = h.track[i].east_m;
    row.heading_deg = h.track[i].heading_deg;
    push(row);
  }
  restored_rows_ = size_;
  // The old process's times, if its base differed (a scaled simulation time restarts at 0).
  double end_s = size_ > 0 ? ring_[(head_ + ring_.size() - 1) % ring_.size()].t_s : snap.solution.t.s();
  if (std::isfinite(h.started_t_s)) {
    const double dt_s = started_.s() - h.started_t_s;
    shift_times(dt_s);
    if (size_ > 0) end_s += dt_s;
  }
  resumed_t_s_ = end_s;
}

void CalibrationHistory::shift_times(double dt_s) {
  ++revision_;
  // The restored rows are the oldest ones in the ring.
  for (std::size_t n = 0; n < restored_rows_; ++n) ring_[(head_ + ring_.size() - size_ + n) % ring_.size()].t_s += dt_s;
}

void CalibrationHistory::set_origin(const nav::Geodetic& origin) {
  origin_ = origin;
  // Flat-earth local approximation: metres per radian of latitude and longitude from the WGS84
  // radii of curvature at the origin (Groves, Principles of GNSS, Inertial and Multisensor
  // Integrated Navigation Systems, 2nd ed., eq. 2.119); good to a few cm over a few km.
  const nav::Radii r = nav::Earth::wgs84().radii(origin_.lat_rad);
  metres_per_rad_lat_ = r.meridian_m + origin_.h_m;
  metres_per_rad_lon_ = (r.prime_vertical_m + origin_.h_m) * std::cos(origin_.lat_rad);
}

void CalibrationHistory::push(const Row& row) {
  ring_[head_] = row;
  head_ = (head_ + 1) % ring_.size();
  ++pushed_;
  if (size_ < ring_.size()) {
    ++size_;
  } else {
    truncated_ = true;
    if (restored_rows_ > 0) --restored_rows_;  // the oldest went
  }
}

void CalibrationHistory::observe(const NavSnapshot& snap) {
  const nav::CalibrationStatus& cal = snap.calibration;
  if (cal.mode != nav::CalibrationMode::Calibrate) {
    active_ = false;
    return;
  }
  if (active_ && restored_ && cal.resumed && cal.generation == generation_ && cal.started != started_) {
    // The resumed session dates its start back by the time it had run before the restart (on
    // its first step): the restored rows keep their time since the start.
    const double dt_s = cal.started.s() - started_.s();
    shift_times(dt_s);
    if (resumed_t_s_) *resumed_t_s_ += dt_s;
    started_ = cal.started;
  }
  if (!active_ || cal.generation != generation_ || cal.started != started_) restart(snap);
  const nav::Solution& sol = snap.solution;
  if (have_sample_ && nav::seconds_between(last_sample_, sol.t) < period_s_) return;
  if (!std::isfinite(sol.position.lat_rad) || !std::isfinite(sol.position.lon_rad)) return;
  have_sample_ = true;
  last_sample_ = sol.t;
  Row row;
  row.t_s = sol.t.s();
  for (std::size_t i = 0; i < 4; ++i) {
    const double scale = i < 3 ? kRadToDeg : 1.0;
    row.params[i] = {cal.params[i].estimate * scale, cal.params[i].sigma * scale};
  }
  row.north_m = (sol.position.lat_rad - origin_.lat_rad) * metres_per_rad_lat_;
  row.east_m = wrap_pi(sol.position.lon_rad - origin_.lon_rad) * metres_per_rad_lon_;
  row.heading_deg = deg_0_360(sol.rpy_rad.z());
  push(row);
}

protocol::History CalibrationHistory::history_since(std::uint64_t from_row) const {
  protocol::History h;
  h.active = active_;
  h.generation = generation_;
  h.period_s = period_s_;
  h.truncated = truncated_;
  h.resumed_t_s = resumed_t_s_;
  if (!ever_) return h;
  h.started_t_s = started_.s();
  h.origin = {deg(origin_.lat_rad), deg(origin_.lon_rad), origin_.h_m};
  const std::size_t skip = from_row > oldest_row() ? static_cast<std::size_t>(std::min<std::uint64_t>(from_row - oldest_row(), size_)) : 0;
  const std::size_t rows = size_ - skip;
  h.samples.reserve(rows);
  h.track.reserve(rows);
  const std::size_t first = (head_ + ring_.size() - size_ + skip) % ring_.size();
  for (std::size_t n = 0; n < rows; ++n) {
    const Row& row = ring_[(first + n) % ring_.size()];
    h.samples.push_back({row.t_s, row.params});
    h.track.push_back({row.t_s, row.north_m, row.east_m, row.heading_deg});
  }
  return h;
}

}  // namespace navd
