// SPDX-License-Identifier: Apache-2.0
#include "drivers/transport/tcp_client_transport.hpp"

#include <boost/asio/connect.hpp>
#include <boost/asio/error.hpp>
#include <boost/asio/write.hpp>

#include "drivers/transport/transport_detail.hpp"

namespace drivers {

namespace asio = boost::asio;
using asio::ip::tcp;
using boost::system::error_code;

TcpClientTransport::TcpClientTransport(asio::io_context& io, TcpClientOptions opt, TransportHooks hooks)
    : opt_(std::move(opt)),
      hooks_(std::move(hooks)),
      log_(hooks_.log, hooks_.clock, hooks_.log_interval),
      backoff_(opt_.backoff),
      resolver_(io),
      socket_(io),
      timer_(io) {
  if (!hooks_.clock) hooks_.clock = mono_now_ns;
}

void TcpClientTransport::start() {
  if (running_) return;
  running_ = true;
  connect();
}

void TcpClientTransport::stop() {
  running_ = false;
  connected_ = false;
  ++generation_;
  timer_.cancel();
  resolver_.cancel();
  error_code ignored;
  socket_.close(ignored);
  out_.clear();
}

void TcpClientTransport::connect() {
  if (!running_) return;
  const std::uint64_t gen = ++generation_;
  resolver_.async_resolve(opt_.host, opt_.port,
                          [this, self = shared_from_this(), gen](const error_code& ec, tcp::resolver::results_type r) {
    if (ec == asio::error::operation_aborted || !running_ || gen != generation_) return;
    if (ec) return fail("resolve " + opt_.host + ":" + opt_.port, ec);
    // Connect timeout: closing the socket aborts the pending connect.
    timer_.expires_after(opt_.connect_timeout);
    timer_.async_wait([this, self, gen](const error_code& tec) {
      if (tec || gen != generation_ || connected_) return;
      error_code ignored;
      socket_.close(ignored);
    });
    asio::async_connect(socket_, r, [this, self, gen](const error_code& cec, const tcp::endpoint&) {
      if (!running_ || gen != generation_) return;
      timer_.cancel();
      if (cec) return fail("connect " + opt_.host + ":" + opt_.port, cec == asio::error::operation_aborted
                                                                          ? asio::error::timed_out
                                                                          : cec);
      on_connected();
    });
  });
}

void TcpClientTransport::on_connected() {
  connected_ = true;
  ++stats_.opens;
  backoff_.reset();
  error_code ignored;
  socket_.set_option(tcp::no_delay(true), ignored);
  log_(opt_.name + ": connected to " + opt_.host + ":" + opt_.port);
  if (hooks_.on_open) hooks_.on_open(stats_.opens);
  read();
}

void TcpClientTransport::read() {
  const std::uint64_t gen = generation_;
  socket_.async_read_some(asio::buffer(buf_), [this, self = shared_from_this(), gen](const error_code& ec, std::size_t n) {
    const MonoTimeNs t_rx = hooks_.clock();  // once per completion
    if (ec == asio::error::operation_aborted || !running_ || gen != generation_) return;
    if (n > 0) {
      transport_detail::deliver(stats_, hooks_, buf_.data(), n, t_rx);
    }
    if (ec) return fail("read", ec);  // eof: the server closed
    read();
  });
}

bool TcpClientTransport::send(std::string bytes) {
  if (!connected_) return false;
  out_.push_back(std::move(bytes));
  if (out_.size() == 1) write_next();
  return true;
}

void TcpClientTransport::write_next() {
  const std::uint64_t gen = generation_;
  asio::async_write(socket_, asio::buffer(out_.front()), [this, self = shared_from_this(), gen](const error_code& ec, std::size_t) {
    if (ec == asio::error::operation_aborted || !running_ || gen != generation_) return;
    if (ec) return fail("write", ec);
    out_.pop_front();
    if (!out_.empty()) write_next();
  });
}

void TcpClientTransport::fail(const std::string& what, const error_code& ec) {
  transport_detail::log_failure(stats_, log_, opt_.name, what, ec);
  connected_ = false;
  ++generation_;  // the other pending handler (read or write) of this connection is stale now
  out_.clear();
  error_code ignored;
  socket_.close(ignored);
  if (!running_) return;
  after_backoff(timer_, backoff_, [this, self = shared_from_this()] {
    if (running_) connect();
  });
}

}  // namespace drivers
