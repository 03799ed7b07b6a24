// SPDX-License-Identifier: Apache-2.0
#include "daemon/core/nav_engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <optional>
#include <type_traits>

namespace navd {

namespace {

/// Bound on held measurements: far more than a second of every sensor at its highest rate.
constexpr std::size_t kMaxPending = 512;

/// The filter measurement kind of an input; nullopt for inputs that are not a filter update of
/// their own (the speed of sound scales the DVL's pings).
std::optional<nav::MeasurementKind> kind_of(const AidingPayload& p) {
  struct V {
    using K = std::optional<nav::MeasurementKind>;
    K operator()(const nav::GnssPosition&) const { return nav::MeasurementKind::GnssPosition; }
    K operator()(const nav::GnssVelocity&) const { return nav::MeasurementKind::GnssVelocity; }
    K operator()(const nav::GnssHeading&) const { return nav::MeasurementKind::GnssHeading; }
    K operator()(const nav::DvlVelocity&) const { return nav::MeasurementKind::Dvl; }
    K operator()(const nav::Depth&) const { return nav::MeasurementKind::Depth; }
    K operator()(const nav::UsblPosition&) const { return nav::MeasurementKind::Usbl; }
    K operator()(const nav::SoundSpeed&) const { return std::nullopt; }
  };
  return std::visit(V{}, p);
}

}  // namespace

const char* command_name(const EngineCommandBody& b) {
  struct V {
    const char* operator()(const CmdCalibrationStart&) const { return "calibration.start"; }
    const char* operator()(const CmdCalibrationAbort&) const { return "calibration.abort"; }
    const char* operator()(const CmdCalibrationReject&) const { return "calibration.reject"; }
    const char* operator()(const CmdCalibrationAccept&) const { return "calibration.accept"; }
    const char* operator()(const CmdSetStored&) const { return "calibration.set_stored"; }
    const char* operator()(const CmdRestartAlignment&) const { return "alignment.restart"; }
    const char* operator()(const CmdCalibrationResume&) const { return "calibration.resume"; }
  };
  return std::visit(V{}, b);
}

NavEngine::NavEngine(const DaemonConfig& cfg, const nav::DvlCalibration& stored)
    : cfg_(cfg), stored_(stored) {
  held_ = std::make_unique<nav::HeldNavigatorState>(cfg_.nav);
  pending_.reserve(kMaxPending);
  replies_.reserve(16);
  // Before the first fix, the MSL altitude sent uses the GNSS receiver's configured separation.
  for (const SensorOptions& so : cfg_.sensors)
    if (so.kind == SensorKind::gnss && so.enabled) {
      gnss_geoid_separation_m_ = so.gnss.default_geoid_separation_m;
      break;
    }
  if (cfg_.start.lat_rad && cfg_.start.lon_rad)
    known_position_ = nav::Geodetic{*cfg_.start.lat_rad, *cfg_.start.lon_rad, cfg_.start.h_m.value_or(0.0)};
  restart_navigator();
}

NavEngine::~NavEngine() = default;

void NavEngine::restart_navigator() {
  nav_ = std::make_unique<nav::Navigator>(cfg_.nav, stored_);
  nav_->set_filter_observer(filter_observer_);
  alignment_started_ = false;
  last_ = {};
}

void NavEngine::maybe_start_alignment(nav::Time t) {
  if (alignment_started_ || !known_position_) return;
  nav_->start_alignment(t, *known_position_);
  alignment_started_ = true;
}

void NavEngine::resume(const nav::InitialState& state) {
  nav_->initialize(state);
  alignment_started_ = true;
  known_position_ = state.position;  // to align at, should the IMU fall silent
  last_imu_t_ = state.t;
  have_imu_ = true;
}

bool NavEngine::on_imu(const ImuInput& in) {
  if (have_imu_ && in.sample.t <= last_imu_t_) return false;  // the clock model never does this; be safe
  if (in.lost_before > 0) ++imu_gaps_;
  // The core holds the motion across a short IMU outage and grows its covariance; after this
  // long without the IMU the attitude is beyond what a hold can claim: align again.
  if (have_imu_ && alignment_started_ && nav::seconds_between(last_imu_t_, in.sample.t) > kMaxImuOutageS) {
    ++imu_realignments_;
    restart_navigator();
  }
  maybe_start_alignment(in.sample.t);
  if (alignment_started_) nav_->propagate(in.sample);
  last_imu_t_ = in.sample.t;
  last_imu_rx_ = in.t_rx;
  last_imu_utc_ns_ = in.utc_unix_ns;
  have_imu_ = true;
  apply_due(in.sample.t, in.t_rx);
  return true;
}

void NavEngine::on_aiding(const AidingInput& in) {
  if (resumed_rx_ && in.t_rx < *resumed_rx_) return;  // applied before the checkpoint
  if (pending_.size() >= kMaxPending) {
    // Drop the oldest held measurement (never a command: those are few and must be answered).
    auto it = std::find_if(pending_.begin(), pending_.end(), [](const Pending& p) { return !p.is_command; });
    if (it == pending_.end()) return;
    pending_.erase(it);
    ++pending_dropped_;
  }
  Pending p;
  p.key = time_of_validity(in.m);
  p.t_rx = in.t_rx;
  p.order = order_++;
  p.aiding = in;
  auto pos = std::upper_bound(pending_.begin(), pending_.end(), p, [](const Pending& a, const Pending& b) {
    return a.key < b.key || (a.key == b.key && a.order < b.order);
  });
  pending_.insert(pos, p);
}

void NavEngine::on_command(const EngineCommand& cmd) {
  if (resumed_rx_ && cmd.t_rx < *resumed_rx_) return;  // applied before the checkpoint
  Pending p;
  p.key = cmd.t_rx;
  p.t_rx = cmd.t_rx;
  p.order = order_++;
  p.is_command = true;
  p.command = cmd;
  auto pos = std::upper_bound(pending_.begin(), pending_.end(), p, [](const Pending& a, const Pending& b) {
    return a.key < b.key || (a.key == b.key && a.order < b.order);
  });
  pending_.insert(pos, p);
  // Without IMU data there is no "first sample at or past t_rx": answer commands at once.
  if (!have_imu_) apply_due(nav::Time{INT64_MAX}, nav::Time{INT64_MAX});
}

void NavEngine::apply_due(nav::Time t, nav::Time t_rx) {
  // pending_ is sorted by (time of validity, arrival): apply the due ones in that order.
  std::size_t kept = 0;
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    Pending& p = pending_[i];
    if (p.key > t) {  // sorted: nothing later is due either
      for (std::size_t j = i; j < pending_.size(); ++j) pending_[kept++] = pending_[j];
      break;
    }
    if (p.t_rx >= t_rx) {
      pending_[kept++] = p;
      continue;
    }
    if (p.is_command)
      apply(p.command);
    else
      apply(p.aiding);
  }
  pending_.resize(kept);
}

