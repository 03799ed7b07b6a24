// SPDX-License-Identifier: Apache-2.0
// NMEA over UDP: one datagram per sentence (what chart plotters and gpsd's udp:// source read)
// to a unicast or broadcast destination. Sends are synchronous on a non-blocking socket: a
// full socket buffer or an unreachable host drops that sentence and counts an error, never
// blocks the loop and is never fatal.
#pragma once

#include <memory>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>

#include "daemon/output/nmea_sink.hpp"
#include "drivers/transport/rate_limited_log.hpp"

namespace navd {

struct UdpSinkOptions {
  std::string name = "nmea-udp";
  std::string host = "127.0.0.1";  ///< numeric IPv4/IPv6 address, or a name resolved at start()
  std::uint16_t port = 10110;
  bool broadcast = false;
};

class UdpSink final : public NmeaSink, public std::enable_shared_from_this<UdpSink> {
 public:
  UdpSink(boost::asio::io_context& io, UdpSinkOptions opt, drivers::LogFn log);
  void start() override;
  void stop() override;
  void send(std::string_view sentences) override;
  void reopen() override;
  void fill(OutputHealth& h) const override;

 private:
  void open();
  boost::asio::io_context& io_;
  UdpSinkOptions opt_;
  drivers::RateLimitedLog log_;
  boost::asio::ip::udp::socket socket_;
  boost::asio::ip::udp::endpoint dest_;
  bool have_dest_ = false;
  std::uint64_t sentences_ = 0, bytes_ = 0, errors_ = 0, dropped_bytes_ = 0;
};

}  // namespace navd
