// SPDX-License-Identifier: Apache-2.0
// Closed-loop error-state Kalman filter around the strapdown mechanization (Groves 2013
// ch. 14.1-14.2): the whole-value estimate lives in the mechanization and the bias /
// calibration estimates; the filter keeps only the error covariance P. After every accepted
// update the error estimate is fed back into the whole values and reset to zero.
//
// Cost control: F of the 15 coupled INS states is integrated over covariance_interval_s and
// their transition exp(sum F dt) formed once per interval and before every update, with
// P = Phi P Phi^T + Qd and the other states' scalar transitions applied analytically
// (nav/covariance.hpp).
//
// Latency: every IMU step stores the nominal state in a fixed ring; a measurement stamped in
// the past is predicted from the stored state nearest its time of validity (within one IMU
// interval, moved to t to first order with the stored rates) and its correction is applied to the current state and to the stored states
// after it. The error state is treated as constant over the delay (<= 0.5 s), which is
// exact to first order in F * delay (see docs/navigation.md).
#pragma once
#include <array>
#include <vector>

#include "nav/config.hpp"
#include "nav/covariance.hpp"
#include "nav/error_model.hpp"
#include "nav/measurement_models.hpp"
#include "nav/solution.hpp"
#include "nav/strapdown.hpp"

namespace nav {

class FilterObserver;  // nav/filter_observer.hpp

class EskfCore {
 public:
  friend struct StateAccess;  // a recording's checkpoint (nav/navigator_state.cpp)
  explicit EskfCore(const NavigatorConfig& cfg);

  /// Whole-value reset (alignment result or known start) with a diagonal P.
  void reset(const NavState& s, const Vec3& sigma_pos_ned_m, const Vec3& sigma_vel_ned_mps,
             const Vec3& sigma_att_rad, const Vec3& gyro_bias_radps, const Vec3& accel_bias_mps2);

  StepStatus propagate(const ImuSample& s);

  /// The nominal state at time t from the history (nullptr: too old / in the future).
  /// `status` is set to the reason when nullptr.
  const Nominal* nominal_at(Time t, UpdateStatus& status);
  const Nominal& nominal() const { return current_; }

  /// Generic, numerically careful update: chi-square gate, Joseph form, feedback and reset.
  /// `gate`: chi-square threshold for this measurement (infinity disables gating). There is no
  /// default: every caller passes its kind's gate (Navigator's per-kind table), so none can
  /// bypass it by accident. The linearization already refers to the time of validity.
  template <int M>
  UpdateResult update(const Linearized<M>& m, double gate);
  /// Adds var_ned to the position error variances (covariance reset before re-acquiring GNSS).
  void inflate_position_covariance(const Vec3& var_ned_m2);
  /// The position was just set from a GNSS fix (z = p + b + n, p_est = z): its error is -(b + n),
  /// so with the time-correlated GNSS error b as a state, P_pp gains var(b) and P_pb = -var(b).
  /// Without this the filter takes the fix's white sigma for the position's and pins the
  /// position to the bias it happened to have (overconfident by sigma_b / sigma_n).
  void correlate_position_with_gnss_bias();

  // Calibration-state control (used by the CalibrationManager).
  void set_calibration(const DvlCalibration& cal);  ///< value and diagonal P; cross terms zeroed
  DvlCalibration calibration() const;               ///< estimate and 1-sigma
  /// Estimated (true) or held as Schmidt "consider" states (false): their uncertainty still
  /// enters S, but no update changes them.
  void set_calibration_estimated(bool estimated);
  /// DVL time offset: estimated unknown part and its 1-sigma (0 when not estimated).
  double dvl_time_offset_s() const { return current_.dvl_time_offset_s; }
  double dvl_time_offset_sigma_s() const;
  /// DVL velocity bias (DVL frame) and its 1-sigma (zero when not modelled).
  Vec3 dvl_bias_d_mps() const { return current_.dvl_bias_d_mps; }
  Vec3 dvl_bias_sigma_d_mps() const;
  /// DVL sound-speed scale error e and its 1-sigma (zero when not modelled).
  double dvl_sound_speed_scale() const { return current_.dvl_sound_speed_scale; }
  double dvl_sound_speed_sigma() const;
  bool sound_speed_estimated() const { return cfg_.dvl.scale_drift_sigma > 0.0; }
  /// Restarts e at `e` with 1-sigma `sigma`, uncorrelated. measured: the DVL's velocity is being
  /// rescaled by a measured sound speed, so e is that measurement's residual (a Gauss-Markov of
  /// stationary sigma `sigma`); otherwise e models the water again (dvl.scale_drift_*). No effect
  /// when e is not modelled.
  void set_sound_speed_measured(bool measured, double e, double sigma);
  /// H P H^T for a 3-row H (the covariance flushed first): the prior part of S.
  Mat3 projected_covariance(const Eigen::Matrix<double, 3, sx::kN>& H);
  /// Adds var_ned to the velocity error variances (covariance reset before re-acquiring the DVL).
  void inflate_velocity_covariance(const Vec3& var_ned_m2ps2);