void NavEngine::apply(const AidingInput& in) {
  const std::optional<nav::MeasurementKind> k = kind_of(in.m);
  const nav::Time tv = time_of_validity(in.m);
  // A GNSS fix is also the position to align at when none is configured. Taken when the fix is
  // applied, not when it arrives: the nav thread may see an aiding input before IMU samples
  // received earlier, and a replay feeding the records in order must reach the same state.
  if (const auto* g = std::get_if<nav::GnssPosition>(&in.m); g && g->fix_quality > 0) {
    if (!known_position_) known_position_ = g->antenna;
    gnss_satellites_ = g->satellites;
    gnss_hdop_ = g->hdop;
    if (std::isfinite(g->geoid_separation_m)) gnss_geoid_separation_m_ = g->geoid_separation_m;
  }
  if (!alignment_started_) {
    nav::UpdateResult r;
    r.status = nav::UpdateStatus::RejectedNotReady;
    if (k) track(*k, tv, r);
    return;
  }
  const nav::UpdateResult r = std::visit([&](const auto& m) { return nav_->update(m); }, in.m);
  if (k) track(*k, tv, r);
}

void NavEngine::track(nav::MeasurementKind k, nav::Time t_valid, const nav::UpdateResult& r) {
  LastUpdate& u = last_[static_cast<std::size_t>(k)];
  u.t = t_valid;
  u.status = r.status;
  u.nis = r.nis;
  u.dof = r.dof;
  u.gate = r.gate;
  u.seen = true;
  if (r.ok() || r.status == nav::UpdateStatus::RejectedGate) {
    u.innovation = r.innovation;
    u.innovation_sigma = r.innovation_sigma;
    u.innovation_dof = std::min(r.dof, 3);
  }
  if (r.ok()) {
    u.last_accepted = t_valid;
    u.ever_accepted = true;
    u.rejected_streak_s = 0.0;
  } else if (u.ever_accepted) {
    u.rejected_streak_s = nav::seconds_between(u.last_accepted, t_valid);
  }
}

