// SPDX-License-Identifier: Apache-2.0
// Opening a serial port by path and reopening it after a failure, shared by the serial input
// transport and the NMEA serial output: 8N1, no flow control, raw (Asio puts the tty in raw mode
// on open); after a failure the port is closed and opened again with exponential back-off, so a
// USB adapter that is unplugged and plugged back in (EIO, then a new open) is picked up again.
#pragma once
#include <optional>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/serial_port.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/system/error_code.hpp>

#include "drivers/transport/backoff.hpp"

namespace drivers {

/// Which step failed ("open DEVICE" or "configure DEVICE") and why.
struct SerialOpenFailure {
  std::string what;
  boost::system::error_code ec;
};

class SerialPortOpener {
 public:
  SerialPortOpener(boost::asio::io_context& io, std::string device, unsigned baud, BackoffOptions backoff);

  /// Opens and configures the port. Success resets the back-off; a failure leaves it closed.
  std::optional<SerialOpenFailure> open();
  /// Closes the port after a failure and calls then() after the next back-off delay, unless
  /// stop() runs first.
  template <class F>
  void close_and_retry(F then) {
    close();
    after_backoff(timer_, backoff_, std::move(then));
  }
  /// Closes the port (pending I/O completes with operation_aborted).
  void close();
  /// Cancels a pending retry and closes the port.
  void stop();

  boost::asio::serial_port& port() { return port_; }
  bool is_open() const { return port_.is_open(); }
  const std::string& device() const { return device_; }
  unsigned baud() const { return baud_; }

 private:
  std::string device_;
  unsigned baud_;
  Backoff backoff_;
  boost::asio::serial_port port_;
  boost::asio::steady_timer timer_;
};

}  // namespace drivers
