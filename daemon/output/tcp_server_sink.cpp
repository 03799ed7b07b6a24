// SPDX-License-Identifier: Apache-2.0
#include "daemon/output/tcp_server_sink.hpp"

#include <algorithm>
#include <chrono>

#include <boost/asio/ip/address.hpp>
#include <boost/asio/write.hpp>

namespace navd {

namespace asio = boost::asio;
using asio::ip::tcp;
using boost::system::error_code;

namespace {
/// Wait after a failed accept (EMFILE, ENFILE) before trying again, so the loop does not spin.
constexpr std::chrono::milliseconds kAcceptRetry{200};
/// Wait before rebinding after a failed bind (address in use, interface not up yet).
constexpr std::chrono::milliseconds kListenRetry{2000};
}  // namespace

TcpServerSink::TcpServerSink(asio::io_context& io, TcpServerSinkOptions opt, drivers::LogFn log)
    : io_(io),
      opt_(std::move(opt)),
      log_(std::move(log), drivers::mono_now_ns, std::chrono::milliseconds(2000)),
      acceptor_(io),
      retry_(io) {}

void TcpServerSink::start() {
  if (running_) return;
  running_ = true;
  listen();
}

void TcpServerSink::listen() {
  if (!running_) return;
  error_code ec;
  const auto addr = asio::ip::make_address(opt_.host, ec);
  const std::string where = opt_.host + ":" + std::to_string(opt_.port);
  if (ec) {
    ++errors_;
    log_(opt_.name + ": bind address " + opt_.host + " is not a numeric IP address");
    return;  // a configuration error: retrying cannot help
  }
  const tcp::endpoint ep(addr, opt_.port);
  acceptor_.open(ep.protocol(), ec);
  if (!ec) acceptor_.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) acceptor_.bind(ep, ec);
  if (!ec) acceptor_.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) {
    ++errors_;
    log_(opt_.name + ": cannot listen on " + where + ": " + ec.message() + " (retrying)");
    error_code ignored;
    acceptor_.close(ignored);
    retry_.expires_after(kListenRetry);
    retry_.async_wait([this, self = shared_from_this()](const error_code& e) {
      if (!e && running_) listen();
    });
    return;
  }
  log_(opt_.name + ": listening on " + where);
  accept();
}

void TcpServerSink::accept() {
  acceptor_.async_accept([this, self = shared_from_this()](const error_code& ec, tcp::socket s) {
    if (ec == asio::error::operation_aborted || !running_) return;
    if (ec) {
      ++errors_;
      log_(opt_.name + ": accept: " + ec.message());
      retry_.expires_after(kAcceptRetry);
      retry_.async_wait([this, self](const error_code& e) {
        if (!e && running_ && acceptor_.is_open()) accept();
      });
      return;
    }
    if (clients_.size() >= opt_.max_clients) {
      ++rejected_clients_;
      log_(opt_.name + ": client refused, already " + std::to_string(clients_.size()) + " (max_clients)");
      error_code ignored;
      s.shutdown(tcp::socket::shutdown_both, ignored);
      s.close(ignored);
    } else {
      error_code ignored;
      s.set_option(tcp::no_delay(true), ignored);
      s.set_option(asio::socket_base::send_buffer_size(static_cast<int>(
                       std::min<std::size_t>(opt_.max_client_backlog_bytes, 1 << 24))),
                   ignored);
      auto c = std::make_shared<Client>(std::move(s));
      clients_.push_back(c);
      read(c);
    }
    accept();
  });
}

void TcpServerSink::read(const ClientPtr& c) {
  c->socket.async_read_some(asio::buffer(c->rx), [this, self = shared_from_this(), c](const error_code& ec, std::size_t) {
    if (ec == asio::error::operation_aborted || !c->socket.is_open()) return;
    if (ec) return drop(c);  // EOF or reset: the client went away
    read(c);                 // its input is not ours to interpret: discarded
  });
}

void TcpServerSink::send(std::string_view text) {
  if (text.empty()) return;
  sentences_ += count_sentences(text);
  // drop() erases from clients_, so the index only advances past clients that stay.
  for (std::size_t i = 0; i < clients_.size();) {
    const ClientPtr c = clients_[i];
    const std::size_t behind = c->pending.size() + c->inflight.size();
    if (behind + text.size() > opt_.max_client_backlog_bytes) {
      ++dropped_clients_;
      log_(opt_.name + ": client dropped: more than " + std::to_string(opt_.max_client_backlog_bytes) +
           " bytes behind");
      drop(c);
      continue;  // clients_[i] is now the next one
    }
    c->pending.append(text);
    if (!c->writing) write(c);
    ++i;
  }
}

void TcpServerSink::write(const ClientPtr& c) {
  if (c->pending.empty()) return;
  c->inflight.swap(c->pending);  // both keep their capacity: no allocation in steady state
  c->writing = true;
  asio::async_write(c->socket, asio::buffer(c->inflight),
                    [this, self = shared_from_this(), c](const error_code& ec, std::size_t n) {
                      c->writing = false;
                      if (ec == asio::error::operation_aborted || !c->socket.is_open()) return;
                      if (ec) return drop(c);
                      bytes_ += n;
                      c->inflight.clear();
                      write(c);
                    });
}

void TcpServerSink::drop(const ClientPtr& c) {
  error_code ignored;
  c->socket.shutdown(tcp::socket::shutdown_both, ignored);
  c->socket.close(ignored);
  const auto it = std::find(clients_.begin(), clients_.end(), c);
  if (it != clients_.end()) clients_.erase(it);
}

void TcpServerSink::close_all() {
  retry_.cancel();
  error_code ignored;
  acceptor_.close(ignored);
  while (!clients_.empty()) drop(clients_.back());
}

void TcpServerSink::stop() {
  running_ = false;
  close_all();
}

void TcpServerSink::reopen() {
  // Rebinding drops nobody: clients keep their connections; the listening socket is renewed
  // (an interface address that came up late).
  retry_.cancel();
  error_code ignored;
  acceptor_.close(ignored);
  if (running_) listen();
}

std::uint16_t TcpServerSink::local_port() const {
  error_code ec;
  const auto ep = acceptor_.local_endpoint(ec);
  return ec ? 0 : ep.port();
}

void TcpServerSink::fill(OutputHealth& h) const {
  h.sink = NmeaSinkKind::tcp_server;
  h.endpoint = "tcp " + opt_.host + ":" + std::to_string(opt_.port);
  h.open = acceptor_.is_open();
  h.clients += clients_.size();
  h.sentences += sentences_;
  h.bytes += bytes_;
  h.dropped_clients += dropped_clients_;
  h.rejected_clients += rejected_clients_;
  h.errors += errors_;
}

}  // namespace navd
