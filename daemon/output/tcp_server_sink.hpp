// SPDX-License-Identifier: Apache-2.0
// NMEA over TCP: a listening socket (conventionally port 10110) that many clients connect to;
// each receives every sentence from the moment it connected.
// A client never holds up the others or the loop: each has its own queue written with
// async_write, bounded by max_client_backlog_bytes (bytes handed to the client and not yet
// written to its socket); a client further behind (slow, or dead without a FIN) is dropped and
// counted. The accepted socket's send buffer is set to the same size so the kernel does not
// hide megabytes of backlog. Connections beyond max_clients are accepted and closed at once,
// counted. Whatever a client sends is read and discarded; its EOF closes the connection.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/steady_timer.hpp>

#include "daemon/output/nmea_sink.hpp"
#include "drivers/transport/rate_limited_log.hpp"

namespace navd {

struct TcpServerSinkOptions {
  std::string name = "nmea-tcp";
  std::string host = "127.0.0.1";  ///< bind address (numeric; "0.0.0.0" or "::" for all)
  std::uint16_t port = 10110;      ///< 0: any free port (tests; see local_port())
  std::size_t max_clients = 64;
  std::size_t max_client_backlog_bytes = 65536;
};

class TcpServerSink final : public NmeaSink, public std::enable_shared_from_this<TcpServerSink> {
 public:
  TcpServerSink(boost::asio::io_context& io, TcpServerSinkOptions opt, drivers::LogFn log);
  void start() override;
  void stop() override;
  void send(std::string_view sentences) override;
  void reopen() override;
  void fill(OutputHealth& h) const override;

  /// The bound port (0 while not listening).
  std::uint16_t local_port() const;
  std::size_t clients() const { return clients_.size(); }

 private:
  struct Client {
    explicit Client(boost::asio::ip::tcp::socket s) : socket(std::move(s)) {}
    boost::asio::ip::tcp::socket socket;
    std::string pending;   ///< queued while a write is in flight
    std::string inflight;  ///< the buffer async_write is sending
    bool writing = false;
    std::array<char, 512> rx{};
  };
  using ClientPtr = std::shared_ptr<Client>;

  void listen();
  void accept();
  void read(const ClientPtr& c);
  void write(const ClientPtr& c);
  void drop(const ClientPtr& c);
  void close_all();

  boost::asio::io_context& io_;
  TcpServerSinkOptions opt_;
  drivers::RateLimitedLog log_;
  boost::asio::ip::tcp::acceptor acceptor_;
  boost::asio::steady_timer retry_;
  std::vector<ClientPtr> clients_;
  bool running_ = false;
  std::uint64_t sentences_ = 0, bytes_ = 0, dropped_clients_ = 0, rejected_clients_ = 0, errors_ = 0;
};

}  // namespace navd
