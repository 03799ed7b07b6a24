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
#include <semaphore>
#include <string>
#include <thread>

#include "daemon/core/engine_command.hpp"
#include "daemon/core/nav_engine.hpp"
#include "daemon/core/nmea_chunk.hpp"
#include "daemon/core/spsc_queue.hpp"
#include "daemon/core/triple_buffer.hpp"
#include "daemon/output/step_outputs.hpp"

namespace navd {

class NavThread {
 public:
  using WarnFn = std::function<void(const std::string&)>;
  NavThread(const DaemonConfig& cfg, const nav::DvlCalibration& stored, WarnFn warn);
  ~NavThread();
  NavThread(const NavThread&) = delete;
  NavThread& operator=(const NavThread&) = delete;

  void start();
  void stop();  ///< joins

  // Producer side (the I/O thread only).
  bool push_imu(const ImuInput& in);
  bool push_aiding(const AidingInput& in);
  bool push_command(const EngineCommand& cmd);
  void wake() { wake_.release(); }

  // Consumer side (the I/O thread only).
  /// Fetches the newest snapshot if one was published since the last call.
  bool poll_snapshot() { return snapshots_.update(); }
  const NavSnapshot& snapshot() const { return snapshots_.front(); }
  bool pop_reply(EngineReply& out) { return replies_.try_pop(out); }
  /// The NMEA composed by the steps since the last call, oldest first.
  bool pop_nmea(NmeaChunk& out) { return nmea_.try_pop(out); }
  /// Chunks lost because the I/O thread did not take them in time.
  std::uint64_t nmea_overflows() const { return nmea_overflows_.load(std::memory_order_relaxed); }

  /// Readable (eventfd) whenever a snapshot or a reply was published: the I/O thread waits on it
  /// with Asio instead of polling, so an output leaves right after the step that made it.
  int notify_fd() const { return notify_fd_; }
  /// Clears the notification (I/O thread, after notify_fd() became readable).
  void clear_notification();

  /// Bumped by every loop turn of the navigation thread (watchdog: alive while it advances).
  std::uint64_t heartbeat() const { return heartbeat_.load(std::memory_order_relaxed); }
  std::uint64_t imu_overflows() const { return imu_overflows_.load(std::memory_order_relaxed); }
  std::uint64_t aiding_overflows() const { return aiding_overflows_.load(std::memory_order_relaxed); }

 private:
  void run();
  void setup_realtime();
  void publish(double step_max_us);
  void compose_outputs(const ImuInput& imu);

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
  std::binary_semaphore wake_{0};
  std::atomic<bool> running_{false};
  std::atomic<std::uint64_t> heartbeat_{0};
  std::atomic<std::uint64_t> imu_overflows_{0}, aiding_overflows_{0}, reply_overflows_{0}, nmea_overflows_{0};
  std::uint64_t seq_ = 0;
  int notify_fd_ = -1;
  std::thread thread_;
};

}  // namespace navd
