// SPDX-License-Identifier: Apache-2.0
// Serial port reader (8N1, no flow control) that survives the device going
// away: on open failure or read error (a USB adapter unplugged gives EIO/EOF)
// the port is closed and reopened by path with exponential back-off
// (drivers/transport/serial_port_opener.hpp).
#pragma once
#include <array>
#include <memory>
#include <string>

#include <boost/asio/io_context.hpp>

#include "drivers/transport/backoff.hpp"
#include "drivers/transport/rate_limited_log.hpp"
#include "drivers/transport/serial_port_opener.hpp"
#include "drivers/transport/transport.hpp"

namespace drivers {

struct SerialOptions {
  std::string name = "serial";
  std::string device;          // e.g. /dev/ttyUSB0 (a stable /dev/serial/by-id link is better)
  unsigned baud = 921600;      // KVH 1750 default
  BackoffOptions backoff{};
};

class SerialTransport final : public Transport, public std::enable_shared_from_this<SerialTransport> {
 public:
  SerialTransport(boost::asio::io_context& io, SerialOptions opt, TransportHooks hooks);
  void start() override;
  void stop() override;
  std::string_view name() const override { return opt_.name; }
  const TransportStats& stats() const override { return stats_; }
  bool is_open() const { return serial_.is_open(); }

 private:
  void open();
  void read();
  void fail(const std::string& what, const boost::system::error_code& ec);

  SerialOptions opt_;
  TransportHooks hooks_;
  RateLimitedLog log_;
  SerialPortOpener serial_;
  std::array<std::uint8_t, 4096> buf_{};
  TransportStats stats_;
  bool running_ = false;
};

}  // namespace drivers
