// SPDX-License-Identifier: Apache-2.0
// Stalls a real NavThread from the outside, wherever it is in its loop, and lets it go again.
// The thread's id comes from its warning callback: asked to pin itself to a CPU that does not
// exist, the navigation thread warns from its own thread at start. A signal sent to that thread
// alone runs a handler that holds it until released (the rest of the process runs on).
#pragma once
#include <pthread.h>
#include <sched.h>
#include <signal.h>
#include <time.h>

#include <atomic>
#include <chrono>
#include <string>
#include <thread>

#include "daemon/core/nav_thread.hpp"

namespace nav_thread_stall {

inline std::atomic<bool> g_hold{false};
inline std::atomic<bool> g_held{false};

inline void hold_handler(int) {
  g_held.store(true);
  const timespec ms{0, 1'000'000};
  while (g_hold.load()) nanosleep(&ms, nullptr);  // async-signal-safe
  g_held.store(false);
}

class Staller {
 public:
  /// The configuration that makes the navigation thread say who it is (an impossible CPU pin).
  static void prepare(navd::DaemonConfig& cfg) { cfg.realtime.cpu = CPU_SETSIZE - 1; }

  Staller() {
    struct sigaction sa {};
    sa.sa_handler = hold_handler;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGUSR2, &sa, nullptr);
  }
  /// The warning callback for the NavThread: remembers the thread that calls it.
  navd::NavThread::WarnFn warn() {
    return [this](const std::string&) {
      tid_ = pthread_self();
      known_.store(true);
    };
  }
  bool known() const { return known_.load(); }
  /// Holds the navigation thread; true once it is held.
  bool stall(std::chrono::milliseconds timeout = std::chrono::seconds(60)) {
    if (!known()) return false;
    g_hold.store(true);
    pthread_kill(tid_, SIGUSR2);
    return wait([] { return g_held.load(); }, timeout);
  }
  /// Lets it go; true once the handler returned.
  bool release(std::chrono::milliseconds timeout = std::chrono::seconds(60)) {
    g_hold.store(false);
    return wait([] { return !g_held.load(); }, timeout);
  }
  ~Staller() { g_hold.store(false); }

 private:
  template <class Pred>
  static bool wait(Pred pred, std::chrono::milliseconds timeout) {
    const auto end = std::chrono::steady_clock::now() + timeout;
    while (!pred() && std::chrono::steady_clock::now() < end) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return pred();
  }
  pthread_t tid_{};
  std::atomic<bool> known_{false};
};

}  // namespace nav_thread_stall
