// SPDX-License-Identifier: Apache-2.0
// Where composed NMEA sentences go: a UDP destination, a TCP server's clients, a serial port.
// Used on the I/O thread only; nothing throws at run time (errors are counted and logged).
// Implementations are created with std::make_shared: their Asio handlers keep them alive until
// stop() has cancelled everything.
#pragma once

#include <string_view>

#include "daemon/state/health.hpp"

namespace navd {

class NmeaSink {
 public:
  virtual ~NmeaSink() = default;
  /// Opens/binds; a failure is logged and retried (serial) or reported in health, never thrown.
  virtual void start() = 0;
  /// Closes everything; pending handlers finish with operation_aborted.
  virtual void stop() = 0;
  /// One or more complete sentences (CR LF terminated). Never blocks.
  virtual void send(std::string_view sentences) = 0;
  /// SIGHUP: close and open again (a re-plugged serial adapter, a changed route).
  virtual void reopen() = 0;
  /// Adds this sink's state and counters (name, sink kind and endpoint set by the sink).
  virtual void fill(OutputHealth& h) const = 0;
};

/// Number of CR LF terminated sentences in text.
std::size_t count_sentences(std::string_view text) noexcept;

}  // namespace navd
