// SPDX-License-Identifier: Apache-2.0
#include "nav/navigator_state.hpp"

#include <stdexcept>
#include <type_traits>

#include "nav/alignment.hpp"
#include "nav/navigator_checkpoint.hpp"

namespace nav {

void StateReader::reals(const std::string& name, double* v, std::size_t n) {
  const auto it = in_.reals.find(name);
  if (it == in_.reals.end()) throw std::invalid_argument(name + ": missing");
  if (it->second.size() != n)
    throw std::invalid_argument(name + ": " + std::to_string(it->second.size()) + " values, expected " + std::to_string(n));
  std::copy(it->second.begin(), it->second.end(), v);
  ++read_;
}

void StateReader::integers(const std::string& name, std::int64_t* v, std::size_t n) {
  const auto it = in_.integers.find(name);
  if (it == in_.integers.end()) throw std::invalid_argument(name + ": missing");
  if (it->second.size() != n)
    throw std::invalid_argument(name + ": " + std::to_string(it->second.size()) + " values, expected " + std::to_string(n));
  std::copy(it->second.begin(), it->second.end(), v);
  ++read_;
}

void StateReader::check_all_read() const {
  if (read_ != in_.reals.size() + in_.integers.size())
    throw std::invalid_argument(std::to_string(in_.reals.size() + in_.integers.size() - read_) +
                                " fields this navigator does not have (another version's layout)");
}

namespace {

/// Names are paths: "eskf.P", "calibration.window.3".
struct Scope {
  StateArchive& a;
  std::string prefix;
  Scope at(const std::string& name) const { return Scope{a, prefix + name + "."}; }
  Scope at(std::size_t i) const { return at(std::to_string(i)); }
};

void field(const Scope& s, const std::string& name, double& v) { s.a.reals(s.prefix + name, &v, 1); }

template <class T>
  requires(std::is_integral_v<T> || std::is_enum_v<T>)
void field(const Scope& s, const std::string& name, T& v) {
  auto x = static_cast<std::int64_t>(v);
  s.a.integers(s.prefix + name, &x, 1);
  v = static_cast<T>(x);
}

void field(const Scope& s, const std::string& name, Time& t) { s.a.integers(s.prefix + name, &t.ns, 1); }

template <int R, int C, int O, int MR, int MC>
void field(const Scope& s, const std::string& name, Eigen::Matrix<double, R, C, O, MR, MC>& m) {
  s.a.reals(s.prefix + name, m.data(), static_cast<std::size_t>(m.size()));
}

void field(const Scope& s, const std::string& name, Quat& q) { s.a.reals(s.prefix + name, q.coeffs().data(), 4); }

template <std::size_t N>
void field(const Scope& s, const std::string& name, std::array<double, N>& v) {
  s.a.reals(s.prefix + name, v.data(), N);
}

template <class T, std::size_t N>
  requires(std::is_integral_v<T> || std::is_enum_v<T>)
void field(const Scope& s, const std::string& name, std::array<T, N>& v) {
  std::array<std::int64_t, N> x{};
  for (std::size_t i = 0; i < N; ++i) x[i] = static_cast<std::int64_t>(v[i]);
  s.a.integers(s.prefix + name, x.data(), N);
  for (std::size_t i = 0; i < N; ++i) v[i] = static_cast<T>(x[i]);
}

void field(const Scope& s, const std::string& name, Geodetic& g) {
  double v[3] = {g.lat_rad, g.lon_rad, g.h_m};
  s.a.reals(s.prefix + name, v, 3);
  g = Geodetic{v[0], v[1], v[2]};
}

void check(const Scope& s, bool ok, const std::string& what) {
  if (s.a.reading() && !ok) throw std::invalid_argument(s.prefix + what);
}

}  // namespace

/// The one list of the state's fields (friend of every class that holds some).
struct StateAccess {
  static void visit(const Scope& s, NavState& x) {
    field(s, "t", x.t);
    field(s, "position", x.position);
    field(s, "v_n_mps", x.v_n_mps);
    field(s, "q_n_b", x.q_n_b);
  }
  static void visit(const Scope& s, Nominal& x) {
    visit(s.at("nav"), x.nav);
    field(s, "gyro_raw_radps", x.gyro_raw_radps);
    field(s, "gyro_bias_radps", x.gyro_bias_radps);
    field(s, "accel_bias_mps2", x.accel_bias_mps2);
    field(s, "dvl_misalignment_rad", x.dvl_misalignment_rad);
    field(s, "dvl_scale_factor", x.dvl_scale_factor);
    field(s, "gnss_bias_ned_m", x.gnss_bias_ned_m);
    field(s, "dvl_time_offset_s", x.dvl_time_offset_s);
    field(s, "dvl_bias_d_mps", x.dvl_bias_d_mps);
    field(s, "dvl_lever_correction_b_m", x.dvl_lever_correction_b_m);
    field(s, "dvl_sound_speed_scale", x.dvl_sound_speed_scale);
    field(s, "water_current_n_mps", x.water_current_n_mps);
    field(s, "accel_n_mps2", x.accel_n_mps2);
    field(s, "angular_accel_b_radps2", x.angular_accel_b_radps2);
  }
  static void visit(const Scope& s, DvlCalibration& x) {
    field(s, "misalignment_rad", x.misalignment_rad);
    field(s, "scale_factor", x.scale_factor);
    field(s, "sigma_misalignment_rad", x.sigma_misalignment_rad);
    field(s, "sigma_scale_factor", x.sigma_scale_factor);
  }
  static void visit(const Scope& s, Strapdown& x) {
    // The latitude terms are a pure function of the latitude: recomputed, the same bits.
    if (s.a.reading()) x.latitude_valid_ = false;
    visit(s.at("state"), x.state_);
    field(s, "prev_dtheta_b_rad", x.corrector_.prev_dtheta_b_rad_);
    field(s, "prev_dvel_b_mps", x.corrector_.prev_dvel_b_mps_);
    LocalGravity& g = x.gravity_;
    field(s, "gravity.valid", g.valid_);
    field(s, "gravity.lat0_rad", g.lat0_rad_);
    field(s, "gravity.h0_m", g.h0_m_);
    field(s, "gravity.max_dlat_rad", g.max_dlat_rad_);
    field(s, "gravity.g0_n", g.g0_n_);
    field(s, "gravity.dg_dlat", g.dg_dlat_);
    field(s, "gravity.dg_dh", g.dg_dh_);
    field(s, "gravity.jacobian_ned", g.jacobian_ned_);
    field(s, "f_n", x.f_n_);
  }
  static void visit(const Scope& s, CovariancePropagator& x) {
    ErrorModelBlocks& b = x.integral_;
    for (auto [name, m] : {std::pair{"rr", &b.rr}, {"rv", &b.rv}, {"vr", &b.vr}, {"vv", &b.vv}, {"vphi", &b.vphi},
                           {"vba", &b.vba}, {"phir", &b.phir}, {"phiv", &b.phiv}, {"phiphi", &b.phiphi},
                           {"phibg", &b.phibg}})
      field(s, std::string("integral.") + name, *m);
    double decays[6] = {b.bg_decay, b.ba_decay, b.gnss_decay, b.dvl_bias_decay, b.sound_speed_decay, b.current_decay};
    s.a.reals(s.prefix + "integral.decays", decays, 6);
    b.bg_decay = decays[0], b.ba_decay = decays[1], b.gnss_decay = decays[2];
    b.dvl_bias_decay = decays[3], b.sound_speed_decay = decays[4], b.current_decay = decays[5];
    field(s, "phi", x.phi_);
    field(s, "transition_top", x.transition_top_);
    field(s, "transition_bias", x.transition_bias_);
    field(s, "decay", x.decay_);
    field(s, "transition_uncoupled", x.transition_uncoupled_);
    field(s, "transition_elapsed_s", x.transition_elapsed_s_);
    field(s, "elapsed_s", x.elapsed_s_);
  }
  static void visit(const Scope& s, EskfCore::HistoryCorrection& c) {
    double d[3] = {c.dlat_rad, c.dlon_rad, c.dh_m};
    s.a.reals(s.prefix + "dposition", d, 3);
    c.dlat_rad = d[0], c.dlon_rad = d[1], c.dh_m = d[2];
    field(s, "dv_n_mps", c.dv_n_mps);
    field(s, "dq", c.dq);
    field(s, "begin", c.begin);
    field(s, "end", c.end);
    field(s, "newest", c.newest);
  }
  static void visit(const Scope& s, EskfCore::HistoryRing& h) {
    // As a copy takes it (HistoryRing::operator=): the newest min(size, keep) entries.
    const std::size_t n = h.entries.size();
    std::size_t size = std::min(h.size, h.keep);
    field(s, "keep", h.keep);
    field(s, "size", size);
    field(s, "head", h.head);
    field(s, "pushed", h.pushed);
    check(s, h.keep <= n && size <= h.keep && h.head < n, "size, keep or head beyond the configured history");
    h.size = size;
    for (std::size_t i = 0; i < size; ++i) {
      EskfCore::HistoryEntry& e = h.newest(i);
      const Scope es = s.at("entry").at(i);
      visit(es.at("nav"), e.nav);
      field(es, "gyro_raw_radps", e.gyro_raw_radps);
      field(es, "accel_n_mps2", e.accel_n_mps2);
      field(es, "angular_accel_b_radps2", e.angular_accel_b_radps2);
    }
    field(s, "pending_count", h.pending_count);
    check(s, h.pending_count <= EskfCore::HistoryRing::kPending, "pending_count beyond the ring");
    for (std::size_t k = 0; k < h.pending_count; ++k) visit(s.at("pending").at(k), h.pending[k]);
  }
  static void visit(const Scope& s, EskfCore& x) {
    visit(s.at("ins"), x.ins_);
    visit(s.at("nominal"), x.current_);
    field(s, "P", x.P_);
    field(s, "qc", x.qc_);
    field(s, "mask", x.mask_);
    ErrorModelTaus& t = x.taus_;
    double taus[6] = {t.gyro_bias_tau_s, t.accel_bias_tau_s, t.gnss_bias_tau_s, t.dvl_bias_tau_s,
                      t.dvl_sound_speed_tau_s, t.current_tau_s};
    s.a.reals(s.prefix + "taus", taus, 6);
    t = ErrorModelTaus{taus[0], taus[1], taus[2], taus[3], taus[4], taus[5]};
    visit(s.at("covariance"), x.covariance_);
    visit(s.at("history"), x.history_);
    // The kept projection is recomputed on demand: the same bits (tests/nav/update_reuse_test.cpp).
    if (s.a.reading()) x.projected_valid_ = false;
    field(s, "initialised", x.initialised_);
    field(s, "gnss_bias_estimated", x.gnss_bias_estimated_);
    field(s, "dvl_bias_estimated", x.dvl_bias_estimated_);
    field(s, "last_dt_s", x.last_dt_s_);
    field(s, "decay", x.decay_);
    field(s, "decay_dt_s", x.decay_dt_s_);
    field(s, "imu_outages", x.imu_outages_);
    field(s, "last_f_b", x.last_f_b_);
    field(s, "numerical_resets", x.numerical_resets_);
    field(s, "prev_avg_rate", x.prev_avg_rate_);
    field(s, "prev2_avg_rate", x.prev2_avg_rate_);
    field(s, "rate_samples", x.rate_samples_);
  }
  static void visit(const Scope& s, ParameterStatus& p) {
    double v[6] = {p.estimate, p.sigma, p.prior_sigma, p.threshold, p.information_ratio, p.spread};
    s.a.reals(s.prefix + "values", v, 6);
    p.estimate = v[0], p.sigma = v[1], p.prior_sigma = v[2], p.threshold = v[3], p.information_ratio = v[4],
    p.spread = v[5];
    field(s, "required", p.required);
    field(s, "verdict", p.verdict);
  }
  static void visit(const Scope& s, ManoeuvreProgress& m) {
    double v[9] = {m.elapsed_s,     m.collecting_s, m.distance_m,    m.speed_mps,    m.heading_turned_rad,
                   m.port_turned_rad, m.starboard_turned_rad, m.loops, m.min_speed_mps};
    s.a.reals(s.prefix + "values", v, 9);
    m.elapsed_s = v[0], m.collecting_s = v[1], m.distance_m = v[2], m.speed_mps = v[3], m.heading_turned_rad = v[4];
    m.port_turned_rad = v[5], m.starboard_turned_rad = v[6], m.loops = v[7], m.min_speed_mps = v[8];
    field(s, "max_speed_mps", m.max_speed_mps);
    field(s, "straight_legs", m.straight_legs);
    field(s, "gaps", m.gaps);
  }
  static void visit(const Scope& s, CalibrationStatus& c) {
    field(s, "mode", c.mode);
    field(s, "state", c.state);
    field(s, "reason", c.reason);
    field(s, "paused", c.paused);
    field(s, "started", c.started);
    field(s, "convergence_time_s", c.convergence_time_s);
    field(s, "predicted_drift_percent_dt", c.predicted_drift_percent_dt);
    field(s, "progress", c.progress);
    for (std::size_t i = 0; i < c.params.size(); ++i) visit(s.at("param").at(i), c.params[i]);
    field(s, "weakest", c.weakest);
    field(s, "excluded", c.excluded);
    visit(s.at("manoeuvre"), c.manoeuvre);
    field(s, "instruction_code", c.instruction_code);
    check(s, c.instruction_code <= PilotInstruction::VarySpeed, "instruction_code unknown");
    if (s.a.reading()) c.instruction = to_string(c.instruction_code);
    visit(s.at("stored"), c.stored);
    visit(s.at("estimate"), c.estimate);
    field(s, "generation", c.generation);
    field(s, "resumed", c.resumed);
    field(s, "window_pushes", c.window_pushes);
    field(s, "window_last", c.window_last);
  }
  static void visit(const Scope& s, CalibrationManager& m) {
    visit(s.at("stored"), m.stored_);
    visit(s.at("status"), m.status_);
    field(s, "window_head", m.window_head_);
    field(s, "window_size", m.window_size_);
    check(s, m.window_size_ <= m.window_.size() && (m.window_.empty() || m.window_head_ < m.window_.size()),
          "window beyond the configured stability window");
    for (std::size_t i = 0; i < m.window_size_; ++i) {
      const std::size_t slot = (m.window_head_ + m.window_.size() - m.window_size_ + i) % m.window_.size();
      field(s, "window." + std::to_string(i), m.window_[slot]);
    }
    field(s, "last_eval", m.last_eval_);
    field(s, "last_step", m.last_step_);
    field(s, "have_last_step", m.have_last_step_);
    field(s, "rebase_start", m.rebase_start_);
    field(s, "floor_prior_sigma", m.floor_prior_sigma_);
    field(s, "floor_collecting_offset_s", m.floor_collecting_offset_s_);
    field(s, "last_yaw_rad", m.last_yaw_rad_);
    field(s, "straight_s", m.straight_s_);
    field(s, "in_straight", m.in_straight_);
    field(s, "last_gnss", m.last_gnss_);
    field(s, "last_dvl", m.last_dvl_);
    field(s, "gnss_gap_end", m.gnss_gap_end_);
    field(s, "seen_gnss", m.seen_gnss_);
    field(s, "seen_dvl", m.seen_dvl_);
    field(s, "gnss_gap", m.gnss_gap_);
    field(s, "gnss_quality_ok", m.gnss_quality_ok_);
    field(s, "verdict", m.verdict_);
  }
  static void visit(const Scope& s, MeasurementDiagnostics& d) {
    field(s, "last_nis", d.last_nis);
    field(s, "last_dof", d.last_dof);
    field(s, "last_gate", d.last_gate);
    field(s, "last_innovation", d.last_innovation);
    field(s, "last_innovation_sigma", d.last_innovation_sigma);
    field(s, "rejection_streak_s", d.rejection_streak_s);
    field(s, "rejecting", d.rejecting);
    field(s, "streak_start", d.streak_start);
  }
  static void visit(const Scope& s, Counters& c) {
    for (std::size_t k = 0; k < c.updates.size(); ++k) field(s, "updates." + std::to_string(k), c.updates[k]);
    std::uint64_t* v[] = {&c.imu_samples,    &c.imu_rejected,        &c.numerical_resets,   &c.position_resets,
                          &c.velocity_resets, &c.imu_outages,        &c.gnss_submerged,     &c.gnss_washover,
                          &c.gnss_reacquisitions, &c.surface_resets, &c.replays,            &c.sound_speed_accepted,
                          &c.sound_speed_rejected};
    static_assert(sizeof(Counters) == sizeof(c.updates) + sizeof(v), "a counter is not in this list");
    for (std::size_t i = 0; i < std::size(v); ++i) field(s, "counter." + std::to_string(i), *v[i]);
  }
  static void visit(const Scope& s, Solution& x) {
    field(s, "t", x.t);
    field(s, "phase", x.phase);
    field(s, "position", x.position);
    Vec3* v[] = {&x.velocity_n_mps,         &x.rpy_rad,                &x.sigma_position_ned_m,
                 &x.sigma_velocity_ned_mps, &x.sigma_attitude_rad,     &x.angular_rate_b_radps,
                 &x.specific_force_b_mps2,  &x.gyro_bias_radps,        &x.accel_bias_mps2,
                 &x.sigma_gyro_bias_radps,  &x.sigma_accel_bias_mps2,  &x.gnss_bias_ned_m,
                 &x.dvl_bias_d_mps,         &x.sigma_dvl_bias_d_mps,   &x.water_current_n_mps,
                 &x.sigma_water_current_n_mps};
    for (std::size_t i = 0; i < std::size(v); ++i) field(s, "vec." + std::to_string(i), *v[i]);
    visit(s.at("dvl"), x.dvl);
    double* d[] = {&x.dvl_time_offset_s,     &x.sigma_dvl_time_offset_s, &x.dvl_sound_speed_scale,
                   &x.sigma_dvl_sound_speed_scale, &x.sound_speed_mps, &x.dvl_sound_speed_ratio,
                   &x.dvl_noise_scale,       &x.gnss_reaccepted_after_surfacing_s,
                   &x.gnss_reaccepted_after_first_good_s};
    for (std::size_t i = 0; i < std::size(d); ++i) field(s, "real." + std::to_string(i), *d[i]);
    for (std::size_t k = 0; k < x.diagnostics.size(); ++k) visit(s.at("diagnostics").at(k), x.diagnostics[k]);
    visit(s.at("counters"), x.counters);
    field(s, "surface_state", x.surface_state);
  }
  static void visit(const Scope& s, Navigator::RejectionWatch& w) {
    field(s, "active", w.active);
    field(s, "since", w.since);
    field(s, "last_y", w.last_y);
    field(s, "steady", w.steady);
    field(s, "rejections", w.rejections);
  }
  static void visit(const Scope& s, SurfaceWatch& w) {
    field(s, "state", w.state_);
    field(s, "last_depth_t", w.last_depth_t_);
    field(s, "surfaced_at", w.surfaced_at_);
    field(s, "first_good", w.first_good_);
    field(s, "first_good_valid", w.first_good_valid_);
    field(s, "good", w.good_);
    field(s, "last_y", w.last_y_);
    field(s, "last_sigma_h_m", w.last_sigma_h_m_);
    field(s, "after_surfacing_s", w.after_surfacing_s_);
    field(s, "after_first_good_s", w.after_first_good_s_);
  }
  static void visit(const Scope& s, NoiseScaleEstimator& e) {
    field(s, "size", e.size_);
    field(s, "head", e.head_);
    check(s, e.size_ >= 0 && e.size_ <= NoiseScaleEstimator::kMaxWindow && e.head_ >= 0 &&
                 e.head_ < NoiseScaleEstimator::kMaxWindow,
          "size or head beyond the window");
    field(s, "q", e.q_);
    field(s, "rho", e.rho_);
    field(s, "have_last", e.have_last_);
    field(s, "last_t", e.last_t_);
    field(s, "last_y", e.last_y_);
    field(s, "last_S0", e.last_S0_);
    field(s, "last_R", e.last_R_);
    field(s, "scale", e.scale_);
  }
  /// Navigator::Checkpoint's members, in its order.
  static void visit(const Scope& s, Navigator::Checkpoint& c) {
    visit(s.at("eskf"), *c.eskf);
    visit(s.at("calibration"), *c.calibration);
    visit(s.at("solution"), c.solution);
    for (std::size_t i = 0; i < c.watches.size(); ++i) visit(s.at("watch").at(i), c.watches[i]);
    visit(s.at("surface"), c.surface);
    field(s, "sound_speed.t_valid", c.sound_speed.t_valid);
    field(s, "sound_speed.speed_mps", c.sound_speed.speed_mps);
    field(s, "sound_speed.sigma_mps", c.sound_speed.sigma_mps);
    field(s, "have_sound_speed", c.have_sound_speed);
    field(s, "sound_speed_applied", c.sound_speed_applied);
    field(s, "sound_speed_assumed_mps", c.sound_speed_assumed_mps);
    visit(s.at("dvl_noise_bottom"), c.dvl_noise_bottom);
    visit(s.at("dvl_noise_water"), c.dvl_noise_water);
  }
};

void Navigator::save_state(NavigatorState& out) const {
  Checkpoint c(config_);
  save(c);
  out = NavigatorState{};
  StateWriter w(out);
  StateAccess::visit(Scope{w, ""}, c);
}

void Navigator::hold_state(HeldNavigatorState& into) const { save(*into.c_); }

HeldNavigatorState::HeldNavigatorState(const NavigatorConfig& config)
    : c_(std::make_unique<Navigator::Checkpoint>(config)) {}
HeldNavigatorState::~HeldNavigatorState() = default;

void HeldNavigatorState::save(NavigatorState& out) const {
  out = NavigatorState{};
  StateWriter w(out);
  StateAccess::visit(Scope{w, ""}, *c_);
}

const Solution& HeldNavigatorState::solution() const { return c_->solution; }

bool Navigator::restore_state(const NavigatorState& in, std::string& error) {
  if (in.format != NavigatorState::kFormat) {
    error = "state format " + std::to_string(in.format) + ", this navd reads " + std::to_string(NavigatorState::kFormat);
    return false;
  }
  Checkpoint c(config_);
  save(c);  // the pointers (the calibration's filter, the observer) are this navigator's
  try {
    StateReader r(in);
    StateAccess::visit(Scope{r, ""}, c);
    r.check_all_read();
  } catch (const std::invalid_argument& e) {
    error = e.what();
    return false;
  }
  if (c.solution.phase != AlignPhase::Navigating) {
    error = "the state is not navigating";
    return false;
  }
  restore(c);
  aligner_->stop();
  forget_inputs();
  calibration_generation_ = calibration_->status().generation;
  // A smoother attached sees a chain break here, not a step from the state before.
  if (observer_) eskf_->set_observer(observer_);
  return true;
}

}  // namespace nav
