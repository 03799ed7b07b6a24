// SPDX-License-Identifier: Apache-2.0
// DVL calibration manager: navigate mode (stored calibration held as consider states with its
// small uncertainty) and calibrate mode (states restarted with the prior uncertainty and
// estimated online). Publishes, for the operator's wizard: state with reason, per-parameter
// estimate / sigma / information gained / spread over the stability window / verdict with
// hysteresis, manoeuvre progress and coverage, and the next instruction to the pilot.
// Accept folds the (selected) estimates into the stored calibration; reject restores it.
// The stored calibration is never lost: it changes only in accept() and set_stored().
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "nav/config.hpp"
#include "nav/solution.hpp"
#include "nav/time.hpp"

namespace nav {

class EskfCore;

enum class CalibrationMode : std::uint8_t { Navigate, Calibrate };
enum class CalibrationState : std::uint8_t { Idle, WaitingForPreconditions, Collecting, Converged };
enum class CalibrationReason : std::uint8_t {
  None,
  NotAligned,            ///< INS not in fine alignment yet
  NoGnss,                ///< no accepted GNSS position within aiding_gap_s
  GnssReacquiring,       ///< GNSS just returned after a gap: distrusted for a while
  GnssPoorQuality,       ///< too few satellites or HDOP too high
  NoBottomLock,          ///< no valid DVL velocity within aiding_gap_s
  SigmaAboveThreshold,   ///< a required parameter's sigma is still above its threshold
  NotStable,             ///< sigma fine but the estimate still moves more than the band
  WindowNotFilled,       ///< not yet a full stability window of data
  OutOfBounds,           ///< an estimate outside the sanity bounds
  DriftAboveTarget,      ///< the dead-reckoning drift it implies is above target_drift_percent_dt
  /// The depth sensor puts the GNSS antenna under water (Solution::surface_state) and no GNSS
  /// fix came within aiding_gap_s: the DVL alone cannot separate its mounting from the drift.
  Submerged,
};
const char* to_string(CalibrationMode m);
const char* to_string(CalibrationState s);
const char* to_string(CalibrationReason r);

/// The next instruction to the pilot, as a code (the text is to_string(), the protocol's stable
/// identifier is code_name()).
enum class PilotInstruction : std::uint8_t {
  None,                  ///< not calibrating
  WaitAlignment,
  WaitGnssFix,
  WaitGnssSettling,
  WaitGnssQuality,
  WaitBottomLock,
  ReviewAndAccept,
  GetUnderWay,
  StarboardLoop,
  PortLoop,
  StraightLeg,
  ChangeSpeed,
  KeepTurningBothWays,   ///< roll (alpha) is the weakest
  KeepGoingStraight,     ///< pitch (beta)
  KeepTurning,           ///< heading (gamma)
  VarySpeed,             ///< scale factor
};
const char* to_string(PilotInstruction i);
const char* code_name(PilotInstruction i);

enum class ParameterVerdict : std::uint8_t { Poor, Improving, Good, InsufficientExcitation };
const char* to_string(ParameterVerdict v);

/// Indices into the four calibration parameters.
enum CalParam : int { kAlpha = 0, kBeta = 1, kGamma = 2, kScale = 3 };
const char* cal_param_name(int i);

struct ParameterStatus {
  double estimate = 0.0;       ///< rad for angles, - for the scale factor
  double sigma = 0.0;
  double prior_sigma = 0.0;
  /// sigma needed for convergence; for the scale factor hypot(configured, floor), the floor being
  /// what the modelled sound-speed drift leaves (scale_factor_sigma_floor)
  double threshold = 0.0;
  double information_ratio = 1.0;  ///< prior sigma / current sigma
  double spread = 0.0;         ///< max - min of the estimate over the stability window
  bool required = true;        ///< part of the convergence decision
  ParameterVerdict verdict = ParameterVerdict::Poor;
};

struct ManoeuvreProgress {
  double elapsed_s = 0.0;      ///< since start_calibration (collecting and paused)
  double collecting_s = 0.0;   ///< time with preconditions met
  double distance_m = 0.0;
  double speed_mps = 0.0;
  double heading_turned_rad = 0.0;   ///< signed, unwrapped (positive = starboard)
  double port_turned_rad = 0.0;
  double starboard_turned_rad = 0.0;
  double loops = 0.0;                ///< total turned / 360 deg
  int straight_legs = 0;             ///< straight segments >= 30 s
  double min_speed_mps = 0.0, max_speed_mps = 0.0;  ///< while collecting
  int gaps = 0;                      ///< pauses for lost aiding
};

struct CalibrationStatus {
  CalibrationMode mode = CalibrationMode::Navigate;
  CalibrationState state = CalibrationState::Idle;
  CalibrationReason reason = CalibrationReason::None;
  bool paused = false;
  Time started;
  double convergence_time_s = -1.0;  ///< since start, when first converged (-1: never)
  /// The dead-reckoning drift the calibration in the filter implies, % of distance travelled at
  /// 1 sigma (nav/predicted_drift.hpp); -1 until computed.
  double predicted_drift_percent_dt = -1.0;
  double progress = 0.0;             ///< information gathered, 0..1; 1 only when converged
  std::array<ParameterStatus, 4> params{};
  int weakest = kAlpha;              ///< parameter with the least information gained
  /// Parameters left out of the convergence decision because the manoeuvre has not excited
  /// them (their sigma still near the prior): a "converged" with any of these set covers only
  /// the others.
  std::array<bool, 4> excluded{};
  ManoeuvreProgress manoeuvre;
  const char* instruction = "";      ///< to_string(instruction_code)
  PilotInstruction instruction_code = PilotInstruction::None;
  DvlCalibration stored;
  DvlCalibration estimate;
  std::uint32_t generation = 0;      ///< bumps on every accept/reject/start (for persistence)
  /// Continued from a checkpoint after a navd restart (resume_calibration): the estimates and
  /// sigma came back as the prior, their cross-covariances with the rest of the state did not.
  bool resumed = false;
  /// Samples pushed into the stability window this session (one per second of collecting): a
  /// reader that sees each increment and window_last then can rebuild the window.
  std::uint64_t window_pushes = 0;
  std::array<double, 4> window_last{};  ///< the newest of them (alpha, beta, gamma in rad, k)
};

/// What a calibration in progress needs to continue after a restart (a checkpoint's content).
struct CalibrationResume {
  DvlCalibration estimate;       ///< values and sigma when checkpointed
  ManoeuvreProgress manoeuvre;   ///< what had been driven so far
  double convergence_time_s = -1.0;
  /// The stability window's samples (alpha, beta, gamma in rad, k), oldest first; empty: the
  /// window starts over. Only the newest stability_window_length() are used.
  std::vector<std::array<double, 4>> window;
};

/// Samples in the stability window (1 Hz over stable_window_s, both ends included).
std::size_t stability_window_length(const CalibrationConfig& cfg);

struct AcceptResult {
  bool ok = false;
  const char* reason = "";
  DvlCalibration old_calibration;
  DvlCalibration new_calibration;
  std::array<bool, 4> accepted{};  ///< which of alpha, beta, gamma, k were taken
  std::array<bool, 4> kept_unexcited{};  ///< selected but not excited: the stored value was kept
  Time data_start, data_end;       ///< the calibration's data window (for persistence)
  ManoeuvreProgress manoeuvre;     ///< what was driven to get it
};

/// The smallest sigma of the constant scale factor k after `collecting_s` of data when the DVL's
/// sound-speed scale error is a stationary Gauss-Markov process (sigma, tau) that multiplies the
/// same vector as k: even a noise-free observation of k + e only averages e down to
/// sigma / sqrt(1 + T / (2 tau)). Combined with the prior; 0 when no drift is modelled.
double scale_factor_sigma_floor(double prior_sigma, double sound_speed_sigma, double sound_speed_tau_s,
                                double collecting_s);

class CalibrationManager {
 public:
  friend struct StateAccess;  // a recording's checkpoint (nav/navigator_state.cpp)
  CalibrationManager(const CalibrationConfig& cfg, EskfCore& eskf, const DvlCalibration& stored);

