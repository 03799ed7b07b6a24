// SPDX-License-Identifier: Apache-2.0
// UDP receiver: binds a local address/port and delivers each datagram as one
// chunk. A failed bind is retried with back-off; receive errors (e.g. an ICMP
// port-unreachable reported on the socket) are logged and the receive re-armed.
#pragma once
#include <array>
#include <memory>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/udp.hpp>
#include <boost/asio/steady_timer.hpp>

#include "drivers/transport/backoff.hpp"
#include "drivers/transport/rate_limited_log.hpp"
#include "drivers/transport/transport.hpp"

namespace drivers {

struct UdpReceiverOptions {
  std::string name = "udp";
  std::string bind_address = "0.0.0.0";
  std::uint16_t port = 0;  // 0: any free port (see local_port())
  BackoffOptions backoff{};
};

class UdpReceiverTransport final : public Transport, public std::enable_shared_from_this<UdpReceiverTransport> {
 public:
  UdpReceiverTransport(boost::asio::io_context& io, UdpReceiverOptions opt, TransportHooks hooks);
  void start() override;
  void stop() override;
  std::string_view name() const override { return opt_.name; }
  const TransportStats& stats() const override { return stats_; }
  /// The bound port (0 while not bound).
  std::uint16_t local_port() const;

 private:
  void open();
  void receive();
  void retry(const std::string& what, const boost::system::error_code& ec);

  UdpReceiverOptions opt_;
  TransportHooks hooks_;
  RateLimitedLog log_;
  Backoff backoff_;
  boost::asio::ip::udp::socket socket_;
  boost::asio::ip::udp::endpoint sender_;
  boost::asio::steady_timer timer_;
  std::array<std::uint8_t, 65536> buf_{};  // the largest UDP datagram
  TransportStats stats_;
  bool running_ = false;
};

}  // namespace drivers
