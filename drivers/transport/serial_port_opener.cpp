// SPDX-License-Identifier: Apache-2.0
#include "drivers/transport/serial_port_opener.hpp"

namespace drivers {

namespace asio = boost::asio;
using boost::system::error_code;

SerialPortOpener::SerialPortOpener(asio::io_context& io, std::string device, unsigned baud, BackoffOptions backoff)
    : device_(std::move(device)), baud_(baud), backoff_(backoff), port_(io), timer_(io) {}

std::optional<SerialOpenFailure> SerialPortOpener::open() {
  error_code ec;
  port_.open(device_, ec);
  if (ec) return SerialOpenFailure{"open " + device_, ec};
  using sp = asio::serial_port_base;
  port_.set_option(sp::baud_rate(baud_), ec);
  if (!ec) port_.set_option(sp::character_size(8), ec);
  if (!ec) port_.set_option(sp::parity(sp::parity::none), ec);
  if (!ec) port_.set_option(sp::stop_bits(sp::stop_bits::one), ec);
  if (!ec) port_.set_option(sp::flow_control(sp::flow_control::none), ec);
  if (ec) {
    close();
    return SerialOpenFailure{"configure " + device_, ec};
  }
  backoff_.reset();
  return std::nullopt;
}

void SerialPortOpener::close() {
  error_code ignored;
  port_.close(ignored);
}

void SerialPortOpener::stop() {
  timer_.cancel();
  error_code ignored;
  port_.cancel(ignored);
  port_.close(ignored);
}

}  // namespace drivers
