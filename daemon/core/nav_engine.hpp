// SPDX-License-Identifier: Apache-2.0
// The navigation engine: the Navigator plus what turns a stream of queued inputs into a
// deterministic sequence of core calls. No threads, no clocks, no I/O: the live navigation
// thread and the replay run this same object, so a replay of the same bytes reproduces the
// live solution to the last digit.
//
// Order of application: IMU samples in the order given (the clock model guarantees increasing
// times). An aiding measurement or a command is held until an IMU sample has been propagated
// that is at or past its time of validity AND was received strictly after it (IMU t_rx >
// its t_rx), then applied (the core applies it at its time of validity through its state
// history). Both conditions depend only on the data: the I/O thread queues values in receive
// order, so a sample received after a measurement is always dequeued after it, whenever the
// navigation thread happens to wake up; a replay feeding the same records in the same order
// makes the same calls.
//
// Alignment starts at the first IMU sample once a position is known (configured, or the first
// GNSS fix seen); the core decides moored gyrocompassing or in-motion alignment.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "daemon/config/options.hpp"
#include "daemon/core/engine_command.hpp"
#include "daemon/core/nav_input.hpp"
#include "daemon/state/snapshot.hpp"
#include "nav/navigator.hpp"

namespace navd {

/// The engine's whole state at a checkpoint point (daemon/app/state_marker.hpp): the navigator's
/// and the engine's own (what it knows of the latest IMU sample and fixes, its counters).
struct EngineState {
  nav::NavigatorState navigator;
  nav::NavigatorState engine;
  /// The sensor channels' (their clock models) at the recording's cut, taken by the I/O thread
  /// (UtcClock::visit_state, names "utc.", and SensorChannel::visit_state, "channel.<index>.");
  /// empty: not taken.
  nav::NavigatorState channels;
};

class NavEngine {
 public:
  /// `stored` is the calibration from disk (or the uncalibrated prior when there is none).
  NavEngine(const DaemonConfig& cfg, const nav::DvlCalibration& stored);
  ~NavEngine();

  /// False when the sample is ignored (not after the latest one: the clock model never does
  /// that; or already in a restored checkpoint).
  bool on_imu(const ImuInput& in);
  /// Held (bounded; the oldest is dropped and counted when full) until its time comes.
  void on_aiding(const AidingInput& in);
  void on_command(const EngineCommand& cmd);
  /// Navigates from `state` at once (a recording's checkpoint, daemon/app/state_marker.hpp)
  /// instead of aligning; IMU samples not after state.t are ignored.
  void resume(const nav::InitialState& state);

  /// A checkpoint point is right after an IMU step with nothing held (every measurement and
  /// command received before that sample applied): then copies the whole state aside without
  /// allocating (the navigation thread, on request) and returns true; otherwise false.
  bool hold_state();
  /// What hold_state() copied and its solution; the caller keeps hold_state() from running meanwhile.
  void save_held_state(EngineState& out) const;
  const nav::Solution& held_solution() const;
  /// The present state (a replay's harness; allocates).
  bool save_state(EngineState& out) const;
  /// Continue exactly from a checkpoint (same configuration): IMU samples not after its sample
  /// and measurements and commands received before that sample's receive time are then ignored,
  /// they are in the state. False with `error` when it does not fit: the engine is unchanged.
  bool restore_state(const EngineState& in, std::string& error);

  /// Replies produced since the last call (moved out).
  std::vector<EngineReply>& replies() { return replies_; }

  /// Fills everything of the snapshot the engine knows (not the thread's timing fields).
  void fill(NavSnapshot& s) const;
  const nav::Navigator& navigator() const { return *nav_; }
  /// The filter's covariance operations go to `observer` (navpost's smoother), also after a
  /// realignment restarts the navigator. Not owned; nullptr (the default) for none.
  void set_filter_observer(nav::FilterObserver* observer) {
    filter_observer_ = observer;
    nav_->set_filter_observer(observer);
  }
  nav::Time last_imu_time() const { return last_imu_t_; }
  std::uint64_t pending_dropped() const { return pending_dropped_; }
  std::uint64_t imu_gaps() const { return imu_gaps_; }
  /// Alignments restarted because the IMU was silent longer than kMaxImuOutageS.
  std::uint64_t imu_realignments() const { return imu_realignments_; }
  static constexpr double kMaxImuOutageS = 10.0;

 private:
  struct Pending {
    nav::Time key;            // time of validity (command: receive time)
    nav::Time t_rx;           // receive time
    std::uint64_t order = 0;  // arrival order breaks ties
    bool is_command = false;
    AidingInput aiding;
    EngineCommand command;
  };
  void apply_due(nav::Time t, nav::Time t_rx);
  void apply(const AidingInput& in);
  void apply(const EngineCommand& cmd);
  void track(nav::MeasurementKind k, nav::Time t_valid, const nav::UpdateResult& r);
  void maybe_start_alignment(nav::Time t);
  void restart_navigator();
  NavMode mode() const;
  /// The engine's own state (not the navigator's), as hold_state() keeps it.
  struct Scalars {
    nav::DvlCalibration stored;
    std::array<LastUpdate, nav::kMeasurementKinds> last{};
    std::optional<nav::Geodetic> known_position;
    bool alignment_started = false, have_imu = false;
    nav::Time last_imu_t, last_imu_rx;
    std::optional<std::int64_t> last_imu_utc_ns;
    int gnss_satellites = -1;
    double gnss_hdop = -1.0, gnss_geoid_separation_m = 0.0;
    std::uint64_t order = 0, pending_dropped = 0, imu_gaps = 0, imu_realignments = 0;
  };
  Scalars scalars() const;
  static void visit(nav::StateArchive& a, Scalars& s);
  std::unique_ptr<nav::HeldNavigatorState> held_;  ///< allocated once: survives a realignment
  Scalars held_scalars_;
  /// After restore_state: inputs received before this are in the state.
  std::optional<nav::Time> resumed_rx_;

  DaemonConfig cfg_;
  nav::DvlCalibration stored_;
  std::unique_ptr<nav::Navigator> nav_;
  nav::FilterObserver* filter_observer_ = nullptr;
  std::vector<Pending> pending_;  // sorted by (key, order); capacity reserved once
  std::uint64_t order_ = 0;
  std::uint64_t pending_dropped_ = 0;
  std::uint64_t imu_gaps_ = 0;
  std::uint64_t imu_realignments_ = 0;
  std::vector<EngineReply> replies_;
  std::array<LastUpdate, nav::kMeasurementKinds> last_{};
  std::optional<nav::Geodetic> known_position_;  // for alignment
  bool alignment_started_ = false;
  nav::Time last_imu_t_;
  nav::Time last_imu_rx_;
  std::optional<std::int64_t> last_imu_utc_ns_;  ///< the newest IMU sample's UTC (absent while unknown)
  int gnss_satellites_ = -1;  ///< of the last GNSS fix received, for the GGA we send
  double gnss_hdop_ = -1.0;
  double gnss_geoid_separation_m_ = 0.0;  ///< of the last fix applied; the configured one before any
  bool have_imu_ = false;
};

}  // namespace navd
