// SPDX-License-Identifier: Apache-2.0
// Byte transports (serial, TCP client, UDP receiver) on Boost.Asio.
// A transport only moves bytes: each completed read is stamped once with
// CLOCK_MONOTONIC (architecture.md, "stamp at the I/O edge") and handed to the
// sink as an RxChunk on the I/O thread. Errors are logged (rate-limited) and
// retried with back-off; nothing throws at run time.
//
// Threading: construct with make_shared (handlers keep the object alive);
// call start()/stop() on the I/O thread (or before io_context::run()).
#pragma once
#include <chrono>
#include <cstdint>
#include <functional>
#include <string>
#include <string_view>

#include "drivers/common/mono_clock.hpp"
#include "drivers/common/rx_chunk.hpp"

namespace drivers {

/// Receives every chunk; the span is valid only during the call.
using RxSink = std::function<void(const RxChunk&)>;
/// Receives one line of log text (already rate-limited by the transport).
using LogFn = std::function<void(std::string_view)>;
/// Monotonic clock in ns; injectable so tests can check the stamping.
using MonoClockFn = std::function<MonoTimeNs()>;

/// Exponential reconnect back-off: initial, doubling, capped.
struct BackoffOptions {
  std::chrono::milliseconds initial{100};
  std::chrono::milliseconds max{5000};
};

struct TransportHooks {
  RxSink sink;
  LogFn log;                           // may be empty: errors are then dropped
  MonoClockFn clock = mono_now_ns;     // stamp source
  std::chrono::milliseconds log_interval{2000};  // same message at most this often
  /// After every successful open/connect (the first included), before any byte of it reaches
  /// `sink`, with its count (TransportStats::opens): a count above 1 is a reopen, where a frame
  /// cut by the loss must be dropped, not glued to the new bytes. May be empty.
  std::function<void(std::uint64_t opens)> on_open;
};

/// Counters, read on the I/O thread.
struct TransportStats {
  std::uint64_t chunks = 0;
  std::uint64_t bytes = 0;
  std::uint64_t opens = 0;       // successful opens/connects (first one included)
  std::uint64_t failures = 0;    // failed opens/connects and read errors
};

class Transport {
 public:
  virtual ~Transport() = default;
  virtual void start() = 0;
  /// Cancels everything; pending handlers finish with operation_aborted.
  virtual void stop() = 0;
  virtual std::string_view name() const = 0;
  virtual const TransportStats& stats() const = 0;
};

}  // namespace drivers
