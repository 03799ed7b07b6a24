// SPDX-License-Identifier: Apache-2.0
// NMEA to a serial port (8N1, no flow control), written with async_write. An open or write
// error (a USB adapter unplugged) closes the port and reopens it by path with exponential
// back-off (drivers/transport/serial_port_opener.hpp, shared with the serial input); output produced while it is closed is dropped and
// counted, never queued up to be sent late. A port slower than the output (4800 baud and a
// full sentence set) cannot fall more than max_backlog_bytes behind: beyond that the new
// sentences are dropped and counted (stale NMEA is worse than missing NMEA).
#pragma once

#include <memory>
#include <string>

#include <boost/asio/io_context.hpp>

#include "daemon/output/nmea_sink.hpp"
#include "drivers/transport/backoff.hpp"
#include "drivers/transport/rate_limited_log.hpp"
#include "drivers/transport/serial_port_opener.hpp"

namespace navd {

struct SerialSinkOptions {
  std::string name = "nmea-serial";
  std::string device;
  unsigned baud = 115200;
  std::size_t max_backlog_bytes = 4096;
  drivers::BackoffOptions backoff{};
};

class SerialSink final : public NmeaSink, public std::enable_shared_from_this<SerialSink> {
 public:
  SerialSink(boost::asio::io_context& io, SerialSinkOptions opt, drivers::LogFn log);
  void start() override;
  void stop() override;
  void send(std::string_view sentences) override;
  void reopen() override;
  void fill(OutputHealth& h) const override;
  bool is_open() const { return serial_.is_open(); }

 private:
  void open();
  void write();
  void fail(const std::string& what, const boost::system::error_code& ec);

  SerialSinkOptions opt_;
  drivers::RateLimitedLog log_;
  drivers::SerialPortOpener serial_;
  std::string pending_, inflight_;
  bool writing_ = false;
  bool running_ = false;
  std::uint64_t sentences_ = 0, bytes_ = 0, errors_ = 0, dropped_bytes_ = 0;
};

}  // namespace navd
