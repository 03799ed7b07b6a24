// SPDX-License-Identifier: Apache-2.0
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
      serial_(io, opt_.device, opt_.baud, opt_.backoff) {
  if (!hooks_.clock) hooks_.clock = mono_now_ns;
}

void SerialTransport::start() {
  if (running_) return;
  running_ = true;
  open();
}

void SerialTransport::stop() {
  running_ = false;
  serial_.stop();
}

void SerialTransport::open() {
  if (!running_) return;
  if (const auto failure = serial_.open()) return fail(failure->what, failure->ec);
  ++stats_.opens;
  log_(opt_.name + ": opened " + opt_.device);
  if (hooks_.on_open) hooks_.on_open(stats_.opens);
  read();
}

void SerialTransport::read() {
  serial_.port().async_read_some(asio::buffer(buf_), [this, self = shared_from_this()](const error_code& ec, std::size_t n) {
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
  if (!running_) return serial_.close();
  serial_.close_and_retry([this, self = shared_from_this()] {
    if (running_) open();
  });
}

}  // namespace drivers
