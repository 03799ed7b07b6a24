// SPDX-License-Identifier: Apache-2.0
#include "nav/navigator.hpp"

#include <cmath>
#include <limits>
#include <type_traits>

#include "nav/alignment.hpp"
#include "nav/chi_square.hpp"
#include "nav/eskf.hpp"
#include "nav/filter_observer.hpp"
#include "nav/input_log.hpp"
#include "nav/navigator_checkpoint.hpp"

namespace nav {

const char* to_string(MeasurementKind k) {
  switch (k) {
    case MeasurementKind::GnssPosition: return "gnss_position";
    case MeasurementKind::GnssVelocity: return "gnss_velocity";
    case MeasurementKind::GnssHeading: return "gnss_heading";
    case MeasurementKind::Dvl: return "dvl";
    case MeasurementKind::Depth: return "depth";
    case MeasurementKind::ZeroVelocity: return "zero_velocity";
    case MeasurementKind::Usbl: return "usbl";
    case MeasurementKind::kCount: break;
  }
  return "?";
}

const char* to_string(UpdateStatus s) {
  switch (s) {
    case UpdateStatus::Accepted: return "accepted";
    case UpdateStatus::RejectedGate: return "rejected_gate";
    case UpdateStatus::RejectedInvalid: return "rejected_invalid";
    case UpdateStatus::RejectedTooLate: return "rejected_too_late";
    case UpdateStatus::RejectedFuture: return "rejected_future";
    case UpdateStatus::RejectedNotReady: return "rejected_not_ready";
    case UpdateStatus::RejectedUnavailable: return "rejected_unavailable";
    case UpdateStatus::RejectedNumerical: return "rejected_numerical";
    case UpdateStatus::kCount: break;
  }
  return "?";
}

const char* to_string(StepStatus s) {
  switch (s) {
    case StepStatus::Ok: return "ok";
    case StepStatus::RejectedInvalid: return "rejected_invalid";
    case StepStatus::RejectedTimeOrder: return "rejected_time_order";
    case StepStatus::RejectedNumerical: return "rejected_numerical";
  }
  return "?";
}

const char* to_string(SurfaceState s) {
  switch (s) {
    case SurfaceState::Surfaced: return "surfaced";
    case SurfaceState::Submerged: return "submerged";
    case SurfaceState::Surfacing: return "surfacing";
  }
  return "?";
}

const char* to_string(AlignPhase p) {
  switch (p) {
    case AlignPhase::Uninitialised: return "uninitialised";
    case AlignPhase::Coarse: return "coarse";
    case AlignPhase::Fine: return "fine";
    case AlignPhase::Navigating: return "navigating";
  }
  return "?";
}

namespace {
UpdateResult status_only(UpdateStatus s) {
  UpdateResult r;
  r.status = s;
  return r;
}
bool plausible(const Geodetic& g) {
  return std::isfinite(g.lat_rad) && std::isfinite(g.lon_rad) && std::isfinite(g.h_m) &&
         std::fabs(g.lat_rad) <= 0.5 * M_PI && std::fabs(g.lon_rad) <= 2.0 * M_PI && std::fabs(g.h_m) < 1e5;
}
bool positive_finite(const Vec3& v) { return v.allFinite() && (v.array() > 0.0).all(); }
}  // namespace

Navigator::Navigator(const NavigatorConfig& config, const DvlCalibration& stored)
    : config_(config),
      eskf_(std::make_unique<EskfCore>(config)),
      aligner_(std::make_unique<Aligner>(config)),
      calibration_(std::make_unique<CalibrationManager>(config.calibration, *eskf_, stored)),
      surface_(config) {
  if (config.max_delay_s > 0.0) {
    // All allocated here: a replay copies into these, it never allocates.
    log_ = std::make_unique<InputLog>(config.replay_capacity);
    const double spacing_s = std::max(config.checkpoint_interval_s, 0.01);
    const auto n = static_cast<std::size_t>(std::ceil(config.max_delay_s / spacing_s)) + 2;
    checkpoints_.reserve(n);
    for (std::size_t i = 0; i < n; ++i) checkpoints_.emplace_back(config);
  }
  calibration_generation_ = calibration_->status().generation;
  dvl_noise_bottom_ = dvl_noise_water_ =
      NoiseScaleEstimator(config.dvl.adaptive_window, config.dvl.adaptive_max_scale, config.dvl.adaptive_max_pair_gap_s);
  for (std::size_t k = 0; k < kMeasurementKinds; ++k) {
    const double p = config.gate_probability_by_kind[k] < 0 ? config.gate_probability : config.gate_probability_by_kind[k];
    for (int dof = 1; dof <= 3; ++dof)
      gates_[k][static_cast<std::size_t>(dof)] =
          p >= 1.0 ? std::numeric_limits<double>::infinity() : chi_square_quantile(dof, p);
  }
}

template <int M>
UpdateResult Navigator::try_update(MeasurementKind k, const Linearized<M>& m) {
  return eskf_->update(m, gates_[static_cast<std::size_t>(k)][M]);
}

template <int M>
UpdateResult Navigator::apply(MeasurementKind k, const Linearized<M>& m) {
  return finish(k, try_update(k, m));
}

const Nominal* Navigator::nominal_for(MeasurementKind k, Time t_valid, UpdateResult& rejected) {
  UpdateStatus st = UpdateStatus::RejectedNotReady;
  const Nominal* x = filter_running() ? eskf_->nominal_at(t_valid, st) : nullptr;
  if (!x) rejected = finish(k, status_only(st));
  return x;
}

Navigator::~Navigator() = default;

void Navigator::set_filter_observer(FilterObserver* observer) {
  forget_inputs();  // a checkpoint from before would restore the old observer
  observer_ = observer;
  eskf_->set_observer(observer);
}

void Navigator::initialize(const InitialState& init) {
  NavState s;
  s.t = init.t;
  s.position = init.position;
  s.v_n_mps = init.velocity_n_mps;
  s.q_n_b = Quat(dcm_from_euler(init.rpy_rad.x(), init.rpy_rad.y(), init.rpy_rad.z()));
  eskf_->reset(s, init.sigma_position_ned_m, init.sigma_velocity_ned_mps, init.sigma_attitude_rad,
               init.gyro_bias_radps, init.accel_bias_mps2);
  aligner_->stop();
  dvl_noise_bottom_.restart();
  dvl_noise_water_.restart();
  solution_.phase = AlignPhase::Navigating;
  forget_inputs();
  publish();
}

void Navigator::start_alignment(Time t, const Geodetic& approximate_position) {
  aligner_->start(t, approximate_position);
  forget_inputs();
  solution_.phase = AlignPhase::Coarse;
  solution_.t = t;
  solution_.position = approximate_position;
}

StepStatus Navigator::process(const ImuSample& s) {
  Counters& c = solution_.counters;
  ++c.imu_samples;
  StepStatus st = StepStatus::Ok;
  if (solution_.phase == AlignPhase::Coarse) {
    st = aligner_->add_imu(s);
    if (st == StepStatus::Ok && aligner_->coarse_ready()) {
      const Aligner::Result a = aligner_->coarse_result();
      eskf_->reset(a.state, a.sigma_position_ned_m, a.sigma_velocity_ned_mps, a.sigma_attitude_rad, Vec3::Zero(),
                   Vec3::Zero());
      if (a.position_from_gnss) eskf_->correlate_position_with_gnss_bias();
      solution_.phase = AlignPhase::Fine;
    }
    solution_.t = s.t;
  } else if (solution_.phase != AlignPhase::Uninitialised) {
    st = eskf_->propagate(s);
    if (st == StepStatus::Ok && solution_.phase == AlignPhase::Fine) {
      if (aligner_->pseudo_measurement_due(s.t)) {
        // Moored: the vessel stays near its mooring and its mean velocity is zero; the sigmas
        // cover the wave motion (AlignmentConfig).
        const Nominal& x = eskf_->nominal();
        apply(MeasurementKind::ZeroVelocity, zero_velocity_model(x, config_.alignment.zero_velocity_sigma_mps));
        apply(MeasurementKind::ZeroVelocity,
              position_hold_model(eskf_->nominal(), aligner_->mooring(), config_.alignment.moored_position_sigma_m));
      }
      if (aligner_->fine_done(*eskf_)) solution_.phase = AlignPhase::Navigating;
    }
  } else {
    st = StepStatus::RejectedInvalid;
  }
  if (st != StepStatus::Ok) {
    ++c.imu_rejected;
    return st;
  }
  if (solution_.phase != AlignPhase::Coarse) publish();
  calibration_->on_step(solution_);
  return st;
}

UpdateResult Navigator::finish(MeasurementKind k, const UpdateResult& r) {
  ++solution_.counters.updates[static_cast<std::size_t>(k)][static_cast<std::size_t>(r.status)];
  MeasurementDiagnostics& d = solution_.diagnostics[static_cast<std::size_t>(k)];
  if (r.status == UpdateStatus::Accepted || r.status == UpdateStatus::RejectedGate) {
    d.last_nis = r.nis;
    d.last_dof = r.dof;
    d.last_gate = r.gate;
    d.last_innovation = r.innovation;
    d.last_innovation_sigma = r.innovation_sigma;
  }
  if (r.status == UpdateStatus::RejectedGate) {
    if (!d.rejecting) d.streak_start = solution_.t;
    d.rejecting = true;
    d.rejection_streak_s = seconds_between(d.streak_start, solution_.t);
  } else if (r.status == UpdateStatus::Accepted) {
    d.rejecting = false;
    d.rejection_streak_s = 0.0;
  }
  calibration_->on_measurement(k, r.status, solution_.t);
  if (r.ok()) publish();
  return r;
}

template <int M, class Linearize>
UpdateResult Navigator::apply_resettable(MeasurementKind k, Linearize linearize, Time t_valid, RejectionWatch& watch,
                                         int block, bool reset_allowed, int min_rejections) {
  const Linearized<M> m = linearize();
  UpdateResult r = try_update(k, m);
  if (r.status == UpdateStatus::RejectedGate) {
    if (!watch.active) {
      watch.active = true;
      watch.since = t_valid;
      watch.steady = true;
      watch.rejections = 1;
    } else if (++watch.rejections >= min_rejections && reset_allowed && watch.steady &&
               seconds_between(watch.since, t_valid) >= config_.position_reset_after_s) {
      // A reference rejected for this long means the INS has drifted beyond its covariance (a
      // long outage, an uncalibrated DVL, a bad start, a tight FOG covariance in a steep dive):
      // widen the position (or velocity) variance along the measured axes to cover the
      // innovation, then take the measurement.
      const Vec3 var = m.H.template block<M, 3>(0, block).cwiseAbs().transpose() * m.y.cwiseAbs2();
      if (block == sx::kVel) {
        eskf_->inflate_velocity_covariance(var);
        ++solution_.counters.velocity_resets;
      } else {
        eskf_->inflate_position_covariance(var);
        ++solution_.counters.position_resets;
      }
      r = try_update(k, linearize());
    }
  }
  if (r.ok()) watch.active = false;
  return finish(k, r);  // counted once, with the final outcome
}


UpdateResult Navigator::process(const GnssPosition& m) {
  constexpr auto kind = MeasurementKind::GnssPosition;
  if (!plausible(m.antenna) || !positive_finite(m.sigma_ned_m)) return finish(kind, status_only(UpdateStatus::RejectedInvalid));
  if (m.fix_quality == 0) return finish(kind, status_only(UpdateStatus::RejectedUnavailable));
  calibration_->on_gnss_quality(m.satellites, m.hdop);
  if (solution_.phase == AlignPhase::Coarse) {
    aligner_->add_gnss_position(m);
    return finish(kind, status_only(UpdateStatus::RejectedNotReady));
  }
  UpdateResult rejected;
  const Nominal* x = nominal_for(kind, m.t_valid, rejected);
  if (!x) return rejected;
  const Linearized<3> lin = gnss_position_model(*x, m, config_.gnss);
  Counters& c = solution_.counters;
  switch (surface_.classify(m.t_valid, m.fix_quality, m.satellites, m.hdop, lin.y, m.sigma_ned_m.head<2>().norm())) {
    case SurfaceWatch::Verdict::Submerged:
      ++c.gnss_submerged;
      return finish(kind, status_only(UpdateStatus::RejectedUnavailable));
    case SurfaceWatch::Verdict::Washover:
    case SurfaceWatch::Verdict::Held:
      ++c.gnss_washover;
      return finish(kind, status_only(UpdateStatus::RejectedUnavailable));
    case SurfaceWatch::Verdict::Reacquire: {
      // Good fixes that agree with each other after a dive: the INS drifted, not the fixes.
      // Widen the position variance to cover the innovation at once rather than wait out
      // position_reset_after_s: GNSS is back within the good fixes' time, never locked out.
      UpdateResult r = try_update(kind, lin);
      if (r.status == UpdateStatus::RejectedGate) {
        eskf_->inflate_position_covariance(lin.y.cwiseAbs2());
        ++c.surface_resets;
        r = try_update(kind, gnss_position_model(*x, m, config_.gnss));
      }
      if (r.ok()) {
        surface_.reacquired(m.t_valid);
        ++c.gnss_reacquisitions;
        gnss_rejection_.active = false;
        solution_.gnss_reaccepted_after_surfacing_s = surface_.reaccepted_after_surfacing_s();
        solution_.gnss_reaccepted_after_first_good_s = surface_.reaccepted_after_first_good_s();
      }
      return finish(kind, r);
    }
    case SurfaceWatch::Verdict::Use: break;
  }
  return apply_resettable<3>(kind, [&] { return lin; }, m.t_valid, gnss_rejection_);
}

UpdateResult Navigator::refuse_under_water(MeasurementKind kind, Time t_valid) {
  if (!surface_.refuse_other(t_valid)) return status_only(UpdateStatus::Accepted);
  ++(surface_.state() == SurfaceState::Submerged ? solution_.counters.gnss_submerged : solution_.counters.gnss_washover);
  return finish(kind, status_only(UpdateStatus::RejectedUnavailable));
}

UpdateResult Navigator::process(const GnssVelocity& m) {
  constexpr auto kind = MeasurementKind::GnssVelocity;
  if (!m.v_n_mps.allFinite() || !positive_finite(m.sigma_ned_mps) || m.v_n_mps.norm() > 100.0)
    return finish(kind, status_only(UpdateStatus::RejectedInvalid));
  if (solution_.phase == AlignPhase::Coarse) {
    aligner_->add_gnss_velocity(m);
    return finish(kind, status_only(UpdateStatus::RejectedNotReady));
  }
  if (const UpdateResult u = refuse_under_water(kind, m.t_valid); !u.ok()) return u;
  UpdateResult rejected;
  const Nominal* x = nominal_for(kind, m.t_valid, rejected);
  if (!x) return rejected;
  // Like a position fix, a GNSS velocity rejected for long means the INS velocity drifted
  // beyond its covariance (after a stretch of free inertial): widen it and take the fix, else
  // the velocity would never come back and the position resets would chase it forever.
  if (m.has_vertical)
    return apply_resettable<3>(kind, [&] { return gnss_velocity_model(*x, m, config_.gnss); }, m.t_valid,
                               gnss_velocity_rejection_, sx::kVel);
  return apply_resettable<2>(kind, [&] { return gnss_velocity_horizontal_model(*x, m, config_.gnss); }, m.t_valid,
                             gnss_velocity_rejection_, sx::kVel);
}

UpdateResult Navigator::process(const GnssHeading& m) {
  constexpr auto kind = MeasurementKind::GnssHeading;
  if (!std::isfinite(m.heading_rad) || !std::isfinite(m.sigma_rad) || m.sigma_rad <= 0 || std::fabs(m.heading_rad) > 4 * M_PI)
    return finish(kind, status_only(UpdateStatus::RejectedInvalid));
  if (const UpdateResult u = refuse_under_water(kind, m.t_valid); !u.ok()) return u;
  UpdateResult rejected;
  const Nominal* x = nominal_for(kind, m.t_valid, rejected);
  if (!x) return rejected;
  return apply(kind, gnss_heading_model(*x, m, config_.gnss));
}

UpdateResult Navigator::process(const DvlVelocity& m) {
  constexpr auto kind = MeasurementKind::Dvl;
  if (!m.v_d_mps.allFinite() || (m.has_covariance && !m.cov_d.allFinite()) || m.v_d_mps.norm() > config_.dvl.max_speed_mps)
    return finish(kind, status_only(UpdateStatus::RejectedInvalid));
  if (!m.valid) return finish(kind, status_only(UpdateStatus::RejectedUnavailable));
  // The velocity is valid the configured plus the estimated offset before its stamp.
  const double offset_s = config_.dvl.time_offset_s + eskf_->dvl_time_offset_s();
  const Time t_valid{m.t_valid.ns - static_cast<std::int64_t>(std::llround(offset_s * 1e9))};
  // An offset estimate below the real latency can put the time of validity after the present
  // (the report arrived "before" it was valid): predict from the present and carry the rest to
  // first order, h(t) = h(now) + (t - now) dh/dt, which the offset column already holds.
  const double ahead_s = filter_running() ? seconds_between(eskf_->nominal().nav.t, t_valid) : 0.0;
  const bool future = ahead_s > 0.0 && m.t_valid <= eskf_->nominal().nav.t;
  UpdateResult rejected;
  const Nominal* x = nominal_for(kind, future ? eskf_->nominal().nav.t : t_valid, rejected);
  if (!x) return rejected;
  DvlVelocity z = m;
  apply_sound_speed(z, t_valid);
  Linearized<3> lin = dvl_model(*x, z, config_.dvl);
  if (future) lin.y += ahead_s * lin.H.col(sx::kDvlTime);
  // The INS, not the DVL, is suspect only while the DVL vouches for itself: its reported sigma
  // (figure of merit) is small and its disagreement with the INS is steady, not jumping.
  const double reported_sigma = m.has_covariance ? std::sqrt(std::max(m.cov_d.diagonal().maxCoeff(), 0.0)) : 0.0;
  if (config_.dvl.adaptive_noise) {
    // The scale from the previous pings' innovations, applied before the gate; this ping's
    // innovation joins the window whatever the gate says (nav/noise_scale.hpp).
    NoiseScaleEstimator& adaptive = z.water_track ? dvl_noise_water_ : dvl_noise_bottom_;
    const Mat3 R0 = lin.R;
    const double lambda = adaptive.scale();
    adaptive.add(t_valid, lin.y, eskf_->projected_covariance(lin.H), R0);
    lin.R *= lambda;
    solution_.dvl_noise_scale = lambda;
  }
  const double noise = std::sqrt(lin.R.trace());
  RejectionWatch& w = dvl_rejection_;
  if (w.active) w.steady = w.steady && (lin.y - w.last_y).norm() <= 0.25 * lin.y.norm() + 3.0 * noise;
  w.last_y = lin.y;
  const bool trusted = reported_sigma <= config_.dvl.reset_max_reported_sigma_mps;
  return apply_resettable<3>(kind, [&] { return lin; }, t_valid, w, sx::kVel, trusted);
}

UpdateResult Navigator::process(const SoundSpeed& m) {
  UpdateResult r;
  // 1300-1800 m/s spans every sea and fresh water from -2 to 40 degC to 11 km (nav/seawater.hpp).
  if (!std::isfinite(m.speed_mps) || m.speed_mps < 1300.0 || m.speed_mps > 1800.0 || !std::isfinite(m.sigma_mps) ||
      m.sigma_mps <= 0.0 || m.sigma_mps > 100.0) {
    ++solution_.counters.sound_speed_rejected;
    r.status = UpdateStatus::RejectedInvalid;
    return r;
  }
  if (!have_sound_speed_ || m.t_valid >= sound_speed_.t_valid) sound_speed_ = m;
  have_sound_speed_ = true;
  ++solution_.counters.sound_speed_accepted;
  return r;
}

void Navigator::apply_sound_speed(DvlVelocity& z, Time t_valid) {
  // The DVL turns Doppler shifts into velocity with its assumed c_a: v_d = v c_a / c, so
  // (1 + e) = c_a / c, and the ping rescaled by c / c_a carries only c's own error.
  const double c_assumed =
      std::isfinite(z.sound_speed_assumed_mps) ? z.sound_speed_assumed_mps : config_.dvl.assumed_sound_speed_mps;
  const bool apply = have_sound_speed_ && std::isfinite(c_assumed) && c_assumed > 0.0 &&
                     std::fabs(seconds_between(sound_speed_.t_valid, t_valid)) <= config_.dvl.sound_speed_max_age_s;
  const double c = sound_speed_.speed_mps;
  if (apply) {
    const double ratio = c / c_assumed;
    z.v_d_mps *= ratio;
    if (z.has_covariance) z.cov_d *= ratio * ratio;
    // The ping's own relative error: c's sigma, as e's stationary sigma.
    if (!sound_speed_applied_) eskf_->set_sound_speed_measured(true, 0.0, sound_speed_.sigma_mps / c);
    sound_speed_assumed_mps_ = c_assumed;
    solution_.sound_speed_mps = c;
    solution_.dvl_sound_speed_ratio = ratio;
  } else {
    if (sound_speed_applied_) {
      // Back to the DVL's own c_a: the water's error is c_a / c - 1 with the last measured c,
      // from which e drifts as the water model says.
      eskf_->set_sound_speed_measured(false, sound_speed_assumed_mps_ / c - 1.0, sound_speed_.sigma_mps / c);
    }
    solution_.sound_speed_mps = std::numeric_limits<double>::quiet_NaN();
    solution_.dvl_sound_speed_ratio = 1.0;
  }
  sound_speed_applied_ = apply;
}

UpdateResult Navigator::process(const Depth& m) {
  constexpr auto kind = MeasurementKind::Depth;
  if (!std::isfinite(m.depth_m) || !std::isfinite(m.sigma_m) || m.sigma_m <= 0 || m.depth_m < -50.0 || m.depth_m > 12000.0)
    return finish(kind, status_only(UpdateStatus::RejectedInvalid));
  UpdateResult rejected;
  const Nominal* x = nominal_for(kind, m.t_valid, rejected);
  if (!x) return rejected;
  surface_.on_depth(m.t_valid, m.depth_m, x->nav.q_n_b);
  solution_.surface_state = surface_.state();
  return apply_resettable<1>(kind, [&] { return depth_model(*x, m, config_.depth); }, m.t_valid, depth_rejection_);
}

UpdateResult Navigator::process(const UsblPosition& m) {
  constexpr auto kind = MeasurementKind::Usbl;
  const bool sigma_given = m.sigma_ned_m.allFinite();
  if (!plausible(m.transponder) || (sigma_given && !positive_finite(m.sigma_ned_m)) ||
      (!std::isnan(m.slant_range_m) && !(std::isfinite(m.slant_range_m) && m.slant_range_m >= 0.0 && m.slant_range_m < 1e5)))
    return finish(kind, status_only(UpdateStatus::RejectedInvalid));
  if (filter_running() && seconds_between(m.t_valid, eskf_->nominal().nav.t) > config_.usbl.max_delay_s)
    return finish(kind, status_only(UpdateStatus::RejectedTooLate));
  UpdateResult rejected;
  const Nominal* x = nominal_for(kind, m.t_valid, rejected);
  if (!x) return rejected;
  const UsblSpec& spec = config_.usbl;
  // Multipath outliers scatter; an INS that drifted gives rejected innovations that agree with
  // each other: only those reset the position covariance.
  const Linearized<3> full = usbl_model(*x, m, spec, config_.depth);
  RejectionWatch& w = usbl_rejection_;
  const double noise = std::sqrt(full.R.trace());
  const Vec3 y = m.has_depth ? full.y : Vec3(full.y.x(), full.y.y(), 0.0);
  if (w.active) w.steady = w.steady && (y - w.last_y).norm() <= 0.25 * y.norm() + 3.0 * noise;
  w.last_y = y;
  if (m.has_depth)
    return apply_resettable<3>(kind, [&] { return usbl_model(*x, m, spec, config_.depth); }, m.t_valid, w, sx::kPos,
                               true, spec.reset_min_rejections);
  return apply_resettable<2>(kind, [&] { return usbl_horizontal_model(*x, m, spec, config_.depth); }, m.t_valid, w,
                             sx::kPos, true, spec.reset_min_rejections);
}

// ---- delayed measurements: log, checkpoints, roll back and replay --------------------------

StepStatus Navigator::propagate(const ImuSample& s) {
  if (!recording()) return process(s);
  log_->push(s);
  const StepStatus st = process(s);
  if (st == StepStatus::Ok) checkpoint_if_due(log_->end());
  return st;
}

void Navigator::checkpoint_if_due(std::uint64_t next_seq) {
  if (solution_.phase != AlignPhase::Navigating) return;
  const std::size_t n = checkpoints_.size();
  if (checkpoint_count_ > 0) {
    const Checkpoint& newest = checkpoints_[(checkpoint_head_ + checkpoint_count_ - 1) % n];
    if (seconds_between(newest.solution.t, solution_.t) < config_.checkpoint_interval_s) return;
  }
  std::size_t slot;
  if (checkpoint_count_ < n) {
    slot = (checkpoint_head_ + checkpoint_count_++) % n;
  } else {
    slot = checkpoint_head_;  // the oldest goes
    checkpoint_head_ = (checkpoint_head_ + 1) % n;
  }
  save(checkpoints_[slot]);
  checkpoints_[slot].seq = next_seq;
  if (observer_) observer_->on_checkpoint(slot);
}

UpdateResult Navigator::update(const GnssPosition& m) { return deliver(m); }
UpdateResult Navigator::update(const GnssVelocity& m) { return deliver(m); }
UpdateResult Navigator::update(const GnssHeading& m) { return deliver(m); }
UpdateResult Navigator::update(const DvlVelocity& m) { return deliver(m); }
UpdateResult Navigator::update(const Depth& m) { return deliver(m); }
UpdateResult Navigator::update(const SoundSpeed& m) { return deliver(m); }
UpdateResult Navigator::update(const UsblPosition& m) { return deliver(m); }

bool Navigator::recording() {
  if (!log_ || solution_.phase != AlignPhase::Navigating) {
    forget_inputs();
    return false;
  }
  if (calibration_->status().generation != calibration_generation_) {
    forget_inputs();
    calibration_generation_ = calibration_->status().generation;
  }
  return true;
}

void Navigator::forget_inputs() {
  if (log_) log_->clear();
  checkpoint_count_ = 0;
}

template <class M>
UpdateResult Navigator::deliver(const M& m) {
  if (!recording()) return process(m);
  if constexpr (!std::is_same_v<M, SoundSpeed>) {
    const double late_s = seconds_between(m.t_valid, eskf_->nominal().nav.t);
    double limit_s = config_.max_delay_s;
    if constexpr (std::is_same_v<M, UsblPosition>) limit_s = std::min(limit_s, config_.usbl.max_delay_s);
    if (late_s > config_.max_latency_s && late_s <= limit_s) return replay_with(m);
  }
  // In time or too late: processed now and logged where it was processed, so a replay through
  // this point does the same again.
  log_->push(m);
  return process(m);
}

template <class M>
UpdateResult Navigator::replay_with(const M& m) {
  // On time, it would have been processed after the last IMU sample at or before its time of
  // validity, before the next one: find that place in the log.
  std::uint64_t at = log_->end();
  bool found = false;
  for (std::uint64_t q = log_->end(); q > log_->begin(); --q) {
    const RecordedInput& in = log_->at(q - 1);
    if (!std::holds_alternative<ImuSample>(in)) continue;
    if (std::get<ImuSample>(in).t > m.t_valid) {
      at = q - 1;
    } else {
      found = true;
      break;
    }
  }
  // The newest checkpoint before that place whose inputs are all still in the log (an insert
  // into a full log drops the oldest input).
  const std::size_t n = checkpoints_.size();
  const std::uint64_t oldest = log_->begin() + (log_->size() >= log_->capacity() ? 1 : 0);
  std::size_t from = n;
  for (std::size_t i = checkpoint_count_; found && i > 0; --i) {
    const Checkpoint& c = checkpoints_[(checkpoint_head_ + i - 1) % n];
    if (c.seq <= at && c.seq >= oldest) {
      from = i - 1;
      break;
    }
  }
  if (from == n) {
    log_->push(m);
    return process(m);  // older than the log: rejected as too late, as it will be in a replay
  }
  log_->insert(at, m);
  const std::uint64_t replays = solution_.counters.replays + 1;
  const std::size_t start_slot = (checkpoint_head_ + from) % n;
  const Checkpoint& start = checkpoints_[start_slot];
  restore(start);
  if (observer_) observer_->on_rollback(start_slot);
  // The checkpoints after the start hold the state without the late fix: dropped, and taken
  // again on the way at their usual spacing.
  checkpoint_count_ = from + 1;
  eskf_->set_covariance_interval_s(config_.replay_covariance_interval_s);
  UpdateResult result;
  for (std::uint64_t q = start.seq; q < log_->end(); ++q) {
    std::visit(
        [&](const auto& input) {
          if constexpr (std::is_same_v<std::decay_t<decltype(input)>, ImuSample>) {
            if (process(input) == StepStatus::Ok) checkpoint_if_due(q + 1);
          } else {
            const UpdateResult r = process(input);
            if (q == at) result = r;
          }
        },
        log_->at(q));
  }
  eskf_->set_covariance_interval_s(config_.covariance_interval_s);
  solution_.counters.replays = replays;
  return result;
}

void Navigator::save(Checkpoint& c) const {
  *c.eskf = *eskf_;
  *c.calibration = *calibration_;
  c.solution = solution_;
  c.watches = {gnss_rejection_, gnss_velocity_rejection_, depth_rejection_, dvl_rejection_, usbl_rejection_};
  c.surface = surface_;
  c.sound_speed = sound_speed_;
  c.have_sound_speed = have_sound_speed_;
  c.sound_speed_applied = sound_speed_applied_;
  c.sound_speed_assumed_mps = sound_speed_assumed_mps_;
  c.dvl_noise_bottom = dvl_noise_bottom_;
  c.dvl_noise_water = dvl_noise_water_;
}

void Navigator::restore(const Checkpoint& c) {
  *eskf_ = *c.eskf;
  *calibration_ = *c.calibration;
  solution_ = c.solution;
  gnss_rejection_ = c.watches[0];
  gnss_velocity_rejection_ = c.watches[1];
  depth_rejection_ = c.watches[2];
  dvl_rejection_ = c.watches[3];
  usbl_rejection_ = c.watches[4];
  surface_ = c.surface;
  sound_speed_ = c.sound_speed;
  have_sound_speed_ = c.have_sound_speed;
  sound_speed_applied_ = c.sound_speed_applied;
  sound_speed_assumed_mps_ = c.sound_speed_assumed_mps;
  dvl_noise_bottom_ = c.dvl_noise_bottom;
  dvl_noise_water_ = c.dvl_noise_water;
}

void Navigator::publish() {
  using namespace sx;
  const Nominal& x = eskf_->nominal();
  const StateMat& P = eskf_->P();
  Solution& s = solution_;
  s.t = x.nav.t;
  s.position = x.nav.position;
  s.velocity_n_mps = x.nav.v_n_mps;
  s.rpy_rad = euler_from_dcm(x.nav.q_n_b.toRotationMatrix());
  s.sigma_position_ned_m = P.diagonal().segment<3>(kPos).cwiseSqrt();
  s.sigma_velocity_ned_mps = P.diagonal().segment<3>(kVel).cwiseSqrt();
  s.sigma_attitude_rad = P.diagonal().segment<3>(kAtt).cwiseSqrt();
  s.angular_rate_b_radps = eskf_->angular_rate_b_radps();
  s.specific_force_b_mps2 = eskf_->specific_force_b_mps2();
  s.gyro_bias_radps = x.gyro_bias_radps;
  s.accel_bias_mps2 = x.accel_bias_mps2;
  s.sigma_gyro_bias_radps = P.diagonal().segment<3>(kGyroBias).cwiseSqrt();
  s.sigma_accel_bias_mps2 = P.diagonal().segment<3>(kAccelBias).cwiseSqrt();
  s.dvl = eskf_->calibration();
  s.gnss_bias_ned_m = x.gnss_bias_ned_m;
  s.dvl_time_offset_s = config_.dvl.time_offset_s + x.dvl_time_offset_s;
  s.sigma_dvl_time_offset_s = eskf_->dvl_time_offset_sigma_s();
  s.dvl_bias_d_mps = x.dvl_bias_d_mps;
  s.sigma_dvl_bias_d_mps = eskf_->dvl_bias_sigma_d_mps();
  s.dvl_sound_speed_scale = x.dvl_sound_speed_scale;
  s.sigma_dvl_sound_speed_scale = eskf_->dvl_sound_speed_sigma();
  s.water_current_n_mps = x.water_current_n_mps;
  s.sigma_water_current_n_mps << std::sqrt(P(kCurrent, kCurrent)), std::sqrt(P(kCurrent + 1, kCurrent + 1)), 0.0;
  s.surface_state = surface_.state();
  s.counters.numerical_resets = eskf_->numerical_resets();
  s.counters.imu_outages = eskf_->imu_outages();
}

}  // namespace nav
