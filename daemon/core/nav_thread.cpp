// SPDX-License-Identifier: Apache-2.0
#include "daemon/core/nav_thread.hpp"
#include "drivers/common/errno_text.hpp"

#include <poll.h>
#include <pthread.h>
#include <sched.h>
#include <sys/eventfd.h>
#include <unistd.h>

#include <chrono>
#include <cstring>

namespace navd {

NavThread::NavThread(const DaemonConfig& cfg, const nav::DvlCalibration& stored, WarnFn warn)
    : cfg_(cfg),
      engine_(cfg, stored),
      warn_(std::move(warn)),
      imu_(cfg.imu_queue_capacity),
      aiding_(cfg.aiding_queue_capacity),
      commands_(kCommandCapacity),
      replies_(kCommandCapacity),
      outputs_(cfg.outputs),
      // 1024 chunks: at a 10 Hz output rate the I/O thread may stall 100 s (10 s at 10x)
      // before a sentence is lost.
      nmea_(cfg.outputs.empty() ? 2 : 1024),
      wake_fd_(eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)),
      notify_fd_(eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC)) {}

NavThread::~NavThread() {
  stop();
  if (notify_fd_ >= 0) close(notify_fd_);
  if (wake_fd_ >= 0) close(wake_fd_);
}

void NavThread::wake() {
  const std::uint64_t one = 1;
  // EAGAIN only when the counter is at its maximum: the thread is due to wake anyway.
  if (wake_fd_ >= 0) static_cast<void>(write(wake_fd_, &one, sizeof one));
}

void NavThread::wait_for_wake() {
  // 50 ms at most: the loop turns (and bumps the heartbeat) even when nothing arrives. Without
  // the eventfd (creation failed) the timeout alone paces the loop.
  pollfd p{wake_fd_, POLLIN, 0};
  if (poll(&p, 1, 50) > 0) {
    std::uint64_t n = 0;
    static_cast<void>(read(wake_fd_, &n, sizeof n));  // resets the counter: all wakes so far served
  }
}

void NavThread::clear_notification() {
  std::uint64_t n = 0;
  if (notify_fd_ >= 0) static_cast<void>(read(notify_fd_, &n, sizeof n));  // EAGAIN when already clear
}

void NavThread::start() {
  if (running_.exchange(true)) return;
  thread_ = std::thread([this] { run(); });
}

void NavThread::stop() {
  if (!running_.exchange(false)) return;
  wake();
  if (thread_.joinable()) thread_.join();
}

bool NavThread::push_imu(const ImuInput& in) {
  if (imu_.try_push(in)) return true;
  imu_overflows_.fetch_add(1, std::memory_order_relaxed);
  return false;
}

bool NavThread::push_aiding(const AidingInput& in) {
  if (aiding_.try_push(in)) return true;
  aiding_overflows_.fetch_add(1, std::memory_order_relaxed);
  return false;
}

NavThread::CommandPush NavThread::push_command(const EngineCommand& cmd) {
  // Every command in flight owns a slot of the reply queue, so the navigation thread can always
  // deliver the reply of a command it executed.
  if (commands_in_flight_ >= replies_.capacity()) {
    ++reply_overflows_;
    return {CommandPush::replies_full};
  }
  if (!commands_.try_push(cmd)) return {CommandPush::queue_full};
  ++commands_in_flight_;
  return {CommandPush::queued};
}

bool NavThread::pop_reply(EngineReply& out) {
  if (!replies_.try_pop(out)) return false;
  --commands_in_flight_;
  return true;
}

bool NavThread::request_state(std::int64_t not_before_rx_ns) {
  if (state_request_.load(std::memory_order_acquire) != kIdle) return false;
  state_not_before_rx_ns_.store(not_before_rx_ns, std::memory_order_relaxed);
  int idle = kIdle;
  if (!state_request_.compare_exchange_strong(idle, kAsked, std::memory_order_acq_rel)) return false;
  wake();
  return true;
}

bool NavThread::take_state(EngineState& out, nav::Solution& solution) {
  if (state_request_.load(std::memory_order_acquire) != kHeld) return false;
  engine_.save_held_state(out);
  solution = engine_.held_solution();
  state_request_.store(kIdle, std::memory_order_release);
  return true;
}

void NavThread::deliver_replies() {
  // The reply queue has a slot for each of them (push_command's rule); a reply that still finds
  // it full waits here for the next turn instead of being dropped.
  std::vector<EngineReply>& done = engine_.replies();
  std::size_t sent = 0;
  while (sent < done.size() && replies_.try_push(done[sent])) ++sent;
  done.erase(done.begin(), done.begin() + static_cast<std::ptrdiff_t>(sent));
}

