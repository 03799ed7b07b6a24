#include "drivers/transport/serial_transport.hpp"

#include <boost/asio/error.hpp>

#include "drivers/transport/transport_detail.hpp"

namespace drivers {

namespace asio = boost::asio;
using boost::system::error_code;

SerialTransport::SerialTransport(asio::io_context& io, SerialOptions opt, TransportHooks hooks)
    : opt_(std::move(opt)),
      hooks_(std::move(hooks)),
      log_(hooks_.log, hooks_.clock, hooks_.log_interval),
      backoff_(opt_.backoff),
      port_(io),
      timer_(io) {
  if (!hooks_.clock) hooks_.clock = mono_now_ns;
}

void SerialTransport::start() {
  if (running_) return;
  running_ = true;
  open();
}

void SerialTransport::stop() {
  running_ = false;
  timer_.cancel();
  error_code ignored;
  port_.cancel(ignored);
  port_.close(ignored);
}

void SerialTransport::open() {
  if (!running_) return;
  error_code ec;
  port_.open(opt_.device, ec);
  if (ec) return fail("open " + opt_.device, ec);
  using sp = asio::serial_port_base;
  // 8N1, no flow control, raw (Asio puts the tty in raw mode on open).
  port_.set_option(sp::baud_rate(opt_.baud), ec);
  if (!ec) port_.set_option(sp::character_size(8), ec);
  if (!ec) port_.set_option(sp::parity(sp::parity::none), ec);
  if (!ec) port_.set_option(sp::stop_bits(sp::stop_bits::one), ec);
  if (!ec) port_.set_option(sp::flow_control(sp::flow_control::none), ec);
  if (ec) return fail("configure " + opt_.device, ec);
  ++stats_.opens;
  backoff_.reset();
  log_(opt_.name + ": opened " + opt_.device);
  read();
}

void SerialTransport::read() {
  port_.async_read_some(asio::buffer(buf_), [this, self = shared_from_this()](const error_code& ec, std::size_t n) {
    const MonoTimeNs t_rx = hooks_.clock();  // once per completion, before anything else
    if (ec == asio::error::operation_aborted || !running_) return;
    if (n > 0) {
      transport_detail::deliver(stats_, hooks_, buf_.data(), n, t_rx);
    }
    if (ec) return fail("read " + opt_.device, ec);
    read();
  });
}

void SerialTransport::fail(const std::string& what, const error_code& ec) {
  transport_detail::log_failure(stats_, log_, opt_.name, what, ec);
  error_code ignored;
  port_.close(ignored);
  schedule_reopen();
}

void SerialTransport::schedule_reopen() {
  if (!running_) return;
  transport_detail::after_backoff(timer_, backoff_, [this, self = shared_from_this()] {
    if (running_) open();
  });
}

}  // namespace drivers
