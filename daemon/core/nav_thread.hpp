// SPDX-License-Identifier: Apache-2.0
// The navigation thread: owns the NavEngine, fed by bounded SPSC queues from the I/O thread,
// publishes a NavSnapshot through a triple buffer and, after every step, the NMEA text that
// step is due to send (composed here so that it depends on the data only; the I/O thread hands
// it to the sinks). It never blocks on I/O and the I/O thread
// never blocks on it: a full queue refuses the value (counted), the snapshot is lock-free.
// Optionally SCHED_FIFO at a configured priority (a warning, and normal scheduling, when the
// privilege is missing).
#pragma once
#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <thread>

#include "daemon/core/engine_command.hpp"
#include "daemon/core/nav_engine.hpp"
#include "daemon/core/nmea_chunk.hpp"
#include "daemon/core/spsc_queue.hpp"
#include "daemon/core/triple_buffer.hpp"
#include "daemon/output/step_outputs.hpp"

namespace navd {

/// After an IMU step: the engine's snapshot into `snap` and the NMEA that step is due to send, on
/// the sample's UTC. The navigation thread and the replay both call it: the same bytes give the
/// same sentences.
template <class Emit>
void compose_step(const NavEngine& engine, const ImuInput& imu, NavSnapshot& snap, StepOutputs& outputs, Emit&& emit) {
  engine.fill(snap);
  std::optional<std::int64_t> utc;
  if (imu.utc_unix_ns) utc = *imu.utc_unix_ns + (snap.solution.t.ns - imu.sample.t.ns);
  outputs.compose(snap, utc, imu.t_rx.ns, emit);
}

class NavThread {
 public:
  using WarnFn = std::function<void(const std::string&)>;
  NavThread(const DaemonConfig& cfg, const nav::DvlCalibration& stored, WarnFn warn);
  ~NavThread();
  NavThread(const NavThread&) = delete;
  NavThread& operator=(const NavThread&) = delete;

  void start();
  void stop();  ///< joins

  /// What became of a command handed to push_command(); true when queued.
  struct CommandPush {
    enum Result { queued, queue_full, replies_full } result = queued;
    explicit operator bool() const { return result == queued; }
  };

  // Producer side (the I/O thread only).
  bool push_imu(const ImuInput& in);
  bool push_aiding(const AidingInput& in);
  /// Queues a command for the engine. A command is taken only when its reply is sure to reach
  /// the I/O thread: refused (replies_full, counted in reply_overflows()) while every slot of
  /// the reply queue belongs to a command still in flight or a reply not yet popped, so an
  /// executed command (an accepted calibration) is never left unanswered or unsaved.
  CommandPush push_command(const EngineCommand& cmd);
  /// Wakes the navigation thread (after a push). Any number of calls before it wakes count as
  /// one: an eventfd counter, which a non-blocking write saturates instead of overflowing.
  void wake();

  // Consumer side (the I/O thread only).
  /// Fetches the newest snapshot if one was published since the last call.
  bool poll_snapshot() { return snapshots_.update(); }
  const NavSnapshot& snapshot() const { return snapshots_.front(); }
  bool pop_reply(EngineReply& out);
  /// Commands refused because the replies not yet taken left no room for theirs.
  std::uint64_t reply_overflows() const { return reply_overflows_; }
  /// The NMEA composed by the steps since the last call, oldest first.
  bool pop_nmea(NmeaChunk& out) { return nmea_.try_pop(out); }
  /// Chunks lost because the I/O thread did not take them in time.
  std::uint64_t nmea_overflows() const { return nmea_overflows_.load(std::memory_order_relaxed); }

  /// A checkpoint for a recording's state marker: the navigation thread copies the engine's state
  /// at its next checkpoint point (NavEngine::hold_state; a copy into storage allocated once,
  /// nothing serialized there) and notifies; only from an IMU sample received at or after
  /// `not_before_rx_ns` (a recording's cut: the inputs before it are in the previous file).
  /// False when one is already asked for or held.
  bool request_state(std::int64_t not_before_rx_ns = 0);
  /// The asked-for state once held: the values and their solution (allocates, the I/O thread),
  /// then true; false while not held yet.
  bool take_state(EngineState& out, nav::Solution& solution);

  /// Readable (eventfd) whenever a snapshot or a reply was published: the I/O thread waits on it
  /// with Asio instead of polling, so an output leaves right after the step that made it.
  int notify_fd() const { return notify_fd_; }
  /// Clears the notification (I/O thread, after notify_fd() became readable).
  void clear_notification();

  /// Bumped by every loop turn of the navigation thread (watchdog: alive while it advances).
  std::uint64_t heartbeat() const { return heartbeat_.load(std::memory_order_relaxed); }
  /// The thread itself (its scheduling can be read back with pthread_getschedparam).
  std::thread::native_handle_type native_handle() { return thread_.native_handle(); }
  std::uint64_t imu_overflows() const { return imu_overflows_.load(std::memory_order_relaxed); }
  std::uint64_t aiding_overflows() const { return aiding_overflows_.load(std::memory_order_relaxed); }

 private:
  void run();
  void setup_realtime();
  void publish(double step_max_us);
  void compose_outputs(const ImuInput& imu, LatencyStamps stamps);
  void deliver_replies();
  void wait_for_wake();

  static constexpr std::size_t kCommandCapacity = 64;  // commands in flight (a pilot's, a few at a time)

  DaemonConfig cfg_;
  NavEngine engine_;
  WarnFn warn_;
  SpscQueue<ImuInput> imu_;
  SpscQueue<AidingInput> aiding_;
  SpscQueue<EngineCommand> commands_;
  SpscQueue<EngineReply> replies_;
  StepOutputs outputs_;
  SpscQueue<NmeaChunk> nmea_;
  NavSnapshot step_snapshot_;  // what the composers see after each step
  TripleBuffer<NavSnapshot> snapshots_;
  int wake_fd_ = -1;  // eventfd: written by wake(), waited on (with a timeout) and cleared by run()
  std::atomic<bool> running_{false};
  /// request_state()'s hand-off: kIdle -> kAsked (I/O thread) -> kHeld (navigation thread) ->
  /// kIdle (I/O thread, after reading the copy). Each side touches the copy only in its turn.
  enum : int { kIdle, kAsked, kHeld };
  std::atomic<int> state_request_{kIdle};
  std::atomic<std::int64_t> state_not_before_rx_ns_{0};
  std::atomic<std::uint64_t> heartbeat_{0};
  std::atomic<std::uint64_t> imu_overflows_{0}, aiding_overflows_{0}, nmea_overflows_{0};
  // I/O thread only: commands pushed and not yet answered by a popped reply (at most the reply
  // queue's capacity), and the commands refused for want of a reply slot.
  std::size_t commands_in_flight_ = 0;
  std::uint64_t reply_overflows_ = 0;
  std::uint64_t seq_ = 0;
  int notify_fd_ = -1;
  std::thread thread_;
};

}  // namespace navd