  /// Restart the DVL states from the stored values with the prior uncertainty; estimate online.
  void start_calibration(Time t);
  /// Continue a calibration that a restart interrupted: calibrate mode with `r.estimate` (values
  /// and sigma) as the prior instead of the configured one, the manoeuvre counters restored.
  /// Progress and verdicts still measure against the configured prior, so the pilot's bar does
  /// not fall back to zero. Refused (false) for non-finite or out-of-bounds values or sigma.
  bool resume_calibration(Time t, const CalibrationResume& r);
  /// Fold the estimates selected by `which` (alpha, beta, gamma, k) into the stored calibration
  /// and return to navigate mode. Refused (with reason) unless every selected parameter is
  /// converged and inside the sanity bounds, or `force` is set. A selected parameter the
  /// manoeuvre has not excited (ParameterStatus::required false) keeps its stored value unless
  /// `include_unexcited` is set: its estimate is still essentially the prior.
  AcceptResult accept(std::array<bool, 4> which = {true, true, true, true}, bool force = false,
                      bool include_unexcited = false);
  /// Abandon the calibration: the stored calibration is restored into the filter.
  void reject();
  /// Replace the stored calibration (e.g. loaded from disk at boot); applied in navigate mode.
  void set_stored(const DvlCalibration& cal);
  const DvlCalibration& stored() const { return stored_; }