  const NavigatorConfig& config() const { return cfg_; }
  /// P is formed at least this often (NavigatorConfig::covariance_interval_s; a replay of delayed
  /// measurements may form it less often, replay_covariance_interval_s).
  void set_covariance_interval_s(double s) { cfg_.covariance_interval_s = s; }
  const StateMat& P() const { return P_; }  ///< flushed to the latest step
  void flush_covariance();
  Vec3 angular_rate_b_radps() const { return current_.gyro_raw_radps - current_.gyro_bias_radps; }
  Vec3 specific_force_b_mps2() const { return last_f_b_; }
  std::uint64_t numerical_resets() const { return numerical_resets_; }
  /// IMU outages bridged (held or coasted, the covariance grown for each).
  std::uint64_t imu_outages() const { return imu_outages_; }
  /// Told every covariance operation from now on (nullptr: none); attaching is a chain break.
  void set_observer(FilterObserver* observer);

 private:
  struct HistoryEntry {
    NavState nav;
    Vec3 gyro_raw_radps;          ///< rate at nav.t (lever-arm terms need it at the time of validity)
    Vec3 accel_n_mps2;
    Vec3 angular_accel_b_radps2;
  };
  void push_history();
  void inject(const StateVec& dx);

  NavigatorConfig cfg_;
  FilterObserver* observer_ = nullptr;
  Strapdown ins_;
  Nominal current_;
  /// Working storage, not state: a copy (the Navigator's replay checkpoints, ~60 KB each at
  /// 100 Hz) leaves it out.
  template <class T>
  struct Scratch {
    T value;
    Scratch() = default;
    Scratch(const Scratch&) {}
    Scratch& operator=(const Scratch&) { return *this; }
  };
  Scratch<Nominal> at_time_;  ///< nominal_at()'s answer for a past time
  StateMat P_;
  Scratch<StateMat> P_backup_;  ///< P before an update, for a numerical failure
  StateVec qc_;
  StateVec mask_;  ///< 1 = estimated, 0 = consider state
  ErrorModelTaus taus_;
  CovariancePropagator covariance_;
  /// A feedback's correction of the stored states (inject()): applied to the entries pushed in
  /// [begin, end) (push numbers), the latency window at the time.
  struct HistoryCorrection {
    double dlat_rad = 0.0, dlon_rad = 0.0, dh_m = 0.0;
    Vec3 dv_n_mps = Vec3::Zero();
    Quat dq = Quat::Identity();
    std::uint64_t begin = 0, end = 0;
    Time newest;  ///< time of entry end - 1
    void apply(NavState& s) const;
  };
  /// Fixed-capacity ring, allocated once. A copy (the Navigator's replay checkpoints) takes only
  /// the newest `keep` entries, the ones a measurement within max_latency_s can reach: the
  /// whole ring would be ~7x as much to copy at 100 Hz.
  /// Corrections are applied when an entry is read, not to the whole window at every update
  /// (~150 states at 100 Hz, for the one or two a later measurement reads): an entry is stored
  /// as pushed plus the corrections not in `pending`, and reading it applies those of `pending`
  /// that cover it in their order, the same operations in the same order as applying each to
  /// every entry at once. A correction whose entries are all beyond any measurement's reach is
  /// dropped; when `pending` is full its oldest is applied to its entries at once.
  struct HistoryRing {
    std::vector<HistoryEntry> entries;
    std::size_t head = 0, size = 0, keep = 0;
    std::uint64_t pushed = 0;  ///< entries ever pushed: the newest has push number pushed - 1
    static constexpr std::size_t kPending = 48;
    std::array<HistoryCorrection, kPending> pending;
    std::size_t pending_count = 0;
    /// Entry `i` from the newest, with the pending corrections applied.
    NavState corrected(std::size_t i) const;
    void add(const HistoryCorrection& c, double reach_s, Time now);
    HistoryEntry& newest(std::size_t i) { return entries[(head + entries.size() - 1 - i) % entries.size()]; }
    const HistoryEntry& newest(std::size_t i) const { return entries[(head + entries.size() - 1 - i) % entries.size()]; }
    HistoryRing() = default;
    HistoryRing(const HistoryRing&) = default;
    HistoryRing& operator=(const HistoryRing& o);
  };
  HistoryRing history_;
  /// P H^T and H of the last projected_covariance(), valid until P changes or the next update():
  /// that update takes it when its H is the same (the DVL's, with adaptive noise).
  Eigen::Matrix<double, sx::kN, 3> projected_PHt_;
  Eigen::Matrix<double, 3, sx::kN> projected_H_;
  bool projected_valid_ = false;
  bool initialised_ = false;
  bool gnss_bias_estimated_ = false;
  bool dvl_bias_estimated_ = false;
  double last_dt_s_ = 0.01;
  /// exp(-dt / tau) of the Gauss-Markov states (gyro, accel, GNSS, DVL bias, sound speed,
  /// current) for the interval decay_dt_s_.
  std::array<double, 6> decay_{};
  double decay_dt_s_ = -1.0;
  std::uint64_t imu_outages_ = 0;
  Vec3 last_f_b_ = Vec3::Zero();
  std::uint64_t numerical_resets_ = 0;
  Vec3 prev_avg_rate_ = Vec3::Zero();
  Vec3 prev2_avg_rate_ = Vec3::Zero();
  int rate_samples_ = 0;  ///< interval averages held (0..2) for the rate at the interval's end
};

}  // namespace nav