void NavEngine::apply(const EngineCommand& cmd) {
  EngineReply rep;
  rep.id = cmd.id;
  rep.ok = true;
  nav::CalibrationManager& cal = nav_->calibration();
  std::visit(
      [&](const auto& c) {
        using C = std::decay_t<decltype(c)>;
        if constexpr (std::is_same_v<C, CmdCalibrationStart>) {
          // Before alignment ends the manager waits (state waiting_for_preconditions, reason
          // not_aligned) and starts collecting by itself once the INS navigates.
          cal.start_calibration(last_imu_t_);
        } else if constexpr (std::is_same_v<C, CmdCalibrationAbort> || std::is_same_v<C, CmdCalibrationReject>) {
          if (cal.mode() != nav::CalibrationMode::Calibrate) {
            rep.ok = false;
            rep.set_reason("no calibration is running");
          } else {
            cal.reject();
          }
        } else if constexpr (std::is_same_v<C, CmdCalibrationAccept>) {
          if (cal.mode() != nav::CalibrationMode::Calibrate) {
            rep.ok = false;
            rep.set_reason("no calibration is running");
          } else {
            const nav::AcceptResult a = cal.accept(c.which, c.force);
            rep.ok = a.ok;
            if (!a.ok) rep.set_reason(a.reason);
            rep.has_accept = a.ok;
            rep.accept = a;
            if (a.ok) stored_ = cal.stored();
          }
        } else if constexpr (std::is_same_v<C, CmdSetStored>) {
          const nav::DvlCalibration& s = c.calibration;
          const bool finite = s.misalignment_rad.allFinite() && std::isfinite(s.scale_factor) &&
                              s.sigma_misalignment_rad.allFinite() && std::isfinite(s.sigma_scale_factor);
          if (!finite || s.misalignment_rad.cwiseAbs().maxCoeff() > cfg_.nav.calibration.max_misalignment_rad ||
              std::fabs(s.scale_factor) > cfg_.nav.calibration.max_abs_scale_factor ||
              (s.sigma_misalignment_rad.array() <= 0).any() || s.sigma_scale_factor <= 0) {
            rep.ok = false;
            rep.set_reason("calibration out of bounds (angles, scale factor or sigma)");
          } else if (cal.mode() == nav::CalibrationMode::Calibrate) {
            rep.ok = false;
            rep.set_reason("a calibration is running: accept, reject or abort it first");
          } else {
            cal.set_stored(s);
            stored_ = s;
          }
        } else if constexpr (std::is_same_v<C, CmdCalibrationResume>) {
          if (cal.mode() == nav::CalibrationMode::Calibrate) {
            rep.ok = false;
            rep.set_reason("a calibration is running: accept, reject or abort it first");
          } else if (!cal.resume_calibration(last_imu_t_, c.resume)) {
            rep.ok = false;
            rep.set_reason("checkpoint out of bounds (angles, scale factor, sigma or manoeuvre)");
          }
        } else if constexpr (std::is_same_v<C, CmdRestartAlignment>) {
          restart_navigator();
          maybe_start_alignment(last_imu_t_);
        }
      },
      cmd.body);
  rep.stored = stored_;
  replies_.push_back(rep);
}

NavMode NavEngine::mode() const {
  if (!alignment_started_) return NavMode::waiting;
  const nav::Solution& s = nav_->solution();
  if (s.phase != nav::AlignPhase::Navigating) return NavMode::aligning;
  const double gap_s = cfg_.nav.calibration.aiding_gap_s;
  auto recent = [&](nav::MeasurementKind k) {
    const LastUpdate& u = last_[static_cast<std::size_t>(k)];
    return u.ever_accepted && nav::seconds_between(u.last_accepted, s.t) <= gap_s;
  };
  // Under water the mode says so (DVL + depth, USBL-aided or not); without the DVL it is free
  // inertial wherever the vehicle is, the one mode a pilot must not miss.
  if (s.surface_state == nav::SurfaceState::Submerged)
    return recent(nav::MeasurementKind::Dvl) ? NavMode::submerged : NavMode::free_inertial;
  if (s.surface_state == nav::SurfaceState::Surfacing && !recent(nav::MeasurementKind::GnssPosition))
    return NavMode::surfacing;
  if (recent(nav::MeasurementKind::GnssPosition)) return NavMode::navigating;
  if (recent(nav::MeasurementKind::Dvl)) return NavMode::dead_reckoning;
  return NavMode::free_inertial;
}

void NavEngine::fill(NavSnapshot& s) const {
  s.solution = nav_->solution();
  s.calibration = nav_->calibration().status();
  s.mode = mode();
  // The UTC of the solution itself (its IMU sample's, as the clock model gave it), not of the
  // moment someone asks: at 25x a status built 10 ms after the step would be 0.25 s off.
  s.solution_utc_unix_ns = last_imu_utc_ns_ && s.solution.phase != nav::AlignPhase::Uninitialised
                               ? *last_imu_utc_ns_ + (s.solution.t.ns - last_imu_t_.ns)
                               : 0;
  s.depth_m = s.solution.phase == nav::AlignPhase::Uninitialised
                  ? std::numeric_limits<double>::quiet_NaN()
                  : cfg_.nav.depth.surface_height_m - s.solution.position.h_m;
  s.last = last_;
  s.imu_gaps = imu_gaps_;
  s.imu_t_rx_ns = last_imu_rx_.ns;
  s.gnss_satellites = gnss_satellites_;
  s.gnss_hdop = gnss_hdop_;
  s.has_position = known_position_.has_value();
  s.gnss_geoid_separation_m = gnss_geoid_separation_m_;
}

}  // namespace navd
