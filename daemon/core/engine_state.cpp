// SPDX-License-Identifier: Apache-2.0
// NavEngine's checkpoint (nav_engine.hpp, EngineState): the navigator's state and the engine's own.
#include <stdexcept>

#include "daemon/core/nav_engine.hpp"

namespace navd {

using nav::archive_integer;
using nav::archive_real;

namespace {

void time(nav::StateArchive& a, const std::string& name, nav::Time& t) { a.integers(name, &t.ns, 1); }

void vec(nav::StateArchive& a, const std::string& name, nav::Vec3& v) { a.reals(name, v.data(), 3); }

}  // namespace

void NavEngine::visit(nav::StateArchive& a, Scalars& s) {
  vec(a, "stored.misalignment_rad", s.stored.misalignment_rad);
  archive_real(a, "stored.scale_factor", s.stored.scale_factor);
  vec(a, "stored.sigma_misalignment_rad", s.stored.sigma_misalignment_rad);
  archive_real(a, "stored.sigma_scale_factor", s.stored.sigma_scale_factor);
  for (std::size_t k = 0; k < s.last.size(); ++k) {
    LastUpdate& u = s.last[k];
    const std::string p = "last." + std::to_string(k) + ".";
    time(a, p + "t", u.t);
    archive_integer(a, p + "status", u.status);
    if (a.reading() && static_cast<std::size_t>(u.status) >= nav::kUpdateStatuses)
      throw std::invalid_argument(p + "status unknown");
    archive_real(a, p + "nis", u.nis);
    archive_integer(a, p + "dof", u.dof);
    archive_real(a, p + "gate", u.gate);
    archive_integer(a, p + "seen", u.seen);
    time(a, p + "last_accepted", u.last_accepted);
    archive_integer(a, p + "ever_accepted", u.ever_accepted);
    archive_real(a, p + "rejected_streak_s", u.rejected_streak_s);
    a.reals(p + "innovation", u.innovation.data(), 3);
    a.reals(p + "innovation_sigma", u.innovation_sigma.data(), 3);
    archive_integer(a, p + "innovation_dof", u.innovation_dof);
  }
  bool known = s.known_position.has_value();
  archive_integer(a, "known_position.valid", known);
  double g[3] = {0, 0, 0};
  if (known && !a.reading()) g[0] = s.known_position->lat_rad, g[1] = s.known_position->lon_rad, g[2] = s.known_position->h_m;
  a.reals("known_position", g, 3);
  s.known_position = known ? std::optional<nav::Geodetic>(nav::Geodetic{g[0], g[1], g[2]}) : std::nullopt;
  archive_integer(a, "alignment_started", s.alignment_started);
  archive_integer(a, "have_imu", s.have_imu);
  time(a, "last_imu_t", s.last_imu_t);
  time(a, "last_imu_rx", s.last_imu_rx);
  bool utc = s.last_imu_utc_ns.has_value();
  std::int64_t utc_ns = utc ? *s.last_imu_utc_ns : 0;
  archive_integer(a, "last_imu_utc.valid", utc);
  a.integers("last_imu_utc_ns", &utc_ns, 1);
  s.last_imu_utc_ns = utc ? std::optional<std::int64_t>(utc_ns) : std::nullopt;
  archive_integer(a, "gnss_satellites", s.gnss_satellites);
  archive_real(a, "gnss_hdop", s.gnss_hdop);
  archive_real(a, "gnss_geoid_separation_m", s.gnss_geoid_separation_m);
  archive_integer(a, "order", s.order);
  archive_integer(a, "pending_dropped", s.pending_dropped);
  archive_integer(a, "imu_gaps", s.imu_gaps);
  archive_integer(a, "imu_realignments", s.imu_realignments);
}

NavEngine::Scalars NavEngine::scalars() const {
  Scalars s;
  s.stored = stored_;
  s.last = last_;
  s.known_position = known_position_;
  s.alignment_started = alignment_started_;
  s.have_imu = have_imu_;
  s.last_imu_t = last_imu_t_;
  s.last_imu_rx = last_imu_rx_;
  s.last_imu_utc_ns = last_imu_utc_ns_;
  s.gnss_satellites = gnss_satellites_;
  s.gnss_hdop = gnss_hdop_;
  s.gnss_geoid_separation_m = gnss_geoid_separation_m_;
  s.order = order_;
  s.pending_dropped = pending_dropped_;
  s.imu_gaps = imu_gaps_;
  s.imu_realignments = imu_realignments_;
  return s;
}

bool NavEngine::hold_state() {
  if (!pending_.empty() || !have_imu_ || nav_->solution().phase != nav::AlignPhase::Navigating) return false;
  nav_->hold_state(*held_);
  held_scalars_ = scalars();
  return true;
}

void NavEngine::save_held_state(EngineState& out) const {
  held_->save(out.navigator);
  out.engine = nav::NavigatorState{};
  nav::StateWriter w(out.engine);
  Scalars s = held_scalars_;
  visit(w, s);
}

const nav::Solution& NavEngine::held_solution() const { return held_->solution(); }

bool NavEngine::save_state(EngineState& out) const {
  if (!pending_.empty() || !have_imu_ || nav_->solution().phase != nav::AlignPhase::Navigating) return false;
  nav_->save_state(out.navigator);
  out.engine = nav::NavigatorState{};
  nav::StateWriter w(out.engine);
  Scalars s = scalars();
  visit(w, s);
  return true;
}

bool NavEngine::restore_state(const EngineState& in, std::string& error) {
  Scalars s;
  try {
    nav::StateReader r(in.engine);
    visit(r, s);
    r.check_all_read();
  } catch (const std::invalid_argument& e) {
    error = std::string("engine: ") + e.what();
    return false;
  }
  if (!s.have_imu || !s.alignment_started) {
    error = "engine: the checkpoint has no IMU sample";
    return false;
  }
  if (!nav_->restore_state(in.navigator, error)) {
    error = "navigator: " + error;
    return false;
  }
  stored_ = s.stored;
  last_ = s.last;
  known_position_ = s.known_position;
  alignment_started_ = s.alignment_started;
  have_imu_ = s.have_imu;
  last_imu_t_ = s.last_imu_t;
  last_imu_rx_ = s.last_imu_rx;
  last_imu_utc_ns_ = s.last_imu_utc_ns;
  gnss_satellites_ = s.gnss_satellites;
  gnss_hdop_ = s.gnss_hdop;
  gnss_geoid_separation_m_ = s.gnss_geoid_separation_m;
  order_ = s.order;
  pending_dropped_ = s.pending_dropped;
  imu_gaps_ = s.imu_gaps;
  imu_realignments_ = s.imu_realignments;
  pending_.clear();
  resumed_rx_ = s.last_imu_rx;
  return true;
}

}  // namespace navd
