// SPDX-License-Identifier: Apache-2.0
#include "drivers/transport/udp_receiver_transport.hpp"

#include <boost/asio/error.hpp>

#include "drivers/transport/transport_detail.hpp"

namespace drivers {

namespace asio = boost::asio;
using asio::ip::udp;
using boost::system::error_code;

UdpReceiverTransport::UdpReceiverTransport(asio::io_context& io, UdpReceiverOptions opt, TransportHooks hooks)
    : opt_(std::move(opt)),
      hooks_(std::move(hooks)),
      log_(hooks_.log, hooks_.clock, hooks_.log_interval),
      backoff_(opt_.backoff),
      socket_(io),
      timer_(io) {
  if (!hooks_.clock) hooks_.clock = mono_now_ns;
}

void UdpReceiverTransport::start() {
  if (running_) return;
  running_ = true;
  open();
}

void UdpReceiverTransport::stop() {
  running_ = false;
  timer_.cancel();
  error_code ignored;
  socket_.close(ignored);
}

std::uint16_t UdpReceiverTransport::local_port() const {
  error_code ec;
  const auto ep = socket_.local_endpoint(ec);
  return ec ? 0 : ep.port();
}

void UdpReceiverTransport::open() {
  if (!running_) return;
  error_code ec;
  const auto addr = asio::ip::make_address(opt_.bind_address, ec);
  if (ec) return retry("address " + opt_.bind_address, ec);
  const udp::endpoint ep(addr, opt_.port);
  socket_.open(ep.protocol(), ec);
  if (!ec) socket_.set_option(udp::socket::reuse_address(true), ec);
  if (!ec) socket_.bind(ep, ec);
  if (ec) return retry("bind " + opt_.bind_address + ":" + std::to_string(opt_.port), ec);
  ++stats_.opens;
  backoff_.reset();
  if (hooks_.on_open) hooks_.on_open(stats_.opens);
  receive();
}

void UdpReceiverTransport::receive() {
  socket_.async_receive_from(asio::buffer(buf_), sender_, [this, self = shared_from_this()](const error_code& ec, std::size_t n) {
    const MonoTimeNs t_rx = hooks_.clock();  // once per completion
    if (ec == asio::error::operation_aborted || !running_) return;
    if (ec) {  // transient on UDP: log, wait (no busy loop on a persistent error), re-arm
      transport_detail::log_failure(stats_, log_, opt_.name, "receive", ec);
      after_backoff(timer_, backoff_, [this, self] {
        if (running_) receive();
      });
      return;
    }
    backoff_.reset();
    transport_detail::deliver(stats_, hooks_, buf_.data(), n, t_rx);
    receive();
  });
}

void UdpReceiverTransport::retry(const std::string& what, const error_code& ec) {
  transport_detail::log_failure(stats_, log_, opt_.name, what, ec);
  error_code ignored;
  socket_.close(ignored);
  if (!running_) return;
  after_backoff(timer_, backoff_, [this, self = shared_from_this()] {
    if (running_) open();
  });
}

}  // namespace drivers
