// SPDX-License-Identifier: Apache-2.0
// TCP client reader (e.g. Water Linked DVL on port 16171): resolves, connects
// (with a connect timeout), reads; on any error or EOF it closes and
// reconnects with exponential back-off. send() queues bytes for the peer
// (commands); queued bytes are dropped when the connection is lost.
#pragma once
#include <array>
#include <deque>
#include <memory>
#include <string>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>

#include "drivers/transport/backoff.hpp"
#include "drivers/transport/rate_limited_log.hpp"
#include "drivers/transport/transport.hpp"

namespace drivers {

struct TcpClientOptions {
  std::string name = "tcp";
  std::string host;
  std::string port;
  std::chrono::milliseconds connect_timeout{3000};
  BackoffOptions backoff{};
};

class TcpClientTransport final : public Transport, public std::enable_shared_from_this<TcpClientTransport> {
 public:
  TcpClientTransport(boost::asio::io_context& io, TcpClientOptions opt, TransportHooks hooks);
  void start() override;
  void stop() override;
  std::string_view name() const override { return opt_.name; }
  const TransportStats& stats() const override { return stats_; }
  bool is_connected() const { return connected_; }
  /// Queues bytes to send while connected (I/O thread). Returns false when not connected.
  bool send(std::string bytes);

 private:
  void connect();
  void on_connected();
  void read();
  void write_next();
  void fail(const std::string& what, const boost::system::error_code& ec);

  TcpClientOptions opt_;
  TransportHooks hooks_;
  RateLimitedLog log_;
  Backoff backoff_;
  boost::asio::ip::tcp::resolver resolver_;
  boost::asio::ip::tcp::socket socket_;
  boost::asio::steady_timer timer_;  // back-off and connect timeout
  std::array<std::uint8_t, 4096> buf_{};
  std::deque<std::string> out_;
  TransportStats stats_;
  std::uint64_t generation_ = 0;  // stale handlers of an old connection ignore themselves
  bool running_ = false;
  bool connected_ = false;
};

}  // namespace drivers
