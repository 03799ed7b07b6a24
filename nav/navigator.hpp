// SPDX-License-Identifier: Apache-2.0
// The navigation core's one entry point. The simulator, the replay tool and the daemon's
// 100 Hz thread all call it the same way:
//   Navigator nav(config);
//   nav.initialize(init)          // known start (sim, restart) -- or nav.start_alignment(...)
//   nav.propagate(imu_sample)     // every IMU sample, in time order
//   nav.update(measurement)       // whenever one arrives, stamped with its time of validity
//   nav.solution()                // snapshot after any call
//   nav.calibration()             // DVL calibration manager (calibrate / navigate, accept / reject)
// Pure and deterministic: no I/O, no threads, no clocks; no heap allocation per sample.
#pragma once
#include <memory>
#include <string>
#include <vector>

#include "nav/calibration_manager.hpp"
#include "nav/measurement_models.hpp"
#include "nav/config.hpp"
#include "nav/measurements.hpp"
#include "nav/navigator_state.hpp"
#include "nav/noise_scale.hpp"
#include "nav/solution.hpp"
#include "nav/surface_watch.hpp"

namespace nav {

/// A known starting state (e.g. from the simulator's truth, a restart, or an external alignment).
struct InitialState {
  Time t;
  Geodetic position;
  Vec3 velocity_n_mps = Vec3::Zero();
  Vec3 rpy_rad = Vec3::Zero();
  Vec3 sigma_position_ned_m = Vec3(5.0, 5.0, 5.0);
  Vec3 sigma_velocity_ned_mps = Vec3::Constant(0.1);
  Vec3 sigma_attitude_rad = Vec3(0.05 * kDegToRad, 0.05 * kDegToRad, 0.2 * kDegToRad);  ///< N, E, D tilt
  Vec3 gyro_bias_radps = Vec3::Zero();
  Vec3 accel_bias_mps2 = Vec3::Zero();
};

class EskfCore;  // the error-state filter (nav/eskf.hpp)
class FilterObserver;  // nav/filter_observer.hpp
class Aligner;   // alignment state machine (nav/alignment.hpp)
class InputLog;  // the inputs of the replay window (nav/input_log.hpp)
class HeldNavigatorState;

class Navigator {
 public:
  explicit Navigator(const NavigatorConfig& config, const DvlCalibration& stored = {});
  ~Navigator();
  Navigator(const Navigator&) = delete;
  Navigator& operator=(const Navigator&) = delete;

  /// Start from a known state: the filter runs at once (phase Navigating).
  void initialize(const InitialState& init);
  /// Start self-alignment at a roughly known position (GNSS or operator): moored
  /// gyrocompassing, or in-motion alignment once GNSS shows the vehicle under way.
  void start_alignment(Time t, const Geodetic& approximate_position);

  StepStatus propagate(const ImuSample& s);

  UpdateResult update(const GnssPosition& m);
  UpdateResult update(const GnssVelocity& m);
  UpdateResult update(const GnssHeading& m);
  UpdateResult update(const DvlVelocity& m);
  UpdateResult update(const Depth& m);
  /// The speed of sound at the DVL (sound-velocity sensor, the DVL's own report, or a CTD through
  /// nav/seawater.hpp). Kept, not a filter update: every DVL ping within
  /// dvl.sound_speed_max_age_s of it is rescaled by c / c_assumed (the DVL's reported assumed
  /// speed, else dvl.assumed_sound_speed_mps; neither: the DVL compensates itself and c is not
  /// applied), and the sound-speed state e then carries only c's own sigma. Accepted or
  /// RejectedInvalid (not finite, outside 1300-1800 m/s, sigma not positive).
  UpdateResult update(const SoundSpeed& m);
  /// Acoustic position fix at its time of validity (up to UsblSpec::max_delay_s old).
  UpdateResult update(const UsblPosition& m);

  const Solution& solution() const { return solution_; }
  CalibrationManager& calibration() { return *calibration_; }
  const CalibrationManager& calibration() const { return *calibration_; }
  const NavigatorConfig& config() const { return config_; }
  /// The filter itself, for tests and diagnostics (consistency checks read P).
  const EskfCore& filter() const { return *eskf_; }
  /// Every covariance operation of the filter from now on goes to `observer` (a smoother's
  /// recorder; nullptr: none, the default). Not owned.
  void set_filter_observer(FilterObserver* observer);

  /// The whole state (what a roll-back checkpoint holds) as plain values. It allocates: on the
  /// navigation thread hold_state() and let another thread turn the copy into values.
  void save_state(NavigatorState& out) const;
  /// Copies the present state into `into`, no allocation (the navigation thread, on request).
  void hold_state(HeldNavigatorState& into) const;
  /// Continue from a save_state() of a navigator with this configuration. False with `error`
  /// naming the field that does not fit: the navigator is then unchanged.
  bool restore_state(const NavigatorState& in, std::string& error);