  /// Called by the Navigator after every IMU step and every measurement.
  void on_step(const Solution& sol);
  void on_measurement(MeasurementKind kind, UpdateStatus status, Time t);
  /// GNSS quality of the latest fix (satellites and HDOP as reported; -1 = unknown).
  void on_gnss_quality(int satellites, double hdop);

  const CalibrationStatus& status() const { return status_; }
  CalibrationMode mode() const { return status_.mode; }

 private:
  struct ParameterCheck {
    bool bounded = false, sigma_ok = false, stable = false;
    double progress = 0.0;  ///< information gathered toward the threshold, 0..1
  };
  void evaluate(const Solution& sol);
  ParameterCheck evaluate_parameter(int i, double value, double sigma, double threshold, double band,
                                    bool window_full);
  void decide_state(const Solution& sol, bool in_bounds, bool all_sigma, bool window_full, bool all_stable,
                    bool drift_ok);
  double scale_factor_floor() const;  ///< scale_factor_sigma_floor for this calibration so far
  std::array<double, 4> thresholds() const;
  std::array<double, 4> stable_bands() const;
  void push_window(const std::array<double, 4>& v);
  double window_spread(int i) const;
  bool within_bounds(int i, double value) const;
  void track_manoeuvre(const Solution& sol, double dt);
  void update_preconditions(const Solution& sol);
  void apply_to_filter(const DvlCalibration& cal, bool estimated);
  /// A fresh status (navigate mode, generation bumped) holding the stored calibration.
  void restart_status(const DvlCalibration& estimate);
  void show_in_use(const DvlCalibration& cal);
  PilotInstruction next_instruction() const;
  void set_instruction();

  CalibrationConfig cfg_;
  EskfCore* eskf_;  // a pointer: copies (the Navigator's replay checkpoints) keep steering the live filter
  DvlCalibration stored_;
  CalibrationStatus status_;
  // Stability window: 1 Hz samples of the four estimates, fixed ring allocated once.
  std::vector<std::array<double, 4>> window_;
  std::size_t window_head_ = 0, window_size_ = 0;
  Time last_eval_;
  Time last_step_;
  bool have_last_step_ = false;
  bool rebase_start_ = false;  ///< resumed: date the start back by the restored elapsed time
  /// Resumed: the scale factor's floor starts from the restored sigma and counts only the data
  /// since the resume (the sound-speed correlation before it is lost with the cross-covariances).
  double floor_prior_sigma_ = 0.0;
  double floor_collecting_offset_s_ = 0.0;
  double last_yaw_rad_ = 0.0;
  double straight_s_ = 0.0;
  bool in_straight_ = false;
  Time last_gnss_;
  Time last_dvl_;
  Time gnss_gap_end_;
  bool seen_gnss_ = false, seen_dvl_ = false, gnss_gap_ = false;
  bool gnss_quality_ok_ = true;
  std::array<ParameterVerdict, 4> verdict_{};
};

}  // namespace nav