void NavThread::setup_realtime() {
  const RealtimeOptions& rt = cfg_.realtime;
  if (rt.priority > 0) {
    sched_param sp{};
    sp.sched_priority = rt.priority;
    const int err = pthread_setschedparam(pthread_self(), SCHED_FIFO, &sp);
    if (err != 0 && warn_)
      warn_(std::string("navigation thread: SCHED_FIFO priority ") + std::to_string(rt.priority) +
            " not permitted (" + drivers::errno_text(err) + "): running with normal scheduling");
  }
  if (rt.cpu >= 0) {
    cpu_set_t set;
    CPU_ZERO(&set);
    CPU_SET(rt.cpu, &set);
    const int err = pthread_setaffinity_np(pthread_self(), sizeof(set), &set);
    if (err != 0 && warn_) warn_(std::string("navigation thread: cannot pin to cpu ") + std::to_string(rt.cpu) + ": " + drivers::errno_text(err));
  }
}

void NavThread::publish(double step_max_us) {
  NavSnapshot& s = snapshots_.back();
  engine_.fill(s);
  s.seq = ++seq_;
  s.imu_queue_overflows = imu_overflows_.load(std::memory_order_relaxed);
  s.aiding_queue_overflows = aiding_overflows_.load(std::memory_order_relaxed) + engine_.pending_dropped();
  s.steps = s.solution.counters.imu_samples;
  s.step_time_max_us = step_max_us;
  snapshots_.publish();
  const std::uint64_t one = 1;
  if (notify_fd_ >= 0) static_cast<void>(write(notify_fd_, &one, sizeof one));  // never blocks: EFD_NONBLOCK
}

void NavThread::compose_outputs(const ImuInput& imu, LatencyStamps stamps) {
  if (outputs_.size() == 0) return;
  bool any = false;
  compose_step(engine_, imu, step_snapshot_, outputs_, [&](std::size_t i, const NmeaBatch& b) {
    stamps.composed_ns = trace_clock_ns();
    split_into_chunks(b.text, static_cast<std::uint16_t>(i), static_cast<std::uint32_t>(b.refused), imu.t_rx.ns, stamps,
                      [&](const NmeaChunk& c) {
                        if (!nmea_.try_push(c)) nmea_overflows_.fetch_add(1, std::memory_order_relaxed);
                      });
    any = true;
  });
  if (any) {
    const std::uint64_t one = 1;
    if (notify_fd_ >= 0) static_cast<void>(write(notify_fd_, &one, sizeof one));  // never blocks: EFD_NONBLOCK
  }
}

void NavThread::run() {
  setup_realtime();
  using clock = std::chrono::steady_clock;
  double step_max_us = 0.0;
  auto window_start = clock::now();
  ImuInput imu;
  AidingInput aid;
  EngineCommand cmd;
  publish(0.0);
  while (running_.load(std::memory_order_acquire)) {
    wait_for_wake();
    heartbeat_.fetch_add(1, std::memory_order_relaxed);
    bool changed = false;
    while (commands_.try_pop(cmd)) { engine_.on_command(cmd); changed = true; }
    while (aiding_.try_pop(aid)) { engine_.on_aiding(aid); changed = true; }
    while (imu_.try_pop(imu)) {
      // Aiding and commands that arrived while we were stepping join before the next sample:
      // the I/O thread queued them before this sample (popping it makes them visible), so the
      // engine must hold them before it steps, exactly as a replay feeding the records in order.
      while (commands_.try_pop(cmd)) engine_.on_command(cmd);
      while (aiding_.try_pop(aid)) engine_.on_aiding(aid);
      LatencyStamps stamps;
      stamps.queued_ns = imu.queued_trace_ns;
      stamps.dequeued_ns = trace_clock_ns();
      engine_.on_imu(imu);
      stamps.stepped_ns = trace_clock_ns();
      const double us = static_cast<double>(stamps.stepped_ns - stamps.dequeued_ns) * 1e-3;
      if (us > step_max_us) step_max_us = us;
      compose_outputs(imu, stamps);
      changed = true;
      // After the step's output: the copy (tens of microseconds) does not delay that sample.
      if (state_request_.load(std::memory_order_acquire) == kAsked &&
          imu.t_rx.ns >= state_not_before_rx_ns_.load(std::memory_order_relaxed) && engine_.hold_state()) {
        state_request_.store(kHeld, std::memory_order_release);
        const std::uint64_t one = 1;
        if (notify_fd_ >= 0) static_cast<void>(write(notify_fd_, &one, sizeof one));
      }
    }
    deliver_replies();
    const auto now = clock::now();
    if (changed) publish(step_max_us);
    if (now - window_start > std::chrono::seconds(1)) {
      window_start = now;
      step_max_us = 0.0;
    }
  }
}

}  // namespace navd