 private:
  friend struct StateAccess;  // nav/navigator_state.cpp
  friend class HeldNavigatorState;
  void publish();
  bool filter_running() const { return solution_.phase == AlignPhase::Fine || solution_.phase == AlignPhase::Navigating; }
  UpdateResult finish(MeasurementKind k, const UpdateResult& r);
  /// Gate + update without counting (the caller counts the final outcome once).
  template <int M>
  UpdateResult try_update(MeasurementKind k, const Linearized<M>& m);
  template <int M>
  UpdateResult apply(MeasurementKind k, const Linearized<M>& m);
  /// The nominal state at t_valid, or nullptr with the (counted) rejection in `rejected`.
  const Nominal* nominal_for(MeasurementKind k, Time t_valid, UpdateResult& rejected);
  /// A GNSS velocity or heading while the antenna is under water or washing over: the counted
  /// RejectedUnavailable; else Accepted (go on).
  UpdateResult refuse_under_water(MeasurementKind k, Time t_valid);
  struct RejectionWatch {
    bool active = false;
    Time since;
    Vec3 last_y = Vec3::Zero();  ///< latest rejected innovation (DVL plausibility)
    bool steady = true;          ///< the rejected innovations have not jumped
    int rejections = 0;          ///< in the current run
  };
  /// apply() with the covariance reset for persistently rejected references: the position
  /// (GNSS position, depth; block sx::kPos) or velocity (GNSS velocity, DVL; sx::kVel) variance is widened to cover the
  /// innovation. `reset_allowed` false: the sensor itself is suspect, never reset for it.
  template <int M, class Linearize>
  UpdateResult apply_resettable(MeasurementKind k, Linearize linearize, Time t_valid, RejectionWatch& watch,
                                int block = 0, bool reset_allowed = true, int min_rejections = 0);

  NavigatorConfig config_;
  std::unique_ptr<EskfCore> eskf_;
  std::unique_ptr<Aligner> aligner_;
  std::unique_ptr<CalibrationManager> calibration_;
  Solution solution_;
  std::array<std::array<double, 4>, kMeasurementKinds> gates_{};  ///< [kind][dof]
  /// The latest measured speed of sound, and whether the latest DVL ping was rescaled by it.
  SoundSpeed sound_speed_;
  bool have_sound_speed_ = false;
  bool sound_speed_applied_ = false;
  /// Adaptive DVL noise, bottom track and water track apart (dvl.adaptive_noise).
  NoiseScaleEstimator dvl_noise_bottom_, dvl_noise_water_;
  double sound_speed_assumed_mps_ = 0.0;  ///< c_assumed of the latest rescaled ping
  /// Rescales the ping by the measured sound speed when one applies; switches the sound-speed
  /// state between "measured" and "modelled" when that changes.
  void apply_sound_speed(DvlVelocity& z, Time t_valid);
  RejectionWatch gnss_rejection_, gnss_velocity_rejection_, depth_rejection_, dvl_rejection_, usbl_rejection_;
  SurfaceWatch surface_;

  // Delayed measurements (docs/navigation.md, "Delayed measurements"): every input is logged
  // and the state is checkpointed every checkpoint_interval_s; a measurement older than
  // max_latency_s is inserted in the log where it would have arrived on time and the filter
  // rolled back to the checkpoint before it and run forward again. EVERY member above that an
  // input changes must be saved and restored by Checkpoint (navigator.cpp), or a replay
  // forgets it.
  struct Checkpoint;
  template <class M>
  UpdateResult deliver(const M& m);
  template <class M>
  UpdateResult replay_with(const M& m);
  /// Logging inputs (filter navigating, replay enabled); forgets the log when the calibration
  /// was started, accepted or rejected since (an operator's action is not replayed).
  bool recording();
  void forget_inputs();
  void save(Checkpoint& c) const;
  /// A checkpoint of the present (the next input logged is `next_seq`) when the newest is
  /// checkpoint_interval_s old.
  void checkpoint_if_due(std::uint64_t next_seq);
  void restore(const Checkpoint& c);
  StepStatus process(const ImuSample& s);
  UpdateResult process(const GnssPosition& m);
  UpdateResult process(const GnssVelocity& m);
  UpdateResult process(const GnssHeading& m);
  UpdateResult process(const DvlVelocity& m);
  UpdateResult process(const Depth& m);
  UpdateResult process(const SoundSpeed& m);
  UpdateResult process(const UsblPosition& m);
  std::unique_ptr<InputLog> log_;
  std::vector<Checkpoint> checkpoints_;  ///< ring, oldest at checkpoint_head_, allocated once
  std::size_t checkpoint_head_ = 0, checkpoint_count_ = 0;
  FilterObserver* observer_ = nullptr;  ///< told of checkpoints and roll-backs too
  std::uint32_t calibration_generation_ = 0;
};

/// A navigator's state copied aside (Navigator::hold_state), allocated once for a configuration:
/// the navigation thread copies into it, another thread turns it into values.
class HeldNavigatorState {
 public:
  explicit HeldNavigatorState(const NavigatorConfig& config);
  ~HeldNavigatorState();
  void save(NavigatorState& out) const;  ///< allocates
  const Solution& solution() const;

 private:
  friend class Navigator;
  std::unique_ptr<Navigator::Checkpoint> c_;
};

}  // namespace nav
